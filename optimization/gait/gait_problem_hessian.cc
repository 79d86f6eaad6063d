// GaitProblem's exact Hessian of the Lagrangian: its sparsity, built once,
// and its values (the objective's constant part, then each contact block's
// dense second derivatives scattered into the lower triangle).
#include <algorithm>
#include <map>
#include <utility>

#include "optimization/gait/gait_problem.h"

namespace t2m::optimization {

void GaitProblem::BuildHessianStructure() {
  std::map<std::pair<int, int>, int> entries;
  auto entry = [&](int row, int column) {
    if (row < column) std::swap(row, column);
    const auto [it, inserted] =
        entries.emplace(std::make_pair(row, column), hess_rows_.size());
    if (inserted) {
      hess_rows_.push_back(row);
      hess_cols_.push_back(column);
    }
    return it->second;
  };
  // Objective: Σ ws·|q_{k+1} − 2q_k + q_{k−1}|² + we·|q_{k+1} − q_k|² per
  // joint (cyclic, or inside a receding horizon), the pull
  // hand_weight·|q_0 − hand|² and the terminal pull on q_{K−1}.
  const int knots = context_.layout.knots;
  const double ws = params_.smoothness_weight, we = params_.effort_weight;
  std::map<int, double> objective;  // entry → value
  auto add_outer = [&](const std::vector<std::pair<int, double>>& terms,
                       double weight) {
    for (const auto& [r, a] : terms)
      for (const auto& [c, b] : terms)
        if (r >= c) objective[entry(r, c)] += 2 * weight * a * b;
  };
  for (int k = 0; k < knots; ++k) {
    const int next = (k + 1) % knots, prev = (k + knots - 1) % knots;
    for (int j = 0; j < kJoints; ++j) {
      std::map<int, double> second;  // indices may coincide on short cycles
      second[QIndex(next, j)] += 1;
      second[QIndex(k, j)] += -2;
      second[QIndex(prev, j)] += 1;
      if (HasSecondDifference(k)) add_outer({second.begin(), second.end()}, ws);
      std::map<int, double> first;
      first[QIndex(next, j)] += 1;
      first[QIndex(k, j)] += -1;
      if (HasFirstDifference(k)) add_outer({first.begin(), first.end()}, we);
    }
  }
  for (int j = 0; j < kJoints; ++j) {
    hand_hessian_entries_[j] = entry(QIndex(0, j), QIndex(0, j));
    terminal_hessian_entries_[j] =
        entry(QIndex(knots - 1, j), QIndex(knots - 1, j));
  }
  start_lid_hessian_entry_ = entry(ThetaIndex(0), ThetaIndex(0));
  objective_hessian_.assign(objective.begin(), objective.end());
  for (const Block& b : blocks_) {
    const std::vector<int> vars = b.constraint->HessianVariables();
    const int n = static_cast<int>(vars.size());
    std::vector<int> local(static_cast<size_t>(n) * n, -1);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (vars[i] >= vars[j]) local[i * n + j] = entry(vars[i], vars[j]);
    block_hessian_entries_.push_back(std::move(local));
  }
}

void GaitProblem::HessianValues(const double* x, double sigma,
                                const double* lambda, double* values) {
  std::fill(values, values + hess_rows_.size(), 0.0);
  for (const auto& [e, v] : objective_hessian_) values[e] += sigma * v;
  for (int e : hand_hessian_entries_) values[e] += sigma * 2 * hand_weight_;
  for (int e : terminal_hessian_entries_)
    values[e] += sigma * 2 * terminal_weight_;
  values[start_lid_hessian_entry_] += sigma * 2 * StartLidWeight();
  kinematics_.Update(context_.layout, x);
  std::vector<double> dense;
  for (size_t i = 0; i < blocks_.size(); ++i) {
    const std::vector<int>& local = block_hessian_entries_[i];
    if (local.empty()) continue;
    dense.assign(local.size(), 0.0);
    blocks_[i].constraint->AddHessian(
        x, kinematics_, lambda + blocks_[i].first_row, dense.data());
    for (size_t c = 0; c < local.size(); ++c)
      if (local[c] >= 0) values[local[c]] += dense[c];
  }
}

}  // namespace t2m::optimization
