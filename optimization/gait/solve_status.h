// How an optimization ended, in the toolkit's own words (solver-neutral;
// optimization/gait/ipopt_status.h maps Ipopt's return codes onto it).
#ifndef T2M_OPTIMIZATION_GAIT_SOLVE_STATUS_H_
#define T2M_OPTIMIZATION_GAIT_SOLVE_STATUS_H_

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

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_SOLVE_STATUS_H_
