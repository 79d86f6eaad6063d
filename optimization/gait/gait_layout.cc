#include "optimization/gait/gait_layout.h"

namespace t2m::optimization {

double GaitContext::HoldStartAngle(const double* x, int k, int f) const {
  const int start = schedule->hold_start[k][f];
  return x[layout.ThetaIndex(start)] -
         (schedule->periodic && schedule->hold_wraps[k][f]
              ? x[layout.DeltaIndex()]
              : 0);
}

}  // namespace t2m::optimization
