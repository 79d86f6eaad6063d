// Re-solve time of the MPC's gait NLP (issue 16 target: median < 100 ms,
// p95 < 250 ms at K = 20). Per lid shape: one cold solve, then `cycles`
// re-solves from a drifting measured state, as the MPC sees it: the lid
// advanced by a fraction of the planned rotation (the hand loses some to
// slip) and the hand at the plan's first knot plus a small error. Each
// re-solve is warm-started from the previous solution (GaitSolver).
// Usage: mpc_resolve [cycles=30] [knots=20]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "optimization/gait/gait_nlp.h"
#include "optimization/gait/gait_trajectory.h"
#include "optimization/mpc/mpc_controller.h"

namespace {

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<size_t>(std::lround(p / 100 * (v.size() - 1)));
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  namespace optimization = t2m::optimization;
  namespace sim = t2m::sim;
  const int cycles = argc > 1 ? std::atoi(argv[1]) : 30;
  const int knots = argc > 2 ? std::atoi(argv[2]) : 20;
  for (const char* shape : {"cylinder", "square", "hexagon"}) {
    sim::SceneParams sp;
    sp.lid.shape = sim::ParseLidShape(shape);
    const sim::Scene scene(sp);
    optimization::GaitNlpParams params;
    params.knots = knots;
    optimization::GaitSolver solver(scene, optimization::DefaultGait(), params);
    const optimization::GaitSolveResult cold = solver.Solve();
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> slip(0.5, 1.0);
    std::normal_distribution<double> noise(0, 0.01);  // rad
    std::vector<double> seconds, iterations;
    int failed = 0;
    double angle = 0;
    optimization::GaitTrajectory plan = cold.trajectory;
    for (int c = 0; c < cycles && cold.ok(); ++c) {
      optimization::GaitStart start;
      angle += slip(rng) * plan.rotation;
      start.lid_angle = angle;
      start.has_hand = true;
      start.hand_weight = optimization::MpcParams{}.hand_weight;  // the MPC's
      start.hand = plan.q.front();
      for (double& q : start.hand) q += noise(rng);
      const optimization::GaitSolveResult r = solver.Solve(start);
      seconds.push_back(r.seconds);
      iterations.push_back(r.iterations);
      if (r.ok()) {
        plan = r.trajectory;
      } else {
        ++failed;
        std::printf(
            "  %s re-solve %d at lid %.3f rad: %s after %d iterations\n", shape,
            c, angle, r.solver_message.c_str(), r.iterations);
      }
    }
    std::printf(
        "%-8s K=%d cold %.3f s (%d it, %s, rotation %.3f rad); %d re-solves: "
        "median %.1f ms, p95 %.1f ms, max %.1f ms, median %.0f iterations, "
        "%d failed\n",
        shape, knots, cold.seconds, cold.iterations,
        cold.solver_message.c_str(), cold.trajectory.rotation,
        static_cast<int>(seconds.size()), 1e3 * Percentile(seconds, 50),
        1e3 * Percentile(seconds, 95), 1e3 * Percentile(seconds, 100),
        Percentile(iterations, 50), failed);
  }
  return 0;
}
