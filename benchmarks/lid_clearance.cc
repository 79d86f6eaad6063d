// Can a lid turn past the pads at the pre-grasp? For each shape and size,
// the hand holds its pre-grasp targets (zero actions) while a constant
// opening torque acts on the lid for 2 s; prints how far the lid turned.
// A lid whose corners reach farther than the pads hover jams: turning it
// needs release-and-regrasp, not strokes (README, "Why no method turns the
// square"). Usage: lid_clearance [torque N·m, default 0.1]
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "sim/sensing/tactile_encoder.h"
#include "sim/task/env_assembly.h"

namespace t2m::sim {
namespace {

int Run(int argc, char** argv) {
  const double torque = argc > 1 ? std::atof(argv[1]) : 0.1;
  std::printf(
      "shape     radius  corner radius  lid turned in 2 s by %.2f N·m\n",
      torque);
  for (LidShape shape :
       {LidShape::kCylinder, LidShape::kSquare, LidShape::kHexagon})
    for (double radius : {0.030, 0.040, 0.045}) {
      EnvParams p;
      p.scene.lid.shape = shape;
      p.scene.lid.radius = radius;
      p.randomization.action_noise = p.randomization.joint_noise = false;
      p.init.lid_angle_range = p.init.joint_range = 0;
      p.virtual_torque.mode = VirtualTorqueMode::kOff;
      p.termination_distance = 1.0;  // keep stepping however far the lid goes
      const EnvAssembly assembly(p);
      const Scene& scene = assembly.scene();
      const std::unique_ptr<LidEnv> owned = assembly.MakeEnv();
      LidEnv& env = *owned;
      env.Reset(1);
      double corner = radius;
      for (const auto& c : scene.profile().Corners())
        corner = std::max(corner, std::hypot(c[0], c[1]));
      const double start = scene.LidAngle(env.data());
      const double zero[kNumHandJoints] = {};
      for (int t = 0; t < 120; ++t) {
        env.mutable_data()->xfrc_applied[6 * scene.index().lid_body + 5] =
            torque;
        env.Step(zero);
      }
      std::printf("%-9s %4.0f mm %8.1f mm %14.2f rad\n",
                  LidShapeName(shape).c_str(), radius * 1000, corner * 1000,
                  scene.LidAngle(env.data()) - start);
    }
  return 0;
}

}  // namespace
}  // namespace t2m::sim

int main(int argc, char** argv) { return t2m::sim::Run(argc, argv); }
