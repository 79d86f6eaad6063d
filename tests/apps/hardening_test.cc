// The second hostile list (issue 37), each case as it was found: a crash,
// hang, data loss or silent acceptance that now gives one clear line or the
// right behaviour. Real processes of the real binary.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/memory_check.h"
#include "tests/apps/cli_helpers.h"

namespace t2m {
namespace {

namespace fs = std::filesystem;

std::string Source(const std::string& path) {
  return std::string(T2M_SOURCE_DIR) + "/" + path;
}

bool HasTemporaries(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos)
      return true;
  return false;
}

// A tiny run trained once and shared by the cases below.
const std::string& TinyRun() {
  static const std::string out = [] {
    std::string dir = Dir() + "/tiny_run";
    const Result r = RunCli(TinyTrain(dir, 64), 120);
    EXPECT_EQ(r.rc, 0) << r.output;
    return dir;
  }();
  return out;
}

// Was: SIGXFSZ killed the process silently and left <file>.tmp.<pid>.
TEST(Hardening, AFileSizeLimitIsAOneLineErrorWithNoTemporaryLeft) {
  const std::string dir = Dir() + "/fsize";
  fs::create_directories(dir);
  const std::string out = dir + "/scene.xml";
  std::ofstream(out) << "the previous file";
  const Result r = RunCommand(
      {"/bin/bash", "-c",
       "ulimit -f 1 && exec \"$0\" scene export --out \"$1\"", T2M_BINARY, out},
      60);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("File too large (nothing replaced)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(Lines(r.output), 1) << r.output;
  EXPECT_EQ(Slurp(out), "the previous file");
  EXPECT_FALSE(HasTemporaries(dir));
}

// Was: `policy info` on a FIFO blocked forever.
TEST(Hardening, OnlyRegularFilesAreRead) {
  const std::string fifo = Dir() + "/policy.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::vector<std::vector<std::string>> cases = {
      {"policy", "info", fifo},
      {"eval", "--policy", fifo, "--agents", "1", "--steps", "1"},
      {"eval", "--controller", "zero", "--config", fifo},
      {"hwsim", "--reality", fifo},
      {"eval", "--controller", "gait", "--trajectory", fifo},
  };
  for (const auto& args : cases) {
    const Result r = RunCli(args, 20);
    EXPECT_EQ(r.rc, 1) << args[0] << " " << args[1] << ": " << r.output;
    EXPECT_NE(r.output.find("not a regular file (a FIFO)"), std::string::npos)
        << r.output;
    EXPECT_EQ(Lines(r.output), 1) << r.output;
  }
  const Result r = RunCli({"policy", "info", Dir()}, 20);
  EXPECT_NE(r.output.find("not a regular file (a folder)"), std::string::npos)
      << r.output;
}

// Was: `env rollout --envs 100000` allocated 14 GB in 54 s with no check.
TEST(Hardening, EveryBatchPassesTheMemoryCheck) {
  if (common::AvailableMemoryBytes() > 60e9)
    GTEST_SKIP() << "this machine could hold 100000 envs";
  const Result r = RunCli({"env", "rollout", "--envs", "100000"}, 30);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("100000 envs needs about 100.0 GB, more than this "
                          "machine has free"),
            std::string::npos)
      << r.output;
}

// The networks' size passes the same check (two nets of 16 layers of 8192
// units: ~32 GB of weights, gradients and Adam moments).
TEST(Hardening, TheNetworksPassTheMemoryCheckToo) {
  if (common::AvailableMemoryBytes() > 35e9)
    GTEST_SKIP() << "this machine could hold the networks";
  std::string layers = "[8192";
  for (int i = 1; i < 16; ++i) layers += ",8192";
  layers += "]";
  std::vector<std::string> args = TinyTrain(Dir() + "/huge_net", 64);
  args.insert(args.end(), {"--set", "ppo.actor_hidden=" + layers, "--set",
                           "ppo.critic_hidden=" + layers, "--force"});
  const Result r = RunCli(args, 60);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("the networks (ppo.actor_hidden, ppo.critic_hidden) "
                          "needs about"),
            std::string::npos)
      << r.output;
}

