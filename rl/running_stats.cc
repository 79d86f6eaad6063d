#include "rl/running_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace t2m::rl {

RunningMeanStd::RunningMeanStd(int dim, double epsilon)
    : mean_(dim, 0.0), var_(dim, 1.0), count_(epsilon), epsilon_(epsilon) {}

void RunningMeanStd::Update(const float* rows, int count) {
  if (count <= 0) return;
  const int d = dim();
  for (int j = 0; j < d; ++j) {
    double m = 0;
    for (int i = 0; i < count; ++i) m += rows[i * d + j];
    m /= count;
    double v = 0;
    for (int i = 0; i < count; ++i) {
      const double e = rows[i * d + j] - m;
      v += e * e;
    }
    v /= count;
    const double total = count_ + count;
    const double delta = m - mean_[j];
    const double m2 =
        var_[j] * count_ + v * count + delta * delta * count_ * count / total;
    mean_[j] += delta * count / total;
    var_[j] = m2 / total;
  }
  count_ += count;
}

void RunningMeanStd::Normalize(float* rows, int count, float clip) const {
  const int d = dim();
  for (int j = 0; j < d; ++j) {
    const double inv = 1.0 / std::sqrt(var_[j] + epsilon_);
    for (int i = 0; i < count; ++i) {
      float& x = rows[i * d + j];
      x = static_cast<float>(
          std::clamp((x - mean_[j]) * inv, -double(clip), double(clip)));
    }
  }
}

float RunningMeanStd::Denormalize(float value, int j) const {
  return static_cast<float>(value * std::sqrt(var_[j] + epsilon_) + mean_[j]);
}

float RunningMeanStd::NormalizeOne(float value, int j) const {
  return static_cast<float>((value - mean_[j]) / std::sqrt(var_[j] + epsilon_));
}

void RunningMeanStd::Set(const std::vector<double>& mean,
                         const std::vector<double>& var, double count) {
  if (mean.size() != mean_.size() || var.size() != var_.size())
    throw std::invalid_argument("normalizer size mismatch: expected " +
                                std::to_string(mean_.size()) + ", got " +
                                std::to_string(mean.size()));
  mean_ = mean;
  var_ = var;
  count_ = count;
}

}  // namespace t2m::rl
