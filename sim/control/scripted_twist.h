// A hand-written squeeze-and-rotate controller, a four-phase finger gait
// through keyframes solved by grasp IK: close from the pre-grasp onto the
// rim, turn (the squeeze carried `stroke` rad along the rim), lift off
// radially, and return to the pre-grasp clear of the rim; repeat.
// It proves the environment can be solved at all and drives demos and
// hardware tests until a learned policy exists.
#ifndef T2M_SIM_CONTROL_SCRIPTED_TWIST_H_
#define T2M_SIM_CONTROL_SCRIPTED_TWIST_H_

#include <array>
#include <vector>

#include "sim/control/controller.h"
#include "sim/scene/scene.h"

namespace t2m::sim {

struct ScriptedTwistParams {
  double squeeze = -0.004;  // m, pad offset into the rim while turning
  double stroke = 0.35;     // rad of lid rotation per stroke
  int close_steps = 15;     // policy steps per phase
  int turn_steps = 30;
  int lift_steps = 6;
  int return_steps = 12;
  double hover_standoff = 0.006;  // m, as the env's pre-grasp
};

class ScriptedTwistController : public Controller {
 public:
  ScriptedTwistController(const Scene& scene, const JointValues& pregrasp,
                          const ScriptedTwistParams& params = {});
  void Reset(const ControlContext& context) override {
    step_ = 0;
    action_scale_ = context.action_scale;
  }
  void Act(const ObservationLayout& layout, const double* obs,
           double* action) override;

 private:
  JointValues TargetAt(int step) const;

  ScriptedTwistParams params_;
  std::vector<JointValues> keyframes_;  // pregrasp, closed, turned, lifted
  std::vector<int> durations_;          // steps from keyframe i to i+1 (cyclic)
  int step_ = 0;
  double action_scale_ = ControlContext{}.action_scale;  // from Reset
};

}  // namespace t2m::sim

#endif  // T2M_SIM_CONTROL_SCRIPTED_TWIST_H_
