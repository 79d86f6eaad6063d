// Ipopt solve time and iterations for one finger-gaiting cycle, per lid
// shape and knot count (target: < 2 s for K = 20 on one core), and the Ceres
// grasp IK. Run: build/benchmarks/gait_benchmark (medians of 3 repetitions).
#include <benchmark/benchmark.h>

#include "optimization/gait/gait_nlp.h"
#include "optimization/grasp/grasp_ik.h"
#include "sim/kinematics/grasp_pose.h"

namespace t2m::optimization {
namespace {

const char* kShapes[] = {"cylinder", "square", "hexagon"};

void BM_GaitSolve(benchmark::State& state) {
  sim::SceneParams sp;
  sp.lid.shape = sim::ParseLidShape(kShapes[state.range(0)]);
  const sim::Scene scene(sp);
  GaitNlpParams params;
  params.knots = static_cast<int>(state.range(1));
  GaitSolveResult result;
  for (auto _ : state) result = SolveGait(scene, DefaultGait(), params);
  state.SetLabel(std::string(kShapes[state.range(0)]) + " " +
                 result.solver_message);
  state.counters["iterations"] = result.iterations;
  state.counters["ipopt_s"] = result.seconds;
  state.counters["rotation_rad"] = result.trajectory.rotation;
}
BENCHMARK(BM_GaitSolve)
    ->ArgsProduct({{0, 1, 2}, {20, 40}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

void BM_GraspIk(benchmark::State& state) {
  sim::SceneParams sp;
  sp.lid.shape = sim::ParseLidShape(kShapes[state.range(0)]);
  const sim::Scene scene(sp);
  sim::DataPtr data = sim::MakeData(scene.model());
  const GraspTargets targets =
      RimGraspTargets(scene, sim::ContactAngles(scene), 0.0, {});
  double worst = 0;
  for (auto _ : state)
    worst =
        SolveGraspIk(scene, data.get(), targets, RestPose(scene)).worst_error;
  state.SetLabel(kShapes[state.range(0)]);
  state.counters["worst_mm"] = 1e3 * worst;
}
BENCHMARK(BM_GraspIk)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace t2m::optimization
