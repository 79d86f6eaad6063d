// The NLP's exact sparse Jacobian and objective gradient against central
// finite differences of its own constraint and objective functions, on every
// lid (the square's corners make the rim geometry piecewise), from a start
// as the MPC sets it (lid turned, knot 0 pulled toward a measured hand).
#include "optimization/gait/gait_problem.h"
#include "optimization/gait/gait_trajectory.h"
#include "sim/kinematics/grasp_pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <tuple>

namespace t2m::optimization {
namespace {

// A K = 12 problem on the shape under test, the cycle or a receding
// horizon from knot 5 (its terminal pull on), and a point off its guess so
// that every term (θ_k, θ_start, Δ) is non-trivial.
class GaitProblemTest
    : public ::testing::TestWithParam<std::tuple<std::string, bool>> {
 protected:
  GaitProblemTest() : scene_(Params(std::get<0>(GetParam()))) {
    GaitNlpParams params;
    params.knots = 12;
    GaitHorizon horizon;
    horizon.receding = std::get<1>(GetParam());
    horizon.phase = 5;
    problem_ =
        std::make_unique<GaitProblem>(scene_, DefaultGait(), params, horizon);
    const sim::JointValues terminal = RestPose(scene_);
    problem_->SetTerminal(&terminal, 3.0);
  }
  static sim::SceneParams Params(const std::string& shape) {
    sim::SceneParams sp;
    sp.lid.shape = sim::ParseLidShape(shape);
    return sp;
  }
  std::vector<double> PerturbedGuess(unsigned seed) const {
    std::vector<double> x = problem_->InitialGuess();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> noise(-0.02, 0.02);
    for (double& v : x) v += noise(rng);
    return x;
  }
  const sim::Scene scene_;
  std::unique_ptr<GaitProblem> problem_;
};

TEST_P(GaitProblemTest, JacobianMatchesFiniteDifferences) {
  GaitProblem& problem = *problem_;
  // The MPC's start: faces where the lid is now, two holds kept from before.
  HeldContacts held;
  held.held = {true, false, true, false, false};
  held.psi = {0.3, 0, 2.0, 0, 0};
  problem.SetStart(0.4, nullptr, 0, &held);
  const std::vector<double> x = PerturbedGuess(3);
  const int n = problem.num_variables(), m = problem.num_constraints();
  std::vector<double> values(problem.num_jacobian_nonzeros());
  problem.JacobianValues(x.data(), values.data());
  std::vector<double> dense(static_cast<size_t>(n) * m, 0.0);
  for (size_t e = 0; e < values.size(); ++e)
    dense[problem.JacobianRows()[e] * n + problem.JacobianColumns()[e]] +=
        values[e];
  const double h = 1e-6;
  std::vector<double> gp(m), gm(m);
  double worst = 0;
  for (int c = 0; c < n; ++c) {
    std::vector<double> xp = x, xm = x;
    xp[c] += h;
    xm[c] -= h;
    problem.Constraints(xp.data(), gp.data());
    problem.Constraints(xm.data(), gm.data());
    for (int r = 0; r < m; ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * h);
      worst = std::max(worst, std::abs(fd - dense[r * n + c]));
      ASSERT_NEAR(dense[r * n + c], fd, 1e-5) << "row " << r << " column " << c;
    }
  }
  EXPECT_LT(worst, 1e-5);
}

TEST_P(GaitProblemTest, ObjectiveGradientMatchesFiniteDifferences) {
  GaitProblem& problem = *problem_;
  sim::JointValues hand = RestPose(scene_);  // the MPC's pull toward q
  problem.SetStart(0.4, &hand, 10);
  std::vector<double> x = problem.InitialGuess();
  std::vector<double> grad(x.size());
  problem.ObjectiveGradient(x.data(), grad.data());
  for (size_t c = 0; c < x.size(); ++c) {
    std::vector<double> xp = x, xm = x;
    xp[c] += 1e-6;
    xm[c] -= 1e-6;
    EXPECT_NEAR(
        grad[c],
        (problem.Objective(xp.data()) - problem.Objective(xm.data())) / 2e-6,
        1e-6);
  }
}

// ∇²(σf + λᵀg) against central differences of its gradient σ∇f + Jᵀλ
// (the analytic Jacobian, itself checked above).
TEST_P(GaitProblemTest, HessianOfTheLagrangianMatchesFiniteDifferences) {
  GaitProblem& problem = *problem_;
  sim::JointValues hand = RestPose(scene_);
  HeldContacts held;
  held.held = {false, true, false, true, true};
  held.psi = {0, 1.2, 0, 2.4, -2.0};
  problem.SetStart(0.4, &hand, 10, &held);
  const std::vector<double> x = PerturbedGuess(5);
  std::mt19937 rng(6);
  const int n = problem.num_variables(), m = problem.num_constraints();
  std::normal_distribution<double> normal(0, 1);
  std::vector<double> lambda(m);
  for (double& l : lambda) l = normal(rng);
  const double sigma = 0.7;
  auto gradient = [&](const std::vector<double>& at) {
    std::vector<double> g(n), values(problem.num_jacobian_nonzeros());
    problem.ObjectiveGradient(at.data(), g.data());
    for (double& v : g) v *= sigma;
    problem.JacobianValues(at.data(), values.data());
    for (size_t e = 0; e < values.size(); ++e)
      g[problem.JacobianColumns()[e]] +=
          lambda[problem.JacobianRows()[e]] * values[e];
    return g;
  };
  std::vector<double> values(problem.HessianRows().size());
  problem.HessianValues(x.data(), sigma, lambda.data(), values.data());
  std::vector<double> dense(static_cast<size_t>(n) * n, 0.0);
  for (size_t e = 0; e < values.size(); ++e) {
    const int r = problem.HessianRows()[e], c = problem.HessianColumns()[e];
    ASSERT_GE(r, c) << "not the lower triangle";
    dense[r * n + c] += values[e];
    if (r != c) dense[c * n + r] += values[e];
  }
  const double h = 1e-6;
  double worst = 0;
  for (int c = 0; c < n; ++c) {
    std::vector<double> xp = x, xm = x;
    xp[c] += h;
    xm[c] -= h;
    const std::vector<double> gp = gradient(xp), gm = gradient(xm);
    for (int r = 0; r < n; ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * h);
      worst = std::max(worst, std::abs(fd - dense[r * n + c]));
      ASSERT_NEAR(dense[r * n + c], fd, 1e-4 * (1 + std::abs(fd)))
          << "row " << r << " column " << c;
    }
  }
  EXPECT_LT(worst, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(
    ShapesAndHorizons, GaitProblemTest,
    ::testing::Combine(::testing::ValuesIn(sim::LidShapeNames()),
                       ::testing::Bool()),
    [](const auto& info) {
      return std::get<0>(info.param) +
             (std::get<1>(info.param) ? "_receding" : "_cycle");
    });

TEST(GaitProblem, RejectsBadParameters) {
  const sim::Scene scene(sim::SceneParams{});
  GaitNlpParams params;
  params.period = -1;
  try {
    GaitProblem problem(scene, DefaultGait(), params);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gait.period"), std::string::npos);
  }
}

}  // namespace
}  // namespace t2m::optimization
