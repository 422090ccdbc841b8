// OBGEOM: the obstacle polyline and the hub profiles (Figures II.A.3/4), and the geometry helpers
// WHEEL1/WHEEL2/WHEEL3.
//
// Ground-fixed ("primed") frame: origin at obstacle breakpoint 2 (the approach base corner of a
// mound, the approach edge of a ditch) before the rotation by the predominant slope; x' forward
// (direction of travel), z' up. A hub profile is the path of a wheel centre of radius R rolling on
// the obstacle: the obstacle offset by R, made of lines, arcs about obstacle corners and points.
//
// Indices are 0-based: obstacle/hub breakpoint i here is the listing's i+1 (1..10), element e joins
// breakpoints e and e+1 and is the listing's element e+1 (1..9).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "models/obstacle/vehicle.hpp"

namespace sweep::models::obstacle {

inline constexpr int breakpoints = 10;
inline constexpr int elements = 9;

enum class ElemKind { line, arc, point };

enum class HubCase { flat, mound_climb, mound_low, ditch_span, ditch_edge_bottom, ditch_wedge, ditch_normal };

struct HubProfile {
    std::array<double, breakpoints> hx{}, hz{};
    std::array<double, elements> length{};  // HFL
    std::array<ElemKind, elements> kind{};
    // The quadratic A x^2 + B x z + C z^2 + D x + E z + F = 0 of each element (HA..HF).
    std::array<double, elements> a{}, b{}, c{}, d{}, e{}, f{};
    // A line element (A = 0) as z = S x + T: S = -D/E, T = -F/E (the divisions WHEEL2/3 did per call)
    std::array<double, elements> line_slope{}, line_intercept{};
    // ATN2(D, -E): the direction of a line (or point) element (A != 1), unsnapped; WHEEL1/2 took it per call
    std::array<double, elements> line_direction{};
    double radius_in = 0.0;
    HubCase hub_case = HubCase::flat;
};

struct Obstacle {
    double height_in = 0.0;  // OBH, signed: negative for a ditch
    double approach_angle_deg = 180.0;  // OBAA
    double width_in = 0.0;   // OBW: top width of a mound, bottom width of a ditch
};

struct GeometryOptions {
    bool ditch_bottom_check = false;  // E2: legacy false (case D1 may pass below the ditch bottom)
    bool angle_snap = true;           // U4 in the slope rotation
};

struct Geometry {
    std::array<double, breakpoints> ox{}, oz{};  // obstacle breakpoints
    std::array<double, elements> ofl{}, oa{};    // obstacle element lengths and angles
    std::array<HubProfile, support_slots> hub;   // per support (only active ones are filled)
    std::array<bool, support_slots> active{};
    double step_in = 1.0;   // STEP
    double base_width_in = 0.0;  // WA
    bool flat = false;      // 180 deg (or zero height): no obstacle, E1/E9
};

// OBGEOM [L2527-2912]. `slope_rad` = atan(grade/100). obstacle.height_in is signed (ditch < 0).
Geometry obgeom(const Vehicle& vehicle, const Obstacle& obstacle, double slope_rad,
                const GeometryOptions& options = {});

// WHEEL3 [L4370-4412]: elevation of point (xp, zp) above hub profile `hub` (> 0: above); sets the
// element index under the point and the profile height.
struct Elevation {
    double elevation_in = 0.0;  // ELEV
    int element = 0;            // IH
    double profile_z_in = 0.0;  // ZPROF
};
// Inline: ELEVAT calls it for every wheel at every residual evaluation of MOVEB.
inline Elevation wheel3(const HubProfile& hub, double xp, double zp) {
    // IH: HX(IH) <= XP < HX(IH+1); outside [HX1, HX10] element 1 or 9 is extrapolated.
    int ih = elements - 1;
    for (int i = 0; i < breakpoints; ++i) {
        if (hub.hx[i] > xp) {
            ih = std::max(i - 1, 0);
            break;
        }
    }
    double zprof = 0.0;
    if (hub.a[ih] != 1.0) {  // line
        const double s = hub.line_slope[ih], t = hub.line_intercept[ih];
        zprof = s * xp + t;
    } else {  // arc: upper branch of z^2 + E z + (x^2 + D x + F) = 0
        const double b = 0.5 * hub.e[ih];
        const double c = xp * xp + hub.d[ih] * xp + hub.f[ih];
        const double disc = std::max(b * b - c, 0.0);  // E16: clamp at the element ends
        zprof = -b + std::sqrt(disc);
    }
    return {zp - zprof, ih, zprof};
}

// WHEEL1 [L4244-4265]: ground slope under a wheel centre (xw, zw) on element `element`.
double wheel1(const HubProfile& hub, const Geometry& geometry, int element, double xw, double zw,
              bool angle_snap = true);

// WHEEL2 [L4266-4369]: the point on hub profile `hub` at distance `distance_in` behind (xp1, zp1),
// searching hub points up to `max_element`. `halvings`: bisection steps on arcs (U16: 10).
struct Placement {
    double x_in = 0.0, z_in = 0.0;
    int element = 0;
    double slope_rad = 0.0;  // PSLP2
};
Placement wheel2(const HubProfile& hub, const Geometry& geometry, int max_element, double distance_in,
                 double xp1, double zp1, int halvings, bool angle_snap = true);

}  // namespace sweep::models::obstacle
