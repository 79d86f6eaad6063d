// Joint naming between the policy (22 finger joints in sim::kHandJoints
// order) and a hand on the wire. Everything is mapped by name, never by
// position: the real driver lists joint states alphabetically.
//
// The real Shadow Hand drives J1 and J2 of FF, MF, RF and LF with one motor
// (command J0 = J1 + J2, a tendon keeps J1 <= J2), so for HandKind::kReal the
// policy's 22 targets become 18 commands: 14 independent joints and four J0
// (rh_FFJ0 = FFJ1 + FFJ2); the hand's other two motors are the wrist's. A
// simulated hand that receives J0 splits it evenly, J1 = J2 = J0 / 2, which
// keeps J1 <= J2.
#ifndef T2M_HW_JOINT_MAP_H_
#define T2M_HW_JOINT_MAP_H_

#include <array>
#include <string>
#include <vector>

#include "sim/scene/shadow_hand_spec.h"

namespace t2m::hw {

enum class HandKind { kSimulated, kReal };
HandKind ParseHandKind(const std::string& name);  // "sim" | "real"

// The 24 joints a hand reports: the 22 finger joints, then rh_WRJ1, rh_WRJ2.
const std::vector<std::string>& StateJointNames();
// Command names for a hand: the 22 finger joints, or the real hand's 20.
std::vector<std::string> CommandJointNames(HandKind kind);
// The policy's targets as command values in CommandJointNames(kind) order.
std::vector<double> TargetsToCommand(HandKind kind,
                                     const sim::JointValues& targets);

// Index in sim::kHandJoints of a finger joint name, or -1.
int FingerJointIndex(const std::string& name);
// For "rh_FFJ0" ... "rh_LFJ0": the indices of J2 and J1; false otherwise.
bool CoupledJointIndices(const std::string& name, int* j2, int* j1);

// A named set of values (state or command) in policy order. Every finger
// joint must be present exactly once (directly or through its J0); names
// not in the table (e.g. the wrist) are ignored when `allow_extra`.
// Returns false and says why in `error`.
bool NamedToPolicyOrder(const std::vector<std::string>& names,
                        const std::vector<double>& values, bool allow_extra,
                        sim::JointValues* out, std::string* error);

}  // namespace t2m::hw

#endif  // T2M_HW_JOINT_MAP_H_