// Was: converting a checkpoint in place stripped its optimizer state (the
// next --resume failed), and --config relabelled another task silently.
TEST(Hardening, PolicyConvertKeepsCheckpointsAndRefusesRelabels) {
  const std::string& run = TinyRun();
  const std::string checkpoint = run + "/checkpoint.pt";
  Result r = RunCli({"policy", "convert", checkpoint, "--config",
                     Source("configs/tac2motion_cylinder.yaml"), "--set",
                     "tactile.encoder=pooled"});
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("would strip the optimizer state"), std::string::npos)
      << r.output;
  r = RunCli({"policy", "convert", run + "/policy.pt", "--config",
              Source("configs/tac2motion_square.yaml"), "--set",
              "tactile.encoder=pooled", "--out", Dir() + "/relabelled.pt"});
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("was trained on another task (lid: cylinder"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--relabel"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(Dir() + "/relabelled.pt"));
  // The run still resumes.
  std::vector<std::string> resume = TinyTrain(run, 96);
  resume.push_back("--resume");
  r = RunCli(resume, 120);
  EXPECT_EQ(r.rc, 0) << r.output;
}

// Recomputes the CRC-32 of every stored entry of a zip (in its directory
// entry; libtorch's local headers defer theirs to a data descriptor), as
// a deliberate forger would.
void FixZipCrcs(std::string& zip) {
  auto u16 = [&](size_t at) {
    return uint32_t(uint8_t(zip[at])) | uint32_t(uint8_t(zip[at + 1])) << 8;
  };
  auto u32 = [&](size_t at) { return u16(at) | u16(at + 2) << 16; };
  auto put32 = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) zip[at + i] = char((v >> (8 * i)) & 0xff);
  };
  const size_t end = zip.rfind(std::string("PK\x05\x06", 4));
  ASSERT_NE(end, std::string::npos);
  size_t at = u32(end + 16);
  for (uint32_t i = 0; i < u16(end + 10); ++i) {
    const size_t local = u32(at + 42), size = u32(at + 20);
    const size_t data = local + 30 + u16(local + 26) + u16(local + 28);
    if (u16(at + 10) == 0) {  // stored (the deflated code files are intact)
      const auto crc = static_cast<uint32_t>(
          crc32(0L, reinterpret_cast<const Bytef*>(zip.data() + data),
                static_cast<uInt>(size)));
      put32(at + 16, crc);
      put32(local + 14, crc);
    }
    at += 46 + u16(at + 28) + u16(at + 30) + u16(at + 32);
  }
}

// Was: one flipped digit in the embedded config (lid radius 40 -> 30 mm)
// loaded, and eval ran on the other lid. Now the zip's CRCs catch it, and
// the digest catches it when the CRCs are forged too.
TEST(Hardening, TheDigestCoversTheEmbeddedConfig) {
  const std::string& run = TinyRun();
  std::string bytes = Slurp(run + "/policy.pt");
  const size_t at = bytes.find("radius: 0.040");
  ASSERT_NE(at, std::string::npos) << "the config is stored uncompressed";
  bytes[at + 11] = '3';
  const std::string tampered = Dir() + "/tampered.pt";
  std::ofstream(tampered, std::ios::binary) << bytes;
  Result r = RunCli(
      {"eval", "--policy", tampered, "--agents", "1", "--steps", "2"}, 60);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("fails its CRC"), std::string::npos) << r.output;
  FixZipCrcs(bytes);
  std::ofstream(tampered, std::ios::binary | std::ios::trunc) << bytes;
  r = RunCli({"eval", "--policy", tampered, "--agents", "1", "--steps", "2"},
             60);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("is corrupt: its embedded config"), std::string::npos)
      << r.output;
  EXPECT_EQ(Lines(r.output), 1) << r.output;
}

