// Running mean and variance of vectors (Chan et al.'s parallel update), used
// to normalize observations, critic states and values.
#ifndef T2M_RL_RUNNING_STATS_H_
#define T2M_RL_RUNNING_STATS_H_

#include <vector>

namespace t2m::rl {

// Count, mean and (population) variance of a batch of rows, per column:
// what one worker adds to a running normalizer, and what ranks exchange
// to merge theirs (rl/distributed/rank_merge.h).
struct Moments {
  double count = 0;
  std::vector<double> mean, var;

  static Moments Of(const float* rows, int count, int dim);
  // Chan et al.'s pairwise combination; `other` may be empty (count 0).
  void Add(const Moments& other);
};

class RunningMeanStd {
 public:
  explicit RunningMeanStd(int dim = 1, double epsilon = 1e-5);

  // Adds `count` rows of `dim` values (row-major).
  void Update(const float* rows, int count);
  // Adds a batch summarized by its moments (same result as Update on it).
  void Merge(const Moments& batch);
  // (x − mean) / sqrt(var + ε), clipped to ±clip; in place on `count` rows.
  void Normalize(float* rows, int count, float clip) const;
  float Denormalize(float value, int index = 0) const;
  float NormalizeOne(float value, int index = 0) const;

  int dim() const { return static_cast<int>(mean_.size()); }
  double count() const { return count_; }
  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& var() const { return var_; }
  double epsilon() const { return epsilon_; }  // added to var before sqrt
  void Set(const std::vector<double>& mean, const std::vector<double>& var,
           double count);

 private:
  std::vector<double> mean_, var_;
  double count_;
  double epsilon_;
};

}  // namespace t2m::rl

#endif  // T2M_RL_RUNNING_STATS_H_
