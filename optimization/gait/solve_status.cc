#include "optimization/gait/solve_status.h"

namespace t2m::optimization {

const char* SolveStatusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved:
      return "solved";
    case SolveStatus::kAcceptable:
      return "acceptable";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kIterationLimit:
      return "iteration limit";
    case SolveStatus::kTimeLimit:
      return "time limit";
    case SolveStatus::kFailed:
      return "failed";
  }
  return "failed";
}

}  // namespace t2m::optimization