// Was (issue 60): a file from before the seal (a config, no digest over it)
// was taken as it was, so an edit to its config with the CRCs recomputed
// ran on the edited task. Such a file is made here by renaming the digest's
// key in the archive.
TEST(Hardening, AnUnsealedPolicyIsRefusedUntilResealed) {
  const std::string& run = TinyRun();
  const std::string old = Dir() + "/unsealed.pt";
  // Python's zipfile rewrites every entry (the module's code is deflated).
  const Result rename =
      RunCommand({"/usr/bin/python3", "-c",
                  "import sys, zipfile\n"
                  "src = zipfile.ZipFile(sys.argv[1])\n"
                  "with zipfile.ZipFile(sys.argv[2], 'w') as out:\n"
                  "    for e in src.infolist():\n"
                  "        out.writestr(e, src.read(e.filename).replace(\n"
                  "            b'meta_digest', b'meta_digesx'))\n",
                  run + "/policy.pt", old},
                 60);
  ASSERT_EQ(rename.rc, 0) << rename.output;
  Result r =
      RunCli({"eval", "--policy", old, "--agents", "1", "--steps", "2"}, 60);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("carries a config with no digest over it"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("tac2motion policy reseal " + old), std::string::npos)
      << r.output;
  EXPECT_EQ(Lines(r.output), 1) << r.output;
  r = RunCli({"policy", "reseal", old}, 60);
  ASSERT_EQ(r.rc, 0) << r.output;
  r = RunCli({"eval", "--policy", old, "--agents", "1", "--steps", "2"}, 60);
  EXPECT_EQ(r.rc, 0) << r.output;
  // Sealed now: a second reseal is refused, and an edit reads as corrupt.
  r = RunCli({"policy", "reseal", old}, 60);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("is sealed already"), std::string::npos) << r.output;
  std::string sealed = Slurp(old);
  const size_t at = sealed.find("radius: 0.040");
  ASSERT_NE(at, std::string::npos);
  sealed[at + 11] = '3';
  FixZipCrcs(sealed);
  std::ofstream(old, std::ios::binary | std::ios::trunc) << sealed;
  r = RunCli({"eval", "--policy", old, "--agents", "1", "--steps", "2"}, 60);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("is corrupt: its embedded config"), std::string::npos)
      << r.output;
  // A checkpoint is not resealed (its optimizer state would be lost).
  r = RunCli(
      {"policy", "reseal", run + "/checkpoint.pt", "--out", Dir() + "/ck.pt"},
      60);
  EXPECT_EQ(r.rc, 1) << r.output;
}

// Every committed policy is sealed: an edit to its config is "corrupt".
TEST(Hardening, EveryShippedPolicyIsSealed) {
  int policies = 0;
  for (const auto& e : fs::recursive_directory_iterator(Source("models"))) {
    const std::string path = e.path().string();
    if (e.path().extension() != ".pt" ||
        path.find("tactile_encoder") != std::string::npos)
      continue;
    ++policies;
    const Result r = RunCli({"policy", "info", path}, 60);
    EXPECT_EQ(r.rc, 0) << path << ": " << r.output;
  }
  EXPECT_GE(policies, 20);
}

