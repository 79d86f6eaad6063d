// The interface every controller implements (learned policies in rl/, the
// gait tracker in optimization/, scripted motions here), so that one
// evaluator and one hardware bridge run them all.
#ifndef T2M_SIM_CONTROLLER_H_
#define T2M_SIM_CONTROLLER_H_

#include "sim/observation_layout.h"

namespace t2m::sim {

class Controller {
 public:
  virtual ~Controller() = default;
  // Called at the start of every episode.
  virtual void Reset() {}
  // obs: the raw actor observation (layout as given); writes 22 actions in
  // [-1, 1].
  virtual void Act(const ObservationLayout& layout, const double* obs,
                   double* action) = 0;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_CONTROLLER_H_
