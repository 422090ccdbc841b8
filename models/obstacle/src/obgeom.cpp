// OBGEOM [L2527-2912]: obstacle breakpoints, hub profiles of every active support (mound cases M-A
// and M-B of Fig. II.A.3, ditch cases D1-D4 of Fig. II.A.4), rotation by the predominant slope,
// element lengths and quadratics, and STEP.
#include <algorithm>
#include <cmath>

#include "models/obstacle/atn2.hpp"
#include "models/obstacle/geometry.hpp"
#include "sweep/units.hpp"

namespace sweep::models::obstacle {
namespace {

// Obstacle polyline before the rotation.
void flat_profile(Geometry& g, double approach_run, double width, double departure_run) {
    g.ox = {-approach_run, 0, 0, 0, 0, width, width, width, width, width + departure_run};
    g.oz.fill(0.0);
    g.base_width_in = width;
}

void flat_hub(HubProfile& hub, const Geometry& g, double r) {
    hub.hx = g.ox;
    hub.hz.fill(r);
    hub.hub_case = HubCase::flat;
}

// Fig. II.A.3: the wheel centre over a mound of height h and face angle theta (> 0).
void mound_hub(HubProfile& hub, const Geometry& g, double r, double h, double theta) {
    const double sang = std::sin(theta), cang = std::cos(theta), tang2 = std::tan(0.5 * theta);
    auto& x = hub.hx;
    auto& z = hub.hz;
    x[0] = g.ox[0]; z[0] = r;
    x[4] = g.ox[4]; z[4] = h + r;  // above top corner 4/5
    x[5] = g.ox[5]; z[5] = h + r;  // above top corner 6/7
    x[9] = g.ox[9]; z[9] = r;
    z[3] = g.oz[3] + r * cang;
    if (z[3] >= r) {  // M-A: the wheel climbs the face
        hub.hub_case = HubCase::mound_climb;
        x[3] = g.ox[3] - r * sang;  // on the face normal at corner 4
        x[2] = g.ox[2] - r * tang2; z[2] = r;  // touching ground and face at the base corner
        x[1] = x[2]; z[1] = z[2];
        x[6] = g.ox[6] + r * sang; z[6] = g.oz[6] + r * cang;
        x[7] = g.ox[7] + r * tang2; z[7] = r;  // OCR-FIX: "-" in the OCR; geometry requires "+"
        x[8] = x[7]; z[8] = z[7];
    } else {  // M-B: low mound, the wheel on the flat touches corner 4 directly (line lost; geometry)
        hub.hub_case = HubCase::mound_low;
        const double d = std::sqrt(std::max(0.0, r * r - (r - h) * (r - h)));
        x[3] = g.ox[3] - d; z[3] = r;
        x[2] = x[1] = x[3]; z[2] = z[1] = z[3];
        x[6] = g.ox[6] + d; z[6] = r;
        x[7] = x[8] = x[6]; z[7] = z[8] = z[6];
    }
}

// Fig. II.A.4: the wheel centre over a ditch of depth -h (h < 0) and wall angle -theta (theta < 0).
void ditch_hub(HubProfile& hub, const Geometry& g, double r, double h, double theta, bool bottom_check) {
    const double sang = std::sin(theta), cang = std::cos(theta), tang = std::tan(theta);
    const double tang2 = std::tan(0.5 * theta);
    const double wa = g.base_width_in;
    auto& x = hub.hx;
    auto& z = hub.hz;
    x[0] = g.ox[0]; z[0] = r;
    x[1] = 0.0; z[1] = r;
    x[8] = wa; z[8] = r;
    x[9] = g.ox[9]; z[9] = r;
    x[2] = g.ox[2] - r * sang;  // = +R sin(theta'): centre on the approach-face normal at the edge
    x[7] = g.ox[7] + r * sang;
    auto edge_and_bottom = [&] {  // D2: pivoting on the edge, the wheel reaches the bottom first
        hub.hub_case = HubCase::ditch_edge_bottom;
        z[2] = r + h;
        x[2] = std::sqrt(std::max(0.0, r * r - (r + h) * (r + h)));  // line lost; arc about the edge
        x[3] = x[4] = x[2]; z[3] = z[4] = z[2];
        x[7] = wa - x[2]; z[7] = z[2];  // partly lost; symmetric
        x[5] = x[6] = x[7]; z[5] = z[6] = z[7];
    };
    if (x[2] >= x[7]) {  // D1: the wheel spans the opening, touching both edges
        const double xm = 0.5 * (g.ox[2] + g.ox[7]);
        const double zm = std::sqrt(std::max(0.0, r * r - (xm - x[1]) * (xm - x[1])));
        if (bottom_check && r - zm > -h) {  // E2 fixed mode: the sag exceeds the depth
            edge_and_bottom();
            return;
        }
        hub.hub_case = HubCase::ditch_span;
        for (int i = 2; i <= 7; ++i) { x[i] = xm; z[i] = zm; }
        return;
    }
    z[2] = g.oz[2] + r * cang;
    if (z[2] <= h + r) {
        edge_and_bottom();
        return;
    }
    z[7] = z[2];
    x[3] = g.ox[3] - r * tang2;  // = OX(4) + R tan(theta'/2): touching the approach face and bottom
    x[6] = g.ox[6] + r * tang2;
    if (x[3] >= x[6]) {  // D3: wedged between both faces before reaching the bottom (U6: geometry)
        hub.hub_case = HubCase::ditch_wedge;
        const double xm = 0.5 * (g.ox[3] + g.ox[6]);
        const double zm = z[2] + tang * (xm - x[2]);
        for (int i = 3; i <= 6; ++i) { x[i] = xm; z[i] = zm; }
    } else {  // D4: faces and bottom
        hub.hub_case = HubCase::ditch_normal;
        for (int i = 3; i <= 6; ++i) z[i] = r + h;
        x[4] = x[3];
        x[5] = x[6];
    }
}

void rotate(double& x, double& z, double slope, bool snap_phi) {
    const double rp = std::hypot(x, z);
    double phi = atn2(z, x);
    if (snap_phi) phi = snap(phi, angle_snap_rad);
    x = rp * std::cos(phi + slope);
    z = rp * std::sin(phi + slope);
}

void elements_of(HubProfile& hub, const Geometry& g, bool is_mound, bool is_flat) {
    const double r = hub.radius_in;
    for (int i = 0; i < elements; ++i) {
        const double dx = hub.hx[i + 1] - hub.hx[i], dz = hub.hz[i + 1] - hub.hz[i];
        const bool arc_slot = !is_flat && (is_mound ? (i == 3 || i == 5) : (i == 1 || i == 7));
        if (!arc_slot) {
            hub.length[i] = std::hypot(dx, dz);
        } else if (dx == 0.0 && dz == 0.0) {
            hub.length[i] = 0.0;
        } else {
            const double sprod = (hub.hx[i + 1] - g.ox[i + 1]) * (hub.hx[i] - g.ox[i]) +
                                 (hub.hz[i + 1] - g.oz[i + 1]) * (hub.hz[i] - g.oz[i]);
            hub.length[i] = r * std::acos(std::clamp(sprod / (r * r), -1.0, 1.0));  // E15: clamp
        }
        hub.a[i] = hub.b[i] = hub.c[i] = hub.d[i] = hub.e[i] = hub.f[i] = 0.0;
        if (hub.length[i] == 0.0) {
            hub.kind[i] = ElemKind::point;
        } else if (g.ofl[i] == 0.0) {  // arc about obstacle corner i
            hub.kind[i] = ElemKind::arc;
            hub.a[i] = 1.0;
            hub.c[i] = 1.0;
            hub.d[i] = -2.0 * g.ox[i];
            hub.e[i] = -2.0 * g.oz[i];
            hub.f[i] = g.ox[i] * g.ox[i] + g.oz[i] * g.oz[i] - r * r;
        } else {  // line through hub points i, i+1
            hub.kind[i] = ElemKind::line;
            hub.d[i] = dz;
            hub.e[i] = -dx;
            hub.f[i] = -(hub.d[i] * hub.hx[i] + hub.e[i] * hub.hz[i]);
        }
        hub.line_slope[i] = -hub.d[i] / hub.e[i];
        hub.line_intercept[i] = -hub.f[i] / hub.e[i];
        if (hub.a[i] != 1.0) hub.line_direction[i] = atn2(hub.d[i], -hub.e[i]);
    }
}

}  // namespace

Geometry obgeom(const Vehicle& v, const Obstacle& ob, double slope, const GeometryOptions& options) {
    Geometry g;
    const int nsusp = v.support_count;
    g.active[front] = g.active[rear] = true;
    g.active[trailer_axle] = v.unit_count == 2;
    g.active[front_spridler] = g.active[rear_spridler] = v.tracked;

    const double h = ob.height_in;
    const double theta = (180.0 - ob.approach_angle_deg) * units::deg_to_rad;  // OANG
    double runl = v.x_in[0] - v.x_in[nsusp - 1];  // RUNL
    if (v.bogie[0]) runl += 0.5 * v.bogie_width_in[0];
    if (v.bogie[nsusp - 1]) runl += 0.5 * v.bogie_width_in[nsusp - 1];
    const double spridler_overhang = v.tracked ? v.x_in[front_spridler] - v.x_in[front] : 0.0;  // U5

    // E1/E9: 180 deg or zero height is flat ground (the listing divides by zero at 180 deg).
    g.flat = theta == 0.0 || h == 0.0;
    const bool is_mound = theta > 0.0;
    if (g.flat) {
        flat_profile(g, runl + 1.0 + spridler_overhang, std::max(ob.width_in, 0.0), runl + 1.0);
    } else {
        const double tang = std::tan(theta);
        const double run = h / tang;  // > 0 for mounds and ditches
        g.base_width_in = ob.width_in + 2.0 * run;  // WA
        const double wa = g.base_width_in;
        if (is_mound) {
            const double tang2 = std::tan(0.5 * theta);
            const double corner = v.hub_radius_in[0] * tang2;  // EFTRAD(1)*TANG2 (U5)
            g.ox = {-runl - corner - 1.0 - spridler_overhang, 0, 0, run, run, wa - run, wa - run, wa, wa,
                    wa + runl + corner + 1.0};
        } else {
            g.ox = {-runl - 1.0, 0, 0, run, run, wa - run, wa - run, wa, wa, wa + runl + 1.0};
        }
        g.oz = {0, 0, 0, h, h, h, h, 0, 0, 0};
    }
    for (int k = 0; k < support_slots; ++k) {
        if (!g.active[k]) continue;
        auto& hub = g.hub[k];
        hub.radius_in = v.hub_radius_in[k];
        if (g.flat) flat_hub(hub, g, hub.radius_in);
        else if (is_mound) mound_hub(hub, g, hub.radius_in, h, theta);
        else ditch_hub(hub, g, hub.radius_in, h, theta, options.ditch_bottom_check);
    }

    // Rotation about breakpoint 2 by the predominant slope.
    for (int i = 0; i < breakpoints; ++i) {
        rotate(g.ox[i], g.oz[i], slope, false);
        for (int k = 0; k < support_slots; ++k)
            if (g.active[k]) rotate(g.hub[k].hx[i], g.hub[k].hz[i], slope, options.angle_snap);
    }

    // Lengths, angles, element kinds and quadratics.
    for (int i = 0; i < elements; ++i) g.ofl[i] = std::hypot(g.ox[i + 1] - g.ox[i], g.oz[i + 1] - g.oz[i]);
    const double face = g.flat ? 0.0 : theta;
    const std::array<double, elements> oa = {slope, 0, slope + face, 0, slope, 0, slope - face, 0, slope};
    for (int i = 0; i < elements; ++i) g.oa[i] = g.ofl[i] == 0.0 ? 0.0 : oa[i];
    for (int k = 0; k < support_slots; ++k)
        if (g.active[k]) elements_of(g.hub[k], g, is_mound, g.flat);

    // STEP = max(49 % of the shortest hub element of supports 1..NSUSP, 1 in).
    double step = 1000.0;
    for (int k = 0; k < nsusp; ++k)
        for (double len : g.hub[k].length)
            if (len != 0.0 && len < step) step = len;
    g.step_in = std::max(0.49 * step, 1.0);
    return g;
}

}  // namespace sweep::models::obstacle
