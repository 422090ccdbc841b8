// Named unit conversions and physical constants shared by the models. Each model computes in its
// source report's units (OBS78B and DYMOL: in, lb, s, rad; train: kips, in, s); these constants are
// the only place a conversion factor is written down.
#pragma once

namespace sweep::units {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double deg_to_rad = pi / 180.0;
inline constexpr double rad_to_deg = 180.0 / pi;

// Standard gravity in the reports' unit: 386.4 in/s^2 (all three listings use this value).
inline constexpr double g_in_per_s2 = 386.4;

// 1 mph = 5280*12/3600 in/s = 17.6 in/s.
inline constexpr double mph_to_in_per_s = 17.6;
inline constexpr double ft_to_in = 12.0;
inline constexpr double kip_to_lb = 1000.0;
inline constexpr double in_to_m = 0.0254;

}  // namespace sweep::units
