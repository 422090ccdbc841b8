// Trailer placement in MOVEB [L3852-3940]: the trailer hangs on the hitch and
// its support sits on hub profile 3, found with WHEEL2 at the right distance behind the hitch.
#include <cmath>

#include "models/obstacle/atn2.hpp"
#include "models/obstacle/moveb.hpp"
#include "sweep/units.hpp"

namespace sweep::models::obstacle {
namespace {

inline constexpr double legacy_wheel_tolerance_in = 0.1;  // "both wheel centres within 1/10 inch"

double direction(const State& s, double x, double z) { return atn2(z - s.z_hitch, x - s.x_hitch); }

void trailer_cg(const Vehicle& v, State& s) {
    s.x_cg[1] = s.x_hitch + v.hitch_to_cg2.r * std::cos(v.hitch_to_cg2.angle + s.pitch[1]);
    s.z_cg[1] = s.z_hitch + v.hitch_to_cg2.r * std::sin(v.hitch_to_cg2.angle + s.pitch[1]);
}

}  // namespace

void place_trailer(const Vehicle& v, const Geometry& g, State& s, const Options& o) {
    constexpr int t = trailer_axle;
    const HubProfile& hub = g.hub[t];
    const int search = s.element[rear][0];  // IHUB = IH(2,1): the prime mover's rear-wheel element
    auto put = [&](int j, double distance) {
        const Placement p = wheel2(hub, g, search, distance, s.x_hitch, s.z_hitch, o.wheel2_halvings, o.angle_snap);
        s.x_wheel[t][j] = p.x_in; s.z_wheel[t][j] = p.z_in;
        s.element[t][j] = p.element;
        s.slope[t][j] = p.slope_rad;
    };
    if (!v.bogie[t]) {
        put(0, v.to_limit_wheel[t][0].r);
        s.x_support[t] = s.x_wheel[t][0]; s.z_support[t] = s.z_wheel[t][0];
        s.pitch[1] = direction(s, s.x_support[t], s.z_support[t]) - v.to_limit_wheel[t][0].angle;
        s.nw[t] = BogieState::both;
        trailer_cg(v, s);
        return;
    }
    const double b = v.bogie_width_in[t], half = 0.5 * b;
    const double up = v.limit_up_rad[t], down = v.limit_down_rad[t];
    // test 1: front wheel only, beam at its CCW limit
    put(0, v.to_limit_wheel[t][0].r);
    double pitch = direction(s, s.x_wheel[t][0], s.z_wheel[t][0]) - v.to_limit_wheel[t][0].angle;
    double xr = s.x_wheel[t][0] - b * std::cos(up + pitch), zr = s.z_wheel[t][0] - b * std::sin(up + pitch);
    if (wheel3(hub, xr, zr).elevation_in > 0.0) {
        s.nw[t] = BogieState::front_only;
        s.beam[t] = up;
        s.x_support[t] = s.x_wheel[t][0] - half * std::cos(up + pitch);
        s.z_support[t] = s.z_wheel[t][0] - half * std::sin(up + pitch);
        s.pitch[1] = pitch;
        trailer_cg(v, s);
        return;
    }
    // test 2: rear wheel only, beam at its CW limit
    put(1, v.to_limit_wheel[t][1].r);
    pitch = direction(s, s.x_wheel[t][1], s.z_wheel[t][1]) - v.to_limit_wheel[t][1].angle;
    double xf = s.x_wheel[t][1] + b * std::cos(down + pitch), zf = s.z_wheel[t][1] + b * std::sin(down + pitch);
    if (wheel3(hub, xf, zf).elevation_in > 0.0) {
        s.nw[t] = BogieState::rear_only;
        s.beam[t] = down;
        s.x_support[t] = s.x_wheel[t][1] + half * std::cos(down + pitch);
        s.z_support[t] = s.z_wheel[t][1] + half * std::sin(down + pitch);
        s.pitch[1] = pitch;
        trailer_cg(v, s);
        return;
    }
    // test 3: both wheels. The listing iterates a secant-like update from BALMD without a cap (E6);
    // here: bisection on the relative beam angle in [BALMD, BALMU] of the front wheel's elevation with
    // the rear wheel on its profile (TEXT's description), to 0.1 in (legacy) or 1e-9 in (tight).
    const double tolerance = o.tolerance == ToleranceMode::legacy ? legacy_wheel_tolerance_in : 1e-9;
    const double zhb = -v.hitch_height_in + v.radius_in[t];
    double elevation = 0.0;
    auto front_elevation = [&](double beta) {
        const double x2 = v.x_in[t] - half * std::cos(beta), z2 = zhb - half * std::sin(beta);
        put(1, std::hypot(x2, z2));
        pitch = direction(s, s.x_wheel[t][1], s.z_wheel[t][1]) - atn2(z2, x2);
        xf = s.x_wheel[t][1] + b * std::cos(pitch + beta);
        zf = s.z_wheel[t][1] + b * std::sin(pitch + beta);
        const Elevation e = wheel3(hub, xf, zf);
        s.element[t][0] = e.element;
        return e.elevation_in;
    };
    double lo = down, hi = up, beta = down;
    for (int n = 0; n < 200; ++n) {
        beta = 0.5 * (lo + hi);
        elevation = front_elevation(beta);
        if (std::fabs(elevation) <= tolerance) break;
        if (elevation < 0.0) lo = beta;  // front wheel below its profile: lift it (CCW)
        else hi = beta;
    }
    s.x_wheel[t][0] = xf; s.z_wheel[t][0] = zf;
    s.slope[t][0] = wheel1(hub, g, s.element[t][0], xf, zf, o.angle_snap);
    s.nw[t] = BogieState::both;
    s.x_support[t] = 0.5 * (s.x_wheel[t][0] + s.x_wheel[t][1]);
    s.z_support[t] = 0.5 * (s.z_wheel[t][0] + s.z_wheel[t][1]);
    s.pitch[1] = std::remainder(pitch, 2.0 * units::pi);
    s.beam[t] = beta;  // relative to the trailer axis in every case (U12 port choice)
    trailer_cg(v, s);
}

}  // namespace sweep::models::obstacle