// Was: a failing --resume rewrote config.yaml first; --resume with
// config.yaml deleted continued with a changed variant; --warm-start with
// --resume ignored a missing folder.
TEST(Hardening, ResumeChecksEverythingBeforeWritingAnything) {
  const std::string run = Dir() + "/resume_run";
  Result r = RunCli(TinyTrain(run, 64), 120);
  ASSERT_EQ(r.rc, 0) << r.output;
  const std::string config = Slurp(run + "/config.yaml");
  const std::string checkpoint = Slurp(run + "/checkpoint.pt");
  // A truncated checkpoint: the resume fails, config.yaml stays.
  std::ofstream(run + "/checkpoint.pt", std::ios::binary)
      << checkpoint.substr(0, checkpoint.size() / 2);
  std::vector<std::string> resume = TinyTrain(run, 128);
  resume.push_back("--resume");
  r = RunCli(resume, 120);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_EQ(Slurp(run + "/config.yaml"), config);
  std::ofstream(run + "/checkpoint.pt", std::ios::binary) << checkpoint;
  // Without config.yaml the checkpoint's embedded config decides.
  fs::remove(run + "/config.yaml");
  std::vector<std::string> changed = resume;
  changed.insert(changed.end(), {"--set", "reward.variant=baseline"});
  r = RunCli(changed, 120);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("--resume with a different experiment (reward."),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("its embedded config; config.yaml is missing"),
            std::string::npos)
      << r.output;
  std::vector<std::string> warm = resume;
  warm.insert(warm.end(), {"--warm-start", Dir() + "/no_such_demos"});
  r = RunCli(warm, 120);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("no_such_demos': no such file or folder"),
            std::string::npos)
      << r.output;
  r = RunCli(resume, 120);
  EXPECT_EQ(r.rc, 0) << r.output;
}

// Was: --keep-best K > --episodes was found after the optimization, with
// trajectory.csv already replaced beside the old demos.
TEST(Hardening, GaitChecksItsSettingsBeforeReplacingAnything) {
  const std::string out = Dir() + "/gait_keep";
  fs::create_directories(out);
  std::ofstream(out + "/trajectory.csv") << "old";
  const Result r = RunCli({"gait", "--out", out, "--episodes", "2",
                           "--keep-best", "5", "--steps", "10"},
                          60);
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("keeping the best 5 of 2"), std::string::npos)
      << r.output;
  EXPECT_EQ(Lines(r.output), 1) << r.output;
  EXPECT_EQ(Slurp(out + "/trajectory.csv"), "old");
}

// Was: "gait: no phases" for a trajectory file `gait` itself wrote.
TEST(Hardening, TheMpcRunsFromATrajectoryGaitWrote) {
  const std::string out = Dir() + "/gait_for_mpc";
  Result r =
      RunCli({"gait", "--out", out, "--episodes", "1", "--steps", "10"}, 120);
  ASSERT_EQ(r.rc, 0) << r.output;
  r = RunCli(
      {"eval", "--controller", "mpc", "--trajectory", out + "/trajectory.csv",
       "--lid", "cylinder", "--agents", "1", "--steps", "6"},
      180);
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("MPC's first gait NLP"), std::string::npos)
      << r.output;
}

// Was: silently accepted (compare's empty config, missing policy, comma in
// a name, duplicate names; two answers to "which lid"; a 1 ns timestep)
// or unclear (`policy frobnicate`).
TEST(Hardening, ConflictsAndMalformedNamesAreRefused) {
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const std::string policy = TinyRun() + "/policy.pt";
  const std::vector<Case> cases = {
      {{"compare", "--method", "a=" + policy + "@"}, "nothing after '@'"},
      {{"compare", "--method", "a=" + Dir() + "/missing.pt"},
       "is neither a policy file nor a controller"},
      {{"compare", "--method", "a,b=gait"}, "a name cannot hold"},
      {{"compare", "--method", "a=gait", "--method", "a=mpc"},
       "the name 'a' is given twice"},
      {{"eval", "--controller", "zero", "--lid", "cylinder,cylinder"},
       "names cylinder twice"},
      {{"eval", "--controller", "zero", "--lid", "square", "--set",
        "lid.shape=hexagon"},
       "--lid square and --set lid.shape=hexagon name different lids"},
      {{"eval", "--controller", "zero", "--set", "scene.timestep=1e-9"},
       "scene.timestep"},
      {{"policy", "frobnicate"},
       "unknown command 'policy frobnicate' (commands of 'policy': info, "
       "convert, reseal, export)"},
  };
  for (const Case& c : cases) {
    const Result r = RunCli(c.args, 60);
    EXPECT_EQ(r.rc, 1) << c.expected << ": " << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos)
        << c.expected << " in: " << r.output;
    EXPECT_EQ(Lines(r.output), 1) << r.output;
  }
}

}  // namespace
}  // namespace t2m
