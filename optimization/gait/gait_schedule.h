// A finger gait as data: phases, each with a relative duration and the
// fingers that hold the lid in it (the rest swing to their next contact).
// Loaded from YAML (configs/gaits/*.yaml) so that users can define gaits,
// and resolved onto the NLP's K knots.
#ifndef T2M_OPTIMIZATION_GAIT_GAIT_SCHEDULE_H_
#define T2M_OPTIMIZATION_GAIT_GAIT_SCHEDULE_H_

#include <array>
#include <string>
#include <vector>

#include "sim/scene/shadow_hand_spec.h"

namespace t2m::optimization {

using FingerSet = std::array<bool, sim::kNumFingers>;

struct GaitPhase {
  std::string name;
  double duration = 1.0;  // relative weight within the cycle (> 0)
  FingerSet contact{};    // fingers holding the lid in this phase
};

struct GaitSchedule {
  std::string name;
  std::vector<GaitPhase> phases;
  int min_holding = 3;  // fingers on the lid at every instant
};

// Five-finger hold, then index+middle reposition, hold, ring+little
// reposition, hold, thumb repositions while the four fingers hold.
GaitSchedule DefaultGait();

// From YAML text: `name`, optional `min_holding`, and `phases`, a list of
// {name, duration, contact: [FF, MF, RF, LF, TH]}. Throws
// std::invalid_argument naming the offending entry; the result is validated.
GaitSchedule ParseGaitSchedule(const std::string& yaml_text);
GaitSchedule LoadGaitSchedule(const std::string& path);

// Throws std::invalid_argument unless every phase holds with at least
// min_holding fingers and every finger both holds and swings in the cycle.
void ValidateGait(const GaitSchedule& gait);

// The schedule on K knots (knot k at time k·T/K).
struct KnotSchedule {
  int knots = 0;
  std::vector<FingerSet> contact;  // [k][f]
  // For a holding finger: the knot where its current hold began, and whether
  // that was in the previous cycle (the hold wraps past the cycle's end).
  std::vector<std::array<int, sim::kNumFingers>> hold_start;
  std::vector<std::array<bool, sim::kNumFingers>> hold_wraps;
  std::vector<int> phase;  // phase index of each knot
  // false: a receding horizon (RecedingKnots), not a cycle. Its holds do not
  // wrap past the end; hold_wraps[k][f] then means the hold began before
  // the horizon (hold_start 0) and keeps a measured rim point.
  bool periodic = true;
};

// Throws std::invalid_argument if K is too small to give every phase a knot.
KnotSchedule ResolveKnots(const GaitSchedule& gait, int knots);

// The cycle's K knots from cycle knot `phase` on (knot k of the horizon is
// cycle knot (phase + k) mod K), as a horizon that does not close. Throws
// std::invalid_argument unless 0 <= phase < K and `cycle` is periodic.
KnotSchedule RecedingKnots(const KnotSchedule& cycle, int phase);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_GAIT_SCHEDULE_H_
