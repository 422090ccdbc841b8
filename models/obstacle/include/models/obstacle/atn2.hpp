// ATN2 of the listing [L4527]: 0 when both arguments are 0, else atan2. (C++ atan2(+-0, -0) = +-pi.)
#pragma once

#include <cmath>

namespace sweep::models::obstacle {

inline double atn2(double y, double x) { return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x); }

// The listing's angle snaps (UNCERTAIN U4): |a| <= threshold -> 0.
inline double snap(double angle, double threshold) { return std::fabs(angle) <= threshold ? 0.0 : angle; }

inline constexpr double angle_snap_rad = 0.001;          // U4: WHEEL1/WHEEL2/OBGEOM/initial pitch
inline constexpr double profile_angle_snap_rad = 0.01;   // U4: bottom-profile angles (".BI" -> 0.01)

}  // namespace sweep::models::obstacle
