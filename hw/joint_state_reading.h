// Reading a hand's JointState message in the policy's joint order: what
// deploy measures each cycle and where its targets start.
#ifndef T2M_HW_JOINT_STATE_READING_H_
#define T2M_HW_JOINT_STATE_READING_H_

#include "hw/messages.h"
#include "sim/scene/shadow_hand_spec.h"

namespace t2m::hw {

// Joint positions and velocities of a state message in policy order; a
// state missing a finger joint throws std::runtime_error naming it.
void ReadJointState(const msg::JointState& s, sim::JointValues* q,
                    sim::JointValues* qd);

// Where deploy's targets start: the set points the hand reports it holds
// (so measurement noise never becomes a step command), or `measured` from a
// hand that sends none or an incomplete set (logged).
sim::JointValues StartTargets(const msg::JointState& s,
                              const sim::JointValues& measured);

}  // namespace t2m::hw

#endif  // T2M_HW_JOINT_STATE_READING_H_
