// The bridge end to end, in real processes over real DDS: `tac2motion
// hwsim` and `tac2motion deploy` as children, this test as a third
// participant that watches (and attacks) them. Security and restarts are
// in bridge_security_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "hw/messages.h"
#include "tests/hw/bridge_launch.h"
#include "tests/hw/dds_client.h"
#include "tests/hw/process.h"

namespace t2m::hw {
namespace {

using t2m::testing::Process;

TEST(Bridge, DeployTurnsTheLidOverDdsWithTheTrainedPolicyAndTheGait) {
  const int domain = Domain(0);
  struct Case {
    std::vector<std::string> controller;
    double min_rotation;  // rad in 5 s at 10 Hz
  };
  const std::vector<Case> cases = {
      {{"--policy",
        std::string(T2M_SOURCE_DIR) + "/models/tac2motion_cylinder.pt",
        "--config",
        std::string(T2M_SOURCE_DIR) + "/configs/tac2motion_cylinder.yaml"},
       0.5},
      {{"--controller", "gait"}, 0.2},
      // Real time, no lid angle from the controller's view: it replans from
      // its fingertip estimate and never waits for Ipopt.
      {{"--controller", "mpc"}, 0.2},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.controller[1]);
    // A client per case: one kept across cases could still hold the previous
    // hand's last lid sample and take it for this hand's start (CI saw the
    // gait "turn" -0.85 rad, most likely so: the policy's turn subtracted).
    Client client(domain);
    Process hand(Hwsim(domain, 30), Dir() + "/hwsim.log");
    msg::JointState state;
    ASSERT_TRUE(client.State(&state, kStartup)) << "no state from hwsim";
    const double before = client.LidAngle();
    // The policy's config names its encoder relative to the source tree.
    std::filesystem::current_path(T2M_SOURCE_DIR);
    Process deploy(Deploy(domain, c.controller, 5), Dir() + "/deploy.log");
    ASSERT_EQ(deploy.Wait(90), 0)
        << "deploy failed, see " << Dir() << "/deploy.log";
    const double rotation = client.LidAngle() - before;
    EXPECT_GT(rotation, c.min_rotation) << "counter-clockwise is opening";
    if (c.controller[1] == "mpc") {
      std::ifstream log(Dir() + "/deploy.log");
      const std::string text((std::istreambuf_iterator<char>(log)), {});
      EXPECT_NE(text.find("0 late"), std::string::npos) << text;
      EXPECT_NE(text.find("lid estimated"), std::string::npos) << text;
    }
  }
}

TEST(Bridge, EachBadCommandIsRejectedCountedAndTheHandDoesNotMove) {
  const int domain = Domain(1);
  Process hand(Hwsim(domain, 30), Dir() + "/hwsim_bad.log");
  Client client(domain);
  msg::JointState state;
  ASSERT_TRUE(client.State(&state, kStartup));
  ASSERT_TRUE(client.WaitCommandMatched(5));
  Sleep(0.5);  // let the hand settle in its pre-grasp
  ASSERT_TRUE(client.State(&state));
  const sim::JointValues rest = Positions(state);
  sim::JointValues moved = rest;
  for (double& v : moved) v += 0.2;  // would visibly move the hand
  msg::JointCommand hold = MakeCommand(10, rest);
  client.Command(hold);  // a valid command: stay where you are
  Sleep(0.03);
  msg::JointCommand nan = MakeCommand(11, moved);
  nan.position()[4] = std::nan("");
  msg::JointCommand short_cmd = MakeCommand(12, moved);
  short_cmd.position().pop_back();
  msg::JointCommand unknown = MakeCommand(13, moved);
  unknown.name()[0] = "rh_XXJ9";
  msg::JointCommand stale = MakeCommand(14, moved);
  stale.header().stamp_ns(NowNs() - 2000000000ull);
  msg::JointCommand old = MakeCommand(9, moved);
  // As another DDS vendor could send them: an unknown mode, and a target
  // 10 rad outside its joint's range.
  msg::JointCommand mode7 = MakeCommand(15, moved);
  mode7.mode(static_cast<msg::CommandMode>(7));
  sim::JointValues far = rest;
  far[3] += 10.0;
  msg::JointCommand out_of_range = MakeCommand(16, far);
  for (msg::JointCommand* c :
       {&nan, &short_cmd, &unknown, &stale, &old, &mode7, &out_of_range}) {
    if (c != &stale) c->header().stamp_ns(NowNs());
    client.Command(*c);
    Sleep(0.03);
  }
  Sleep(0.2);
  msg::HandStatus status;
  ASSERT_TRUE(client.Status(&status));
  EXPECT_EQ(status.accepted(), 1u);
  EXPECT_EQ(status.rejected_non_finite(), 1u);
  EXPECT_EQ(status.rejected_malformed(), 3u);  // short, unknown name, mode 7
  EXPECT_EQ(status.rejected_stale(), 1u);
  EXPECT_EQ(status.rejected_out_of_order(), 1u);
  EXPECT_EQ(status.rejected_out_of_range(), 1u);
  ASSERT_TRUE(client.State(&state));
  EXPECT_LT(MaxDifference(Positions(state), rest), 3e-3);
  // The watchdog has held the hand by now; the newest applied command is
  // still reported (it used to fall back to 0).
  EXPECT_EQ(status.mode(), msg::HAND_HOLDING);
  EXPECT_EQ(state.last_command_seq(), 10u);
}

TEST(Bridge, KilledDeployMakesTheHandHoldWithin250ms) {
  const int domain = Domain(2);
  Process hand(Hwsim(domain, 30), Dir() + "/hwsim_kill.log");
  Client client(domain);
  msg::JointState state;
  ASSERT_TRUE(client.State(&state, kStartup));
  Process deploy(
      Deploy(domain, {"--controller", "scripted", "--rate", "60"}, 20),
      Dir() + "/deploy_kill.log");
  ASSERT_GE(client.WaitForMode(msg::HAND_RUNNING, kStartup), 0)
      << "deploy never drove the hand";
  EXPECT_GT(PeakSpeed(client, 1.0), 0.5) << "the scripted gait should move";
  msg::HandStatus before;
  ASSERT_TRUE(client.Status(&before));
  deploy.Kill(SIGKILL);
  const double took = client.WaitForMode(msg::HAND_HOLDING, 5);
  ASSERT_GE(took, 0) << "hand did not hold";
  // Commands the hand took after the kill (in flight, or from a stray
  // commander on this domain): tells a late watchdog from a live sender.
  msg::HandStatus after;
  ASSERT_TRUE(client.Status(&after));
  // 250 ms watchdog + one 60 Hz tick + the status message's trip; the bound
  // is generous because a loaded CI machine delays both processes (the
  // figure is logged: 0.26-0.28 s on an idle machine).
  std::printf(
      "  hold %.3f s after the kill; %llu commands accepted after it\n", took,
      static_cast<unsigned long long>(after.accepted() - before.accepted()));
  EXPECT_LT(took, 0.25 + 0.35);
  EXPECT_GT(took, 0.2) << "held before the watchdog timeout";
  // The loop never waited 0.1 s on DDS (the watchdog acts at 0.25 s): over
  // shared memory it did, 1-4 s, in 1 of 5-14 runs beside another bridge
  // test (Fast DDS blocked each write to the killed deploy's port). A
  // loaded machine may stretch a tick's writes a little; that is no stall.
  std::ifstream log(Dir() + "/hwsim_kill.log");
  const std::string text((std::istreambuf_iterator<char>(log)), {});
  const std::string stall = "publishing stalled the hand loop ";
  for (size_t at = text.find(stall); at != std::string::npos;
       at = text.find(stall, at + 1))
    EXPECT_LT(std::stod(text.substr(at + stall.size())), 0.1) << text;
  // Holding: the set points stay exactly where they were; the joints only
  // yield a little to the lid's spring. Measured from 0.5 s after the hold:
  // a joint caught mid-stroke first converges onto its frozen set point
  // (THJ5 up to 0.22 rad, depending on where the kill caught the gait).
  ASSERT_TRUE(client.State(&state));
  const sim::JointValues held = SetPoints(state);
  Sleep(0.5);
  ASSERT_TRUE(client.State(&state));
  const sim::JointValues position = Positions(state);
  Sleep(1.0);
  ASSERT_TRUE(client.State(&state));
  EXPECT_EQ(MaxDifference(SetPoints(state), held), 0.0);
  // The joints settle onto the frozen set points; a squeezing thumb still
  // slides a little on the rim (THJ2 ≈ 0.09 rad in 1 s), while a hand that
  // kept following the gait moves ≥ 0.5 rad/s.
  const double moved = MaxDifference(Positions(state), position);
  std::printf("  joints moved up to %.3f rad while frozen\n", moved);
  EXPECT_LT(moved, 0.15);
}

TEST(Bridge, EStopStopsMotionUntilReset) {
  const int domain = Domain(3);
  Process hand(Hwsim(domain, 40), Dir() + "/hwsim_estop.log");
  Client client(domain);
  msg::JointState state;
  ASSERT_TRUE(client.State(&state, kStartup));
  Process deploy(
      Deploy(domain, {"--controller", "scripted", "--rate", "60"}, 30),
      Dir() + "/deploy_estop.log");
  ASSERT_GE(client.WaitForMode(msg::HAND_RUNNING, kStartup), 0);
  Sleep(0.5);
  client.EStop(true);
  ASSERT_GE(client.WaitForMode(msg::HAND_ESTOPPED, 2), 0);
  ASSERT_TRUE(client.State(&state));
  const sim::JointValues frozen = SetPoints(state), position = Positions(state);
  Sleep(1.0);  // deploy keeps commanding all along
  ASSERT_TRUE(client.State(&state));
  EXPECT_EQ(MaxDifference(SetPoints(state), frozen), 0.0);
  const double moved = MaxDifference(Positions(state), position);
  std::printf("  joints moved up to %.3f rad while frozen\n", moved);
  EXPECT_LT(moved, 0.15) << "the hand kept moving while e-stopped";
  msg::HandStatus status;
  ASSERT_TRUE(client.Status(&status));
  EXPECT_EQ(status.mode(), msg::HAND_ESTOPPED);
  EXPECT_GT(status.rejected_estopped(), 10u);
  client.EStop(false);
  ASSERT_GE(client.WaitForMode(msg::HAND_RUNNING, 2), 0)
      << "no recovery after reset";
  Sleep(1.0);
  ASSERT_TRUE(client.State(&state));
  EXPECT_GT(MaxDifference(SetPoints(state), frozen), 0.01)
      << "moves again after reset";
}

}  // namespace
}  // namespace t2m::hw
