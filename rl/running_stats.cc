#include "rl/running_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace t2m::rl {
namespace {

// Chan et al.'s pairwise combination: folds `b` into the moments of `count`
// rows (mean, var per column); the caller adds b.count to its count.
void CombineInto(double count, std::vector<double>& mean,
                 std::vector<double>& var, const Moments& b) {
  const double total = count + b.count;
  for (size_t j = 0; j < mean.size(); ++j) {
    const double delta = b.mean[j] - mean[j];
    const double m2 = var[j] * count + b.var[j] * b.count +
                      delta * delta * count * b.count / total;
    mean[j] += delta * b.count / total;
    var[j] = m2 / total;
  }
}

}  // namespace

RunningMeanStd::RunningMeanStd(int dim, double epsilon)
    : mean_(dim, 0.0), var_(dim, 1.0), count_(epsilon), epsilon_(epsilon) {}

Moments Moments::Of(const float* rows, int count, int dim) {
  Moments m{static_cast<double>(std::max(count, 0)),
            std::vector<double>(dim, 0.0), std::vector<double>(dim, 0.0)};
  if (count <= 0) return m;
  for (int j = 0; j < dim; ++j) {
    double mean = 0;
    for (int i = 0; i < count; ++i) mean += rows[i * dim + j];
    mean /= count;
    double v = 0;
    for (int i = 0; i < count; ++i) {
      const double e = rows[i * dim + j] - mean;
      v += e * e;
    }
    m.mean[j] = mean;
    m.var[j] = v / count;
  }
  return m;
}

void Moments::Add(const Moments& other) {
  if (other.count <= 0) return;
  if (count <= 0) {
    *this = other;
    return;
  }
  if (other.mean.size() != mean.size())
    throw std::invalid_argument(
        "moments of different sizes: " + std::to_string(mean.size()) + " and " +
        std::to_string(other.mean.size()));
  CombineInto(count, mean, var, other);
  count += other.count;
}

void RunningMeanStd::Update(const float* rows, int count) {
  if (count <= 0) return;
  Merge(Moments::Of(rows, count, dim()));
}

void RunningMeanStd::Merge(const Moments& batch) {
  if (batch.count <= 0) return;
  if (static_cast<int>(batch.mean.size()) != dim())
    throw std::invalid_argument("normalizer size mismatch: expected " +
                                std::to_string(dim()) + ", got " +
                                std::to_string(batch.mean.size()));
  CombineInto(count_, mean_, var_, batch);
  count_ += batch.count;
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
