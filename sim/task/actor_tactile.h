// What the actor's tactile encoder may see of the readings, one rule for
// the env and for deploy (the real hand's readings arrive over DDS): with
// tactile.observation: contact a taxel farther than ε reads exactly ε ("no
// contact"); distance passes everything; pressure passes the pads'
// pressure readings, which the pressure encoder alone reads.
#ifndef T2M_SIM_TASK_ACTOR_TACTILE_H_
#define T2M_SIM_TASK_ACTOR_TACTILE_H_

#include "sim/sensing/tactile.h"
#include "sim/task/env_params.h"

namespace t2m::sim {

// Turns full readings into the actor's view in place.
void ApplyActorTactileView(const TactileParams& tactile,
                           TactileReadings& readings);

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_ACTOR_TACTILE_H_
