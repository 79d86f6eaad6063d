// Self-describing policies from the command line: a trained policy runs in
// eval without --config, on another lid with --set lid.shape; a setting
// that contradicts its training is one line naming the key; `policy info`
// says what the file holds (and the lids of a multi-lid policy); an older
// file without a config is one line saying how to convert it, and `policy
// convert` makes it self-describing.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <string>
#include <vector>

#include "rl/actor_critic.h"
#include "rl/checkpoint.h"
#include "tests/apps/cli_helpers.h"

namespace t2m {
namespace {

std::vector<std::string> Eval(const std::string& policy,
                              std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"eval",  "--policy", policy,
                                   "--lid", "cylinder", "--agents",
                                   "2",     "--steps",  "20"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// The committed square policy (the hybrid: PPO warm-started from the best
// MPC demos, benchmarks/paper_table.sh seed 1, README) keeps turning it.
TEST(PolicyCli, TheCommittedSquarePolicyTurnsTheSquare) {
  const Result r = RunCli(
      {"eval", "--policy",
       std::string(T2M_SOURCE_DIR) + "/models/tac2motion_hybrid_square.pt",
       "--lid", "square", "--agents", "4", "--steps", "300"});
  ASSERT_EQ(r.rc, 0) << r.output;
  const size_t row = r.output.find("| " + std::string(T2M_SOURCE_DIR));
  ASSERT_NE(row, std::string::npos) << r.output;
  // The RS cell: "rot_score ± std (unclamped rad/s)".
  const size_t cell = r.output.find('|', row + 1) + 1;
  const size_t speed = r.output.find('(', cell) + 1;
  EXPECT_GT(std::stod(r.output.substr(speed)), 1.2)
      << r.output;  // rad/s (0.02 rad/step); the open-loop gait: 0.006
}

// The committed v3 policy (the paper's simulation, models/v3/) turns the
// cylinder as its eval says: the first revolution within the paper's 2.5 s.
TEST(PolicyCli, TheCommittedV3CylinderPolicyRevolvesWithinTheLimit) {
  const Result r = RunCli(
      {"eval", "--policy",
       std::string(T2M_SOURCE_DIR) + "/models/v3/tac2motion_cylinder.pt",
       "--lid", "cylinder", "--agents", "4", "--seconds", "3", "--seed", "7"});
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("evaluated cylinder on task v3: 4 agents x 180 "
                          "steps (3.0 s at 60 Hz)"),
            std::string::npos)
      << r.output;
  const size_t row = r.output.find("| " + std::string(T2M_SOURCE_DIR));
  ASSERT_NE(row, std::string::npos) << r.output;
  // Cells: RS, RS avg, RT, RT avg, SR, SR avg.
  size_t cell = row;
  for (int i = 0; i < 5; ++i) cell = r.output.find('|', cell + 1);
  EXPECT_GE(std::stod(r.output.substr(cell + 1)), 0.75) << r.output;  // SR
  const size_t speed = r.output.find('(', row) + 1;
  EXPECT_GT(std::stod(r.output.substr(speed)), 2.0) << r.output;  // rad/s
}

// `policy info` names the lids a multi-lid policy drew from; a per-shape
// policy has one lid and no such line.
TEST(PolicyCli, InfoListsTheLidsOfAPolicyTrainedOnSeveral) {
  const std::string models = std::string(T2M_SOURCE_DIR) + "/models/";
  Result r = RunCli({"policy", "info", models + "tac2motion_all_lids.pt"});
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("lids        12, one per episode: cylinder 35.0 mm"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("hexagon 42.5 mm"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("task        one lid per episode (below), reward "
                          "tac2motion"),
            std::string::npos)
      << r.output;
  r = RunCli({"policy", "info", models + "tac2motion_square.pt"});
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("task        square lid"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("lids "), std::string::npos) << r.output;
}

TEST(PolicyCli, APolicyRunsWithoutItsConfigAndRefusesAContradictingOne) {
  const std::string out = Dir() + "/policy_self";
  ASSERT_EQ(RunCli(TinyTrain(out)).rc, 0);
  const std::string policy = out + "/policy.pt";
  Result r = RunCli(Eval(policy));
  EXPECT_EQ(r.rc, 0) << r.output;
  // Another lid by --set alone (no --lid): it runs on that lid only.
  r = RunCli({"eval", "--policy", policy, "--set", "lid.shape=square",
              "--agents", "2", "--steps", "20"});
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("evaluated square"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("evaluated cylinder"), std::string::npos) << r.output;
  r = RunCli(Eval(policy, {"--set", "control.action_scale=0.2"}));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("control.action_scale: 0.1 in training, 0.2 now"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(Lines(r.output), 1) << r.output;
  // The repository's config trains on the learned encoder, this run on
  // the pooled one.
  r = RunCli(
      Eval(policy, {"--config", std::string(T2M_SOURCE_DIR) +
                                    "/configs/tac2motion_cylinder.yaml"}));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("tactile.encoder: pooled in training"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(Lines(r.output), 1) << r.output;
  r = RunCli({"policy", "info", policy});
  EXPECT_EQ(r.rc, 0) << r.output;
  for (const char* expected :
       {"actor 84 -> [16] -> 22", "written by  tac2motion 0.",
        "reward tac2motion", "tactile     pooled (built in)",
        "control.action_scale=0.1", "encoder: pooled",
        "actuation   independent (deploy --hand sim)"})
    EXPECT_NE(r.output.find(expected), std::string::npos)
        << expected << " in " << r.output;
  // The real hand's J0 tendon is not what it trained on: refused before
  // any DDS traffic, in one line.
  r = RunCli({"deploy", "--policy", policy, "--hand", "real", "--duration", "1",
              "--domain", "231"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("trained on an independent hand (hand.actuation) "
                          "and --hand real is coupled (J0 = J1 + J2): give "
                          "--any-actuation"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(Lines(r.output), 1) << r.output;
}

// Trained on the real hand's coupled fingers: the actor has 18 outputs (one
// J0 per FF..LF), eval runs it on the coupled hand its file names, and
// deploy refuses the independent hand in one line.
TEST(PolicyCli, ACoupledHandTrainsAnEighteenActionPolicy) {
  const std::string out = Dir() + "/policy_coupled";
  std::vector<std::string> train = TinyTrain(out);
  train.insert(train.end(), {"--set", "hand.actuation=coupled"});
  Result r = RunCli(train);
  ASSERT_EQ(r.rc, 0) << r.output;
  const std::string policy = out + "/policy.pt";
  r = RunCli({"policy", "info", policy});
  ASSERT_EQ(r.rc, 0) << r.output;
  for (const char* expected :
       {"actor 84 -> [16] -> 18", "actuation   coupled (deploy --hand real)"})
    EXPECT_NE(r.output.find(expected), std::string::npos)
        << expected << " in " << r.output;
  r = RunCli(Eval(policy));
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("| " + policy + " |"), std::string::npos) << r.output;
  r = RunCli({"deploy", "--policy", policy, "--hand", "sim", "--duration", "1",
              "--domain", "232"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("trained on a coupled hand (hand.actuation) and "
                          "--hand sim is independent"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(Lines(r.output), 1) << r.output;
}

TEST(PolicyCli, AnOlderPolicyFileSaysHowToConvertIt) {
  // A policy file as written before policies carried their config.
  const std::string out = Dir() + "/policy_old";
  ASSERT_EQ(RunCli(TinyTrain(out)).rc, 0);
  const std::string old_file = Dir() + "/old_policy.pt";
  {
    const rl::ActorCriticShape shape =
        rl::ReadCheckpointShape(out + "/policy.pt");
    rl::ActorCritic model(shape, 0.0);
    rl::Normalizers norms{rl::RunningMeanStd(shape.obs_dim),
                          rl::RunningMeanStd(shape.state_dim),
                          rl::RunningMeanStd(1), 10.0};
    const rl::TrainingState state =
        rl::LoadCheckpoint(out + "/policy.pt", model, nullptr, norms);
    rl::SaveCheckpoint(old_file, model, nullptr, norms, state);
  }
  Result r = RunCli(Eval(old_file));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("carries no training config"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("tac2motion policy convert " + old_file),
            std::string::npos);
  EXPECT_EQ(Lines(r.output), 1) << r.output;
  // Still runs with its config, and converts.
  r = RunCli(Eval(old_file, {"--config", out + "/config.yaml"}));
  EXPECT_EQ(r.rc, 0) << r.output;
  r = RunCli({"policy", "convert", old_file, "--config", out + "/config.yaml"});
  EXPECT_EQ(r.rc, 0) << r.output;
  r = RunCli(Eval(old_file));
  EXPECT_EQ(r.rc, 0) << r.output;
}

}  // namespace
}  // namespace t2m
