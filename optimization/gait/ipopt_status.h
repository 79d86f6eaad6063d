// Ipopt's return codes mapped onto SolveStatus, and Ipopt's own names for
// messages. Internal to optimization/: it needs Ipopt's headers, which the
// library does not export.
#ifndef T2M_OPTIMIZATION_GAIT_IPOPT_STATUS_H_
#define T2M_OPTIMIZATION_GAIT_IPOPT_STATUS_H_

#include <IpReturnCodes.hpp>

#include "optimization/gait/solve_status.h"

namespace t2m::optimization {

SolveStatus ToSolveStatus(Ipopt::ApplicationReturnStatus status);
// "Solve_Succeeded", "Infeasible_Problem_Detected", ...
const char* IpoptStatusName(Ipopt::ApplicationReturnStatus status);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_IPOPT_STATUS_H_
