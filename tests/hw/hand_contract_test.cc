// The deploy contract without DDS: what a hand's announcement allows.
#include "hw/hand_contract.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "sim/task/env_config.h"

namespace t2m::hw {
namespace {

msg::HandStatus Announcing(const std::string& actuation, double rate) {
  msg::HandStatus s;
  s.actuation(actuation);
  s.joint_loop_rate(rate);
  s.reality("coupled");
  return s;
}

std::string ErrorOf(const msg::HandStatus& s, const sim::EnvParams& env,
                    HandContractOptions options = {}) {
  try {
    CheckHandContract(s, env, options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(HandContract, TheAnnouncedHandMustBeThePolicysUnlessAsked) {
  const sim::EnvParams env = sim::ParseEnvConfig("task: {version: 3}", {});
  const double rate = env.JointLoopRate();
  EXPECT_EQ(ErrorOf(Announcing("independent", rate), env), "");
  EXPECT_EQ(ErrorOf(msg::HandStatus(), env), "");  // an older hand
  EXPECT_EQ(ErrorOf(Announcing("coupled", rate), env),
            "deploy: the hand announces a " +
                DescribeHand(Announcing("coupled", rate)) +
                ", the policy was trained on an independent hand "
                "(hand.actuation): give --any-actuation to drive it anyway");
  EXPECT_EQ(ErrorOf(Announcing("coupled", rate), env, {false, false}), "");
  EXPECT_NE(ErrorOf(Announcing("independent", 2 * rate), env)
                .find("--allow-rate-mismatch"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(Announcing("independent", 2 * rate), env, {true, true}),
            "");
  EXPECT_EQ(DescribeHand(Announcing("coupled", 60)),
            "coupled hand at 60 Hz (reality 'coupled')");
}

TEST(HandContract, OtherControllerIsNeitherNobodyNorUs) {
  msg::HandStatus s;
  EXPECT_EQ(OtherController(s, "us"), "");
  s.controller("us");
  EXPECT_EQ(OtherController(s, "us"), "");
  s.controller("them");
  EXPECT_EQ(OtherController(s, "us"), "them");
}

}  // namespace
}  // namespace t2m::hw
