#include "rl/running_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace t2m::rl {
namespace {

TEST(RunningMeanStd, TwoBatchesEqualOneBatch) {
  const float rows[10] = {1, 10, 2, 20, 3, 30, 4, 40, 6, 60};  // 5 rows × 2
  RunningMeanStd split(2, 0.0), whole(2, 0.0);
  split.Update(rows, 2);
  split.Update(rows + 4, 3);
  whole.Update(rows, 5);
  const double mean0 = (1 + 2 + 3 + 4 + 6) / 5.0;
  double var0 = 0;
  for (double x : {1, 2, 3, 4, 6}) var0 += (x - mean0) * (x - mean0);
  var0 /= 5;
  EXPECT_NEAR(split.mean()[0], mean0, 1e-9);
  EXPECT_NEAR(split.var()[0], var0, 1e-9);
  EXPECT_NEAR(split.mean()[1], 10 * mean0, 1e-9);
  EXPECT_NEAR(split.var()[1], 100 * var0, 1e-7);
  EXPECT_NEAR(whole.var()[0], var0, 1e-9);
  EXPECT_DOUBLE_EQ(split.count(), 5);
}

TEST(RunningMeanStd, NormalizesAndClips) {
  RunningMeanStd s(1, 0.0);
  const float data[4] = {-1, 1, -1, 1};
  s.Update(data, 4);  // mean 0, var 1
  float x[3] = {0.5f, 3.0f, -100.0f};
  s.Normalize(x, 3, 10.0f);
  EXPECT_NEAR(x[0], 0.5f, 1e-6);
  EXPECT_NEAR(x[1], 3.0f, 1e-6);
  EXPECT_FLOAT_EQ(x[2], -10.0f);
  EXPECT_NEAR(s.Denormalize(s.NormalizeOne(2.5f)), 2.5f, 1e-6);
  EXPECT_THROW(s.Set({0, 0}, {1, 1}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace t2m::rl
