// Re-solve time of the receding-horizon MPC's NLP (issue 35 target: p95 <
// 100 ms on one core). Per lid shape: the cold cycle, then `solves`
// receding horizons, each `replan` knots after the last, from the state the
// previous plan predicts there (knot 0 from its command, the lid from its
// angle plus a drift, the holds that run on from its pads) with a joint
// error as measured joints have. Warm-started as in the controller.
// Usage: receding_resolve [solves=40] [replan=4] [hand_limits=0]
//        [drift=0.1 of each step the lid lags] [joint_error=0.005 rad]
//        [lid_start=0 rad, where the lid is at the first horizon]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "optimization/gait/gait_nlp.h"
#include "optimization/gait/hold_locator.h"
#include "optimization/receding/receding_solver.h"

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
  const int solves = argc > 1 ? std::atoi(argv[1]) : 40;
  const int replan = argc > 2 ? std::atoi(argv[2]) : 4;
  const bool hand_limits = argc > 3 && std::atoi(argv[3]) != 0;
  const double drift = argc > 4 ? std::atof(argv[4]) : 0.1;  // of each step
  for (const char* shape : {"cylinder", "square", "hexagon"}) {
    sim::SceneParams sp;
    sp.lid.shape = sim::ParseLidShape(shape);
    const sim::Scene scene(sp);
    optimization::GaitNlpParams params;
    params.hand_velocity_limits = hand_limits;
    optimization::GaitSolver cycle(scene, optimization::DefaultGait(), params);
    const optimization::GaitSolveResult cold = cycle.Solve();
    if (!cold.ok()) {
      std::printf("%-8s cold cycle %s\n", shape, cold.solver_message.c_str());
      continue;
    }
    optimization::RecedingGaitSolver solver(scene, cold.trajectory,
                                            cycle.last_solution());
    optimization::HoldLocator locator(scene, params);
    const int knots = cold.trajectory.knots();
    std::mt19937 rng(1);
    const double joint_error = argc > 5 ? std::atof(argv[5]) : 0.005;  // rad
    const double lid_start = argc > 6 ? std::atof(argv[6]) : 0.0;      // rad
    std::normal_distribution<double> noise(0, joint_error);
    std::vector<double> seconds, iterations;
    int failed = 0;
    // The first horizon as the controller solves it: cold, where the lid is.
    optimization::GaitStart first;
    first.cold = true;
    first.lid_angle = lid_start;
    const optimization::GaitSolveResult initial = solver.Solve(first);
    if (!initial.ok()) {
      std::printf("%-8s first horizon at %.2f rad: %s\n", shape, lid_start,
                  initial.solver_message.c_str());
      continue;
    }
    optimization::GaitTrajectory plan = initial.trajectory;
    int plan_knot = 0;
    double turned = 0;
    for (int n = 0; n < solves; ++n) {
      const int knot = (n + 1) * replan;  // the horizon's gait-clock knot
      const int at = knot - plan_knot;    // in the current plan
      auto plan_lid = [&](int u) {
        const int cycles = u / knots;  // whole cycles past the plan's end
        return plan.start_lid_angle + plan.lid_angle[u % knots] +
               cycles * plan.rotation;
      };
      optimization::GaitStart start;
      start.phase = knot % knots;
      start.lid_angle =
          plan_lid(at) - drift * (plan_lid(at) - plan_lid(at - replan));
      start.has_hand = true;
      start.hand = plan.q[at % knots];
      start.hand_weight = 0.1;
      start.has_held = true;
      sim::JointValues measured = start.hand;
      // A measured joint is never outside its range.
      for (int j = 0; j < sim::kNumHandJoints; ++j)
        measured[j] =
            std::clamp(measured[j] + noise(rng), sim::kHandJoints[j].lower,
                       sim::kHandJoints[j].upper);
      const auto& s = cold.trajectory.schedule;
      for (int f = 0; f < sim::kNumFingers; ++f) {
        start.held.held[f] = s.contact[start.phase][f] &&
                             s.contact[(start.phase + knots - 1) % knots][f];
        if (start.held.held[f])
          start.held.psi[f] = locator.Psi(measured, start.lid_angle, f);
      }
      const optimization::GaitSolveResult r = solver.Solve(start);
      seconds.push_back(r.seconds);
      iterations.push_back(r.iterations);
      if (r.ok()) {
        plan = r.trajectory;
        plan_knot = knot;
        turned = start.lid_angle - lid_start;
      } else {
        ++failed;
        std::printf("  %s horizon %d (phase %d): %s after %d iterations\n",
                    shape, n, start.phase, r.solver_message.c_str(),
                    r.iterations);
      }
    }
    std::printf(
        "%-8s K=%d R=%d hand limits %s: cold cycle %.3f s (%d it, rotation "
        "%.3f rad); %d re-solves: median %.1f ms, p95 %.1f ms, max %.1f ms, "
        "median %.0f iterations, %d failed; planned lid %.2f rad in %.1f s\n",
        shape, knots, replan, hand_limits ? "on" : "off", cold.seconds,
        cold.iterations, cold.trajectory.rotation,
        static_cast<int>(seconds.size()), 1e3 * Percentile(seconds, 50),
        1e3 * Percentile(seconds, 95), 1e3 * Percentile(seconds, 100),
        Percentile(iterations, 50), failed, turned,
        solves * replan * cold.trajectory.dt());
  }
  return 0;
}
