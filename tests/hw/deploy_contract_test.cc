// The deploy contract over real DDS (issue 60): one controller per hand,
// a restarted deploy takes over, and a hand that announces another
// actuation than the policy's is refused. hwsim and deploy as processes.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <iterator>
#include <string>

#include "hw/messages.h"
#include "tests/hw/bridge_launch.h"
#include "tests/hw/dds_client.h"
#include "tests/hw/process.h"

namespace t2m::hw {
namespace {

using t2m::testing::Process;

std::string ReadLog(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(DeployContract, ASecondDeployIsRefusedAndARestartedOneTakesOver) {
  const int domain = Domain(6);
  Process hand(Hwsim(domain, 60), Dir() + "/hwsim_two.log");
  Client client(domain);
  msg::JointState state;
  ASSERT_TRUE(client.State(&state, kStartup));
  const std::vector<std::string> scripted = {"--controller", "scripted",
                                             "--rate", "60"};
  Process first(Deploy(domain, scripted, 40), Dir() + "/deploy_first.log");
  ASSERT_GE(client.WaitForMode(msg::HAND_RUNNING, kStartup), 0);
  msg::HandStatus owned;
  ASSERT_TRUE(client.Status(&owned));
  const std::string owner = owned.controller().to_string();
  EXPECT_FALSE(owner.empty());
  EXPECT_EQ(owned.actuation().to_string(), "independent");

  Process second(Deploy(domain, scripted, 20), Dir() + "/deploy_second.log");
  EXPECT_EQ(second.Wait(kStartup + 20), 1);
  const std::string said = ReadLog(Dir() + "/deploy_second.log");
  EXPECT_NE(said.find("deploy: the hand refuses our commands: controller " +
                      owner + " drives it (one controller per hand)"),
            std::string::npos)
      << said;
  msg::HandStatus after;
  ASSERT_TRUE(client.Status(&after));
  EXPECT_EQ(after.controller().to_string(), owner);
  EXPECT_GT(after.rejected_other_controller(), 0u);
  EXPECT_EQ(after.mode(), msg::HAND_RUNNING);  // the first one still drives
  EXPECT_NE(ReadLog(Dir() + "/hwsim_two.log")
                .find("refused commands from a second controller"),
            std::string::npos);

  // Killed, the first frees the hand once its watchdog holds it.
  first.Kill(SIGKILL);
  ASSERT_GE(client.WaitForMode(msg::HAND_HOLDING, 5), 0);
  Process restarted(Deploy(domain, scripted, 3), Dir() + "/deploy_again.log");
  ASSERT_GE(client.WaitForMode(msg::HAND_RUNNING, kStartup), 0);
  EXPECT_EQ(restarted.Wait(kStartup + 10), 0)
      << ReadLog(Dir() + "/deploy_again.log");
  msg::HandStatus resumed;
  ASSERT_TRUE(client.Status(&resumed));
  EXPECT_NE(resumed.controller().to_string(), owner);
}

TEST(DeployContract, AnIndependentPolicyIsRefusedByACoupledHand) {
  const int domain = Domain(7);
  std::vector<std::string> args = Hwsim(domain, 40);
  args.insert(args.end(), {"--reality", std::string(T2M_SOURCE_DIR) +
                                            "/configs/reality/coupled.yaml"});
  Process hand(args, Dir() + "/hwsim_coupled.log");
  Client client(domain);
  msg::JointState state;
  ASSERT_TRUE(client.State(&state, kStartup));
  const std::string policy =
      std::string(T2M_SOURCE_DIR) + "/models/v3/tac2motion_cylinder.pt";
  Process deploy(Deploy(domain, {"--policy", policy}, 2),
                 Dir() + "/deploy_coupled.log");
  EXPECT_EQ(deploy.Wait(kStartup + 10), 1);
  const std::string said = ReadLog(Dir() + "/deploy_coupled.log");
  EXPECT_NE(said.find("deploy: the hand announces a coupled hand"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("reality 'coupled'"), std::string::npos) << said;
  msg::HandStatus status;
  ASSERT_TRUE(client.Status(&status));
  EXPECT_EQ(status.accepted(), 0u);  // it never drove the hand
}

}  // namespace
}  // namespace t2m::hw
