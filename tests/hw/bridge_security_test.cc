// The bridge's guards at start-up, in real processes: DDS security keeps
// out participants without valid credentials, and a hand killed without
// clean-up does not break the next start (Fast DDS shared-memory leftovers).
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "hw/bridge_config.h"
#include "hw/messages.h"
#include "tests/hw/bridge_launch.h"
#include "tests/hw/dds_client.h"
#include "tests/hw/process.h"

namespace t2m::hw {
namespace {

using t2m::testing::Process;

TEST(Bridge, SecurityKeepsOutParticipantsWithoutValidCredentials) {
  const int domain = Domain(4);
  const std::string pki = Dir() + "/pki";
  ASSERT_EQ(std::system(("bash " + std::string(T2M_SOURCE_DIR) +
                         "/scripts/make_test_pki.sh " + pki + " " +
                         std::to_string(domain) + " > /dev/null")
                            .c_str()),
            0);
  Process hand({T2M_BINARY, "hwsim", "--bridge", pki + "/t2m_hand.yaml",
                "--duration", "30"},
               Dir() + "/hwsim_secure.log");
  Client authorized(LoadBridgeConfig(pki + "/t2m_deploy.yaml").dds);
  msg::JointState state;
  ASSERT_TRUE(authorized.State(&state, kStartup))
      << "authorized participant reads nothing";
  const sim::JointValues rest = Positions(state);
  {
    Client intruder(LoadBridgeConfig(pki + "/t2m_intruder.yaml").dds);
    Client plain(domain);  // no security at all
    for (Client* c : {&intruder, &plain}) {
      msg::JointState stolen;
      EXPECT_FALSE(c->State(&stolen, 3))
          << "read state without valid credentials";
      sim::JointValues moved = rest;
      for (double& v : moved) v += 0.2;
      for (uint64_t seq = 1; seq <= 20; ++seq) {
        msg::JointCommand cmd = MakeCommand(seq, moved);
        c->Command(cmd);
        Sleep(0.02);
      }
    }
  }
  msg::HandStatus status;
  ASSERT_TRUE(authorized.Status(&status));
  EXPECT_EQ(status.accepted(), 0u);
  ASSERT_TRUE(authorized.State(&state));
  EXPECT_LT(MaxDifference(Positions(state), rest), 3e-3);
}

TEST(Bridge, SharedMemoryLeftoversOfAKilledHandDoNotBreakTheNextStart) {
  const int domain = Domain(5);
  // Shared memory is off by default (hw/bridge_config.h); who turns it on
  // still gets a hand that starts over a killed one's segments.
  const std::string bridge = Dir() + "/shared_memory.yaml";
  std::ofstream(bridge) << "dds: {shared_memory: true}\n";
  auto with_shm = [&](std::vector<std::string> args) {
    args.insert(args.end(), {"--bridge", bridge});
    return args;
  };
  {
    Process first(with_shm(Hwsim(domain, 30)), Dir() + "/hwsim_first.log");
    {
      // This participant leaves before the hand is killed: Fast DDS 2.9 can
      // fault in a live participant reading a killed peer's segment (the
      // upstream SHM defect eProsima/Fast-DDS#6501; seen once in CI under
      // load). What is tested is the next start over the leftovers.
      Client client(domain);
      msg::JointState state;
      ASSERT_TRUE(client.State(&state, kStartup));
    }
    first.Kill(SIGKILL);  // no clean-up of its shared-memory segments
    first.Wait(5);
  }
  Process second(with_shm(Hwsim(domain, 30)), Dir() + "/hwsim_second.log");
  Client client(domain);
  msg::JointState state;
  ASSERT_TRUE(client.State(&state, kStartup))
      << "no state after restarting over leftovers";
  Process deploy(with_shm(Deploy(domain, {"--controller", "scripted"}, 2)),
                 Dir() + "/deploy_shm.log");
  EXPECT_EQ(deploy.Wait(60), 0);
}

}  // namespace
}  // namespace t2m::hw
