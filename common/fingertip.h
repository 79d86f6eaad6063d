// The Shadow Hand's distal pad, defined once for every layer: the MJCF
// builder makes the capsule and its sites from it, grasp IK aims those sites,
// and the soft-finger contact model takes its radius as the pad's curvature.
#ifndef T2M_COMMON_FINGERTIP_H_
#define T2M_COMMON_FINGERTIP_H_

namespace t2m::common {

// Radius of the distal capsule (m): the pad surface is this far from its axis.
inline constexpr double kFingertipRadius = 0.009;
// The capsule's axis in the distal link frame, along +z (m, without the caps).
inline constexpr double kFingertipAxisStart = 0.004;
inline constexpr double kFingertipAxisEnd = 0.017;
// The pad centre (and the tip-centre site behind it) sits mid-axis.
inline constexpr double kFingertipAxisMid =
    0.5 * (kFingertipAxisStart + kFingertipAxisEnd);
// With the pad flat against the rim's side, the tip-end site sits this far
// (m) straight below the tip-centre site.
inline constexpr double kTipAxisDrop = kFingertipAxisEnd - kFingertipAxisMid;

}  // namespace t2m::common

#endif  // T2M_COMMON_FINGERTIP_H_
