// Solving one finger-gaiting cycle with Ipopt (limited-memory Hessian,
// exact sparse constraint Jacobian from GaitProblem). Ipopt's status is
// mapped to the toolkit's own SolveStatus, with iterations and time.
#ifndef T2M_OPTIMIZATION_GAIT_NLP_H_
#define T2M_OPTIMIZATION_GAIT_NLP_H_

#include <string>

#include "optimization/gait_params.h"
#include "sim/scene/scene.h"

namespace t2m::optimization {

enum class SolveStatus {
  kSolved,          // converged to tolerance
  kAcceptable,      // converged to Ipopt's "acceptable" tolerance
  kInfeasible,      // locally infeasible (no gait satisfies the constraints)
  kIterationLimit,  // stopped at max_iterations
  kTimeLimit,       // stopped at max_seconds
  kFailed,          // numerical trouble, evaluation error, ...
};
const char* SolveStatusName(SolveStatus status);

struct GaitSolveResult {
  SolveStatus status = SolveStatus::kFailed;
  std::string solver_message;  // Ipopt's own status name
  int iterations = 0;
  double seconds = 0;  // wall time of the Ipopt solve (not the IK guess)
  double objective = 0;
  double max_violation = 0;   // worst constraint violation at the solution
  GaitTrajectory trajectory;  // the last iterate (valid when solved)
  bool ok() const {
    return status == SolveStatus::kSolved || status == SolveStatus::kAcceptable;
  }
};

GaitSolveResult SolveGait(const sim::Scene& scene, const GaitSchedule& gait,
                          const GaitNlpParams& params);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_NLP_H_
