// Deploy over DDS into the nominal reality measures what `eval` measures: the
// committed hybrid cylinder policy's lid-angle trace through hwsim (its own
// env assembly and joint loop, the bridge's safety, real DDS between two
// processes) follows eval's within a tolerance. Measured on a 2-core AMD
// EPYC: the DDS trace lags eval's mean by 0.19-0.26 rad (a few ticks of
// transport and the hand's rate limit), first revolution 1.60 s vs 1.59 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/hw/bridge_launch.h"
#include "tests/hw/dds_client.h"
#include "tests/hw/process.h"

namespace t2m::hw {
namespace {

using t2m::testing::Process;

std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

int Column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<int>(it - header.begin());
}

TEST(Sim2Sim, DeployIntoTheNominalRealityTracesWhatEvalTraces) {
  std::filesystem::current_path(T2M_SOURCE_DIR);  // the policy's encoder path
  const std::string policy = "models/tac2motion_hybrid_cylinder.pt";
  const std::string dir = Dir();
  constexpr double kRate = 60, kSeconds = 2.5;

  Process eval({T2M_BINARY, "eval", "--policy", policy, "--lid", "cylinder",
                "--agents", "4", "--steps", "150", "--threads", "1", "--trace",
                dir + "/eval_trace.csv"},
               dir + "/eval.log");
  ASSERT_EQ(eval.Wait(120), 0) << "see " << dir << "/eval.log";
  // Eval's mean rotation after each policy step.
  std::map<int, std::vector<double>> by_step;
  const auto trace = ReadCsv(dir + "/eval_trace.csv");
  ASSERT_GT(trace.size(), 150u);
  const int step_col = Column(trace[0], "step");
  const int rot_col = Column(trace[0], "lid_rotation");
  for (size_t i = 1; i < trace.size(); ++i)
    by_step[std::stoi(trace[i][step_col])].push_back(
        std::stod(trace[i][rot_col]));

  const int domain = Domain(7);
  std::vector<std::string> hwsim = Hwsim(domain, 40);
  for (const char* a : {"--policy", policy.c_str(), "--lid", "cylinder",
                        "--reality", "configs/reality/nominal.yaml"})
    hwsim.push_back(a);
  Process hand(hwsim, dir + "/trace_hwsim.log");
  std::vector<std::string> deploy =
      Deploy(domain,
             {"--policy", policy, "--lid", "cylinder", "--rate", "60", "--log",
              dir + "/deploy_trace.csv"},
             kSeconds);
  Process run(deploy, dir + "/trace_deploy.log");
  ASSERT_EQ(run.Wait(90), 0) << "see " << dir << "/trace_deploy.log";

  // Deploy's log: one row per cycle, the lid angle the hand last published.
  const auto log = ReadCsv(dir + "/deploy_trace.csv");
  ASSERT_GT(log.size(), 100u);
  const int mode_col = Column(log[0], "hand_mode");
  const int lid_col = Column(log[0], "lid_angle");
  std::vector<double> dds;  // rotation after each running cycle
  double start = 0;
  for (size_t i = 1; i < log.size(); ++i) {
    if (log[i][mode_col] != "running") continue;
    const double angle = std::stod(log[i][lid_col]);
    if (dds.empty()) start = angle;
    dds.push_back(angle - start);
  }
  ASSERT_GT(dds.size(), 120u) << "the hand ran too few cycles";
  for (double t : {0.5, 1.0, 1.5, 2.0}) {
    const int step = static_cast<int>(t * kRate);
    const std::vector<double>& agents = by_step[step];
    ASSERT_FALSE(agents.empty());
    double mean = 0;
    for (double r : agents) mean += r / agents.size();
    const double tolerance = std::max(0.6, 0.1 * mean);
    EXPECT_NEAR(dds[step - 1], mean, tolerance) << "at " << t << " s";
    EXPECT_GT(dds[step - 1], 0.5 * t) << "the lid turns, counter-clockwise";
  }
}

// The real hand's command path end to end: a policy trained coupled sends
// J0 = J1 + J2 (`--hand real`, which it may without --any-actuation), the
// coupled hwsim's tendon splits it, and the lid turns as in eval (measured
// 3.69 rad/s over DDS; 1.37 rad/s for the independent policy).
TEST(Sim2Sim, ACoupledPolicyTurnsTheLidOnTheCoupledHandThroughJ0) {
  std::filesystem::current_path(T2M_SOURCE_DIR);
  const std::string policy = "models/tac2motion_hybrid_coupled_cylinder.pt";
  const std::string dir = Dir();
  const int domain = Domain(8);
  std::vector<std::string> hwsim = Hwsim(domain, 40);
  const std::vector<std::string> options = {
      "--policy", policy,      "--lid",
      "cylinder", "--reality", "configs/reality/coupled.yaml"};
  hwsim.insert(hwsim.end(), options.begin(), options.end());
  Process hand(hwsim, dir + "/coupled_hwsim.log");
  Process run(Deploy(domain,
                     {"--policy", policy, "--lid", "cylinder", "--rate", "60",
                      "--hand", "real", "--log", dir + "/coupled_deploy.csv"},
                     2.5),
              dir + "/coupled_deploy.log");
  ASSERT_EQ(run.Wait(90), 0) << "see " << dir << "/coupled_deploy.log";
  const auto log = ReadCsv(dir + "/coupled_deploy.csv");
  ASSERT_GT(log.size(), 100u);
  const int mode_col = Column(log[0], "hand_mode");
  const int lid_col = Column(log[0], "lid_angle");
  double first = 0, last = 0;
  bool started = false;
  for (size_t i = 1; i < log.size(); ++i) {
    if (log[i][mode_col] != "running") continue;
    last = std::stod(log[i][lid_col]);
    if (!started) first = last;
    started = true;
  }
  EXPECT_GT(last - first, 7.0) << "rad in 2.5 s (the independent policy: 5.2)";
  std::ifstream summary(dir + "/coupled_deploy.log");
  const std::string text((std::istreambuf_iterator<char>(summary)), {});
  EXPECT_NE(text.find("0 commands rejected by the hand"), std::string::npos)
      << text;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The `trained` reality: hwsim's physics is one draw of the env's training
// randomization per --seed (the same seed, the same draw), and an env that
// randomizes nothing is refused in one line instead of passing for trained.
TEST(Sim2Sim, TheTrainedRealityDrawsItsPhysicsFromTheSeed) {
  std::filesystem::current_path(T2M_SOURCE_DIR);
  const std::string dir = Dir();
  auto run = [&](const std::string& seed, const std::string& tag,
                 std::vector<std::string> extra) {
    std::vector<std::string> args = Hwsim(Domain(9), 0.2);
    for (const char* a :
         {"--lid", "cylinder", "--reality", "configs/reality/trained.yaml"})
      args.push_back(a);
    args.insert(args.end(), {"--seed", seed, "--summary",
                             dir + "/trained_" + tag + ".txt"});
    args.insert(args.end(), extra.begin(), extra.end());
    Process hand(args, dir + "/trained_" + tag + ".log");
    return hand.Wait(60);
  };
  ASSERT_EQ(run("3", "a", {}), 0) << ReadText(dir + "/trained_a.log");
  ASSERT_EQ(run("3", "b", {}), 0) << ReadText(dir + "/trained_b.log");
  ASSERT_EQ(run("4", "c", {}), 0) << ReadText(dir + "/trained_c.log");
  auto physics = [&](const std::string& tag) {
    const std::string text = ReadText(dir + "/trained_" + tag + ".txt");
    const size_t at = text.find("; physics lid friction loss x");
    EXPECT_NE(at, std::string::npos) << text;
    return at == std::string::npos ? text : text.substr(at);
  };
  EXPECT_EQ(physics("a"), physics("b"));
  EXPECT_NE(physics("a"), physics("c"));

  EXPECT_NE(run("3", "off", {"--set", "randomization.lid_friction=false"}), 0);
  const std::string refused = ReadText(dir + "/trained_off.log");
  EXPECT_NE(refused.find("randomizes no physics"), std::string::npos)
      << refused;
}

// The trained reality measures the joints as the env's observation does (v2:
// joint_noise_std 0.4 rad on every position, per reading), the nominal one
// exactly; the hand's set points stay exact either way, and deploy starts
// its targets at them, so the noise never becomes a step command.
TEST(Sim2Sim, TheTrainedRealityMeasuresTheJointsWithTheEnvsNoise) {
  std::filesystem::current_path(T2M_SOURCE_DIR);
  const std::string policy = "models/v2/tac2motion_hybrid_cylinder.pt";
  const std::string dir = Dir();
  // RMS of the published positions about the set points (rad), idle hand;
  // then deploy's first targets' largest distance from those set points.
  // One domain for both: they run one after the other.
  auto measure = [&](const std::string& reality, int offset,
                     double* first_command) {
    const int domain = Domain(offset);
    std::vector<std::string> args = Hwsim(domain, 60);
    const std::string file = "configs/reality/" + reality + ".yaml";
    for (const std::string& a :
         {std::string("--policy"), policy, std::string("--lid"),
          std::string("cylinder"), std::string("--reality"), file,
          std::string("--seed"), std::string("2")})
      args.push_back(a);
    Process hand(args, dir + "/noise_" + reality + ".log");
    Client client(domain);
    msg::JointState state;
    EXPECT_TRUE(client.State(&state, kStartup)) << reality;
    const sim::JointValues set_points = SetPoints(state);
    double sum2 = 0;
    int n = 0;
    for (int reading = 0; reading < 20; ++reading) {
      if (!client.State(&state)) break;
      EXPECT_LT(MaxDifference(SetPoints(state), set_points), 1e-12);
      const sim::JointValues q = Positions(state);
      for (int j = 0; j < sim::kNumHandJoints; ++j, ++n)
        sum2 += (q[j] - set_points[j]) * (q[j] - set_points[j]);
    }
    EXPECT_EQ(n, 20 * sim::kNumHandJoints) << "too few joint states";
    Process run(Deploy(domain,
                       {"--policy", policy, "--lid", "cylinder", "--log",
                        dir + "/noise_deploy_" + reality + ".csv"},
                       0.5),
                dir + "/noise_deploy_" + reality + ".log");
    EXPECT_EQ(run.Wait(90), 0) << "see " << dir << "/noise_deploy_" << reality;
    const auto log = ReadCsv(dir + "/noise_deploy_" + reality + ".csv");
    *first_command = 1e9;
    if (log.size() < 2) return 1e9;
    *first_command = 0;
    const int first = Column(log[0], sim::kHandJoints[0].name);
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      *first_command =
          std::max(*first_command,
                   std::abs(std::stod(log[1][first + j]) - set_points[j]));
    return n > 0 ? std::sqrt(sum2 / n) : 0.0;
  };
  double first_trained = 0, first_nominal = 0;
  const double trained = measure("trained", 6, &first_trained);
  const double nominal = measure("nominal", 6, &first_nominal);
  EXPECT_NEAR(trained, 0.4, 0.08) << "the v2 env's joint_noise_std";
  EXPECT_LT(nominal, 0.02) << "exact joints (the pads' settling only)";
  // One policy step moves a target by at most the action scale (0.1 rad);
  // started from the noisy positions it would be off by up to ~1 rad.
  EXPECT_LT(first_trained, 0.12);
  EXPECT_LT(first_nominal, 0.12);
  const std::string summary = ReadText(dir + "/noise_trained.log");
  EXPECT_NE(summary.find("joint measurement noise 0.4"), std::string::npos)
      << summary;
}

}  // namespace
}  // namespace t2m::hw
