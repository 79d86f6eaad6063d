// The tactile encoder registry: built-ins by name, the learned kinds known
// (a config naming one validates) but refused with the fix when rl/ has not
// provided their makers (this binary does not link rl/), unknown names listed.
#include "sim/sensing/tactile_encoder_registry.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace t2m::sim {
namespace {

TEST(TactileEncoderRegistry, MakesTheBuiltIns) {
  EXPECT_EQ(MakeTactileEncoder("pooled", 8)->dim(), 15);
  EXPECT_EQ(MakeTactileEncoder("identity", 8)->dim(), 40);
  EXPECT_EQ(MakeTactileEncoder("identity", 3)->dim(), 15);
}

TEST(TactileEncoderRegistry, KnowsTheLearnedKindsWithoutMakingThem) {
  ASSERT_NE(FindTactileEncoderKind("models/tactile_encoder.pt"), nullptr);
  EXPECT_EQ(FindTactileEncoderKind("models/tactile_encoder.pt")->name,
            "pretrained");
  EXPECT_EQ(FindTactileEncoderKind("p.pt#tactile_encoder")->name, "embedded");
  EXPECT_NO_THROW(CheckTactileEncoderName("runs/x/encoder.pt"));
  try {
    MakeTactileEncoder("models/tactile_encoder.pt", 8);
    FAIL() << "a learned encoder without rl/";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rl::ProvideLearnedTactileEncoders"),
              std::string::npos)
        << e.what();
  }
}

TEST(TactileEncoderRegistry, UnknownNamesAreOneLine) {
  try {
    MakeTactileEncoder("pooledd", 8);
    FAIL() << "unknown encoder made";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "tactile.encoder 'pooledd' is unknown: expected pooled, "
                 "identity, pressure or a pretrained encoder file (*.pt)");
  }
  EXPECT_THROW(ProvideTactileEncoderMaker("nope", nullptr), std::logic_error);
}

}  // namespace
}  // namespace t2m::sim
