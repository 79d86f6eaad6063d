// Running Ipopt on one GaitProblem: the options every gait solve shares,
// the warm-start options, and one solve from a primal(-dual) start with its
// status, timing and worst constraint violation. Internal to optimization/
// (GaitSolver and RecedingGaitSolver); it needs Ipopt's headers.
#ifndef T2M_OPTIMIZATION_GAIT_GAIT_IPOPT_H_
#define T2M_OPTIMIZATION_GAIT_GAIT_IPOPT_H_

#include <IpIpoptApplication.hpp>

#include "optimization/gait/gait_nlp.h"
#include "optimization/gait/gait_problem.h"

namespace t2m::optimization {

// An IpoptApplication set up from `params` (tolerances, iteration and time
// limits, Hessian); nullptr if Ipopt fails to initialize.
Ipopt::SmartPtr<Ipopt::IpoptApplication> MakeGaitIpopt(
    const GaitNlpParams& params);

// Warm (primal-dual start close to the previous barrier problem, at most
// `warm_iterations`) or cold (the full iteration budget).
void SetGaitWarmStart(Ipopt::IpoptApplication& app, const GaitNlpParams& params,
                      bool warm, int warm_iterations);

// One solve of `problem` (its start already set) from `begin` (with
// multipliers when warm). `solution` receives the final primal-dual point
// when Ipopt returned one (empty otherwise).
GaitSolveResult RunGaitIpopt(Ipopt::IpoptApplication& app, GaitProblem& problem,
                             GaitWarmStart begin, bool exact_hessian,
                             GaitWarmStart& solution);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_GAIT_IPOPT_H_
