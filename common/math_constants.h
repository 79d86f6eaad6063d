// Angles used across the toolkit, so that no file spells π by hand.
#ifndef T2M_COMMON_MATH_CONSTANTS_H_
#define T2M_COMMON_MATH_CONSTANTS_H_

namespace t2m::common {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2 * kPi;  // one revolution, rad

}  // namespace t2m::common

#endif  // T2M_COMMON_MATH_CONSTANTS_H_
