// Initial position [L2221-2387]: the front wheel 0.1 in before hub point 2
// on the approach, the rest of the vehicle from the approach slope; tracked vehicles back off until
// the front spridler clears its profile; the trailer hangs behind on hub profile 3.
#include <cmath>

#include "models/obstacle/atn2.hpp"
#include "models/obstacle/crossing.hpp"

namespace sweep::models::obstacle {
namespace {

inline constexpr double start_offset_in = 0.1;            // D14: "1/10 inches" before hub point 2
inline constexpr double spridler_interference_in = 0.1;   // E < -0.1
inline constexpr int max_backoffs = 1000;

void place_prime_mover(const Vehicle& v, const Geometry& g, State& s, double c, double sn, const Options& o) {
    const HubProfile& hub = g.hub[front];
    if (!v.bogie[0]) {
        s.x_support[0] = s.x_wheel[0][0];
        s.z_support[0] = s.z_wheel[0][0];
    } else {
        s.x_wheel[0][1] = s.x_wheel[0][0] - v.bogie_width_in[0] * c;
        s.z_wheel[0][1] = s.z_wheel[0][0] - v.bogie_width_in[0] * sn;
        s.x_support[0] = 0.5 * (s.x_wheel[0][0] + s.x_wheel[0][1]);
        s.z_support[0] = 0.5 * (s.z_wheel[0][0] + s.z_wheel[0][1]);
    }
    double theta = atn2(hub.d[0], -hub.e[0]);
    if (o.angle_snap) theta = snap(theta, angle_snap_rad);
    s.pitch[0] = theta;
    // D21: the listing stores the first bogie angle as absolute (= slope) although MOVEB and FORCES
    // read it as relative; the port stores the relative angle, 0 here (identical at grade 0).
    s.beam[0] = 0.0;
    const Polar& p1 = v.to_support[0];
    s.x_cg[0] = s.x_support[0] - p1.r * std::cos(p1.angle + theta);
    s.z_cg[0] = s.z_support[0] - p1.r * std::sin(p1.angle + theta);
    const Polar& p2 = v.to_support[1];
    s.x_support[1] = s.x_cg[0] + p2.r * std::cos(p2.angle + theta);
    s.z_support[1] = s.z_cg[0] + p2.r * std::sin(p2.angle + theta);
}

}  // namespace

State initial_position(const Vehicle& v, const Geometry& g, const Options& o) {
    State s;
    s.nw.fill(BogieState::both);
    s.nw_previous.fill(BogieState::both);
    const HubProfile& hub = g.hub[front];
    const double c = -hub.e[0] / hub.length[0], sn = hub.d[0] / hub.length[0];  // cos, sin of the approach
    s.x_wheel[0][0] = hub.hx[1] - start_offset_in * c;
    s.z_wheel[0][0] = hub.hz[1] - start_offset_in * sn;
    place_prime_mover(v, g, s, c, sn, o);

    if (v.tracked) {  // front-spridler back-off (U23: hub points 2 and 4 of the spridler profile)
        const HubProfile& sp = g.hub[front_spridler];
        const Polar& p4 = v.to_support[front_spridler];
        for (int n = 0; n < max_backoffs; ++n) {
            const double xps = s.x_cg[0] + p4.r * std::cos(p4.angle + s.pitch[0]);
            const double zps = s.z_cg[0] + p4.r * std::sin(p4.angle + s.pitch[0]);
            const double e = wheel3(sp, xps, zps).elevation_in;
            if (e >= -spridler_interference_in) break;
            double backoff = 0.0;
            const double dx = sp.hx[3] - sp.hx[1];
            const double s1 = sn / c;
            const double s2 = dx != 0.0 ? (sp.hz[3] - sp.hz[1]) / dx : 0.0;
            if (dx != 0.0 && std::fabs(s1 - s2) > 1e-12) {
                const double x = (sp.hz[1] - zps + s1 * xps - s2 * sp.hx[1]) / (s1 - s2);
                const double z = zps + s1 * (x - xps);
                backoff = std::hypot(xps - x, zps - z);
            }
            // E4 (zero-length face line) or no progress: back off by the interference, at least 0.1 in
            if (!(backoff > spridler_interference_in)) backoff = std::max(-e, spridler_interference_in);
            s.x_wheel[0][0] -= backoff * c;
            s.z_wheel[0][0] -= backoff * sn;
            place_prime_mover(v, g, s, c, sn, o);
        }
    }

    // second support (step d)
    const double theta = s.pitch[0];
    if (!v.bogie[1]) {
        s.x_wheel[1][0] = s.x_support[1];
        s.z_wheel[1][0] = s.z_support[1];
    } else {
        const double half = 0.5 * v.bogie_width_in[1];
        s.x_wheel[1][0] = s.x_support[1] + half * std::cos(theta);
        s.z_wheel[1][0] = s.z_support[1] + half * std::sin(theta);
        s.x_wheel[1][1] = s.x_support[1] - half * std::cos(theta);
        s.z_wheel[1][1] = s.z_support[1] - half * std::sin(theta);
        s.beam[1] = 0.0;  // relative (D21)
    }
    // hitch (step e)
    s.x_hitch = s.x_cg[0] + v.cg_to_hitch.r * std::cos(v.cg_to_hitch.angle + theta);
    s.z_hitch = s.z_cg[0] + v.cg_to_hitch.r * std::sin(v.cg_to_hitch.angle + theta);
    // trailer (steps f-g)
    if (v.unit_count == 2) {
        constexpr int t = trailer_axle;
        s.pitch[1] = theta;
        const Placement p = wheel2(g.hub[t], g, 0, v.to_support[t].r, s.x_hitch, s.z_hitch, o.wheel2_halvings,
                                   o.angle_snap);
        s.x_support[t] = p.x_in;
        s.z_support[t] = p.z_in;
        s.element[t][0] = s.element[t][1] = p.element;
        s.x_wheel[t][0] = p.x_in;
        s.z_wheel[t][0] = p.z_in;
        if (v.bogie[t]) {
            const double half = 0.5 * v.bogie_width_in[t];
            s.x_wheel[t][0] = p.x_in + half * std::cos(theta);
            s.z_wheel[t][0] = p.z_in + half * std::sin(theta);
            s.x_wheel[t][1] = p.x_in - half * std::cos(theta);
            s.z_wheel[t][1] = p.z_in - half * std::sin(theta);
            s.beam[t] = 0.0;
        }
        s.x_cg[1] = s.x_hitch + v.hitch_to_cg2.r * std::cos(v.hitch_to_cg2.angle + theta);
        s.z_cg[1] = s.z_hitch + v.hitch_to_cg2.r * std::sin(v.hitch_to_cg2.angle + theta);
    }
    // step h: slopes under the wheels
    for (int i = 0; i < v.support_count; ++i) {
        s.slope[i][0] = theta;
        if (v.bogie[i]) s.slope[i][1] = theta;
    }
    return s;
}

}  // namespace sweep::models::obstacle
