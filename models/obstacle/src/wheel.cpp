// WHEEL1, WHEEL2 [L4244-4369]; WHEEL3 is inline in geometry.hpp (ELEVAT calls it most).
#include <algorithm>
#include <cmath>

#include "models/obstacle/atn2.hpp"
#include "models/obstacle/geometry.hpp"
#include "sweep/units.hpp"

namespace sweep::models::obstacle {

double wheel1(const HubProfile& hub, const Geometry& g, int ih, double xw, double zw, bool angle_snap) {
    const double threshold = angle_snap ? angle_snap_rad : -1.0;
    if (hub.a[ih] != 1.0) return snap(hub.line_direction[ih], threshold);  // direction of the line
    const double normal = snap(atn2(zw - g.oz[ih], xw - g.ox[ih]), threshold);  // corner -> centre
    return normal - 0.5 * units::pi;
}

Placement wheel2(const HubProfile& hub, const Geometry& g, int max_element, double distance, double xp1,
                 double zp1, int halvings, bool angle_snap) {
    const double threshold = angle_snap ? angle_snap_rad : -1.0;
    const double r12sq = distance * distance;
    int ih2 = max_element;
    for (int i = 0; i <= max_element && i < breakpoints; ++i) {  // U26: hub points 1..IHUB
        const double dsq = (hub.hx[i] - xp1) * (hub.hx[i] - xp1) + (hub.hz[i] - zp1) * (hub.hz[i] - zp1);
        if (dsq <= r12sq) {
            ih2 = std::max(i - 1, 0);
            break;
        }
    }
    while (ih2 > 0 && hub.kind[ih2] == ElemKind::point) --ih2;  // E14: never a point element
    Placement p;
    p.element = ih2;
    if (hub.a[ih2] != 1.0) {  // line: intersect z = S x + T with the circle about P1
        const double s = hub.line_slope[ih2], t = hub.line_intercept[ih2];
        const double a = s * s + 1.0;
        const double b = s * (t - zp1) - xp1;
        const double c = (t - zp1) * (t - zp1) + xp1 * xp1 - r12sq;
        const double boa = b / a, coa = c / a;
        const double root = std::sqrt(std::max(boa * boa - coa, 0.0));
        const double x1 = (-boa >= 0.0) ? -boa + root : -boa - root;
        const double x2 = x1 != 0.0 ? coa / x1 : -boa;
        const double z1 = s * x1 + t, z2 = s * x2 + t;
        double xp2 = x2;
        if (x1 > xp1) xp2 = x2;
        if (x2 > xp1) xp2 = x1;
        if (!(x1 > xp1 || x2 > xp1)) {  // both behind P1: prefer the one on the element, then the higher
            const double lo = hub.hx[ih2], hi = hub.hx[ih2 + 1];
            const bool in1 = x1 >= lo && x1 <= hi, in2 = x2 >= lo && x2 <= hi;
            if (!in1) xp2 = x2;
            if (!in2) xp2 = x1;
            if (in1 && in2) xp2 = (z1 >= z2) ? x1 : x2;
        }
        p.x_in = xp2;
        p.z_in = s * xp2 + t;
        p.slope_rad = snap(hub.line_direction[ih2], threshold);
        return p;
    }
    // arc about corner ih2, radius R: bisection on the arc angle (runs clockwise from b to b - a)
    const double r = hub.radius_in;
    const double chord = std::hypot(hub.hx[ih2 + 1] - hub.hx[ih2], hub.hz[ih2 + 1] - hub.hz[ih2]);
    const double arc = 2.0 * std::asin(std::min(1.0, 0.5 * chord / r));
    double start = snap(atn2(hub.hz[ih2] - g.oz[ih2], hub.hx[ih2] - g.ox[ih2]), threshold);
    if (start <= -0.5 * units::pi) start += 2.0 * units::pi;
    double high = start, low = start - arc;
    double xm = hub.hx[ih2], zm = hub.hz[ih2];
    for (int n = 0; n < halvings; ++n) {
        const double mid = 0.5 * (high + low);
        xm = g.ox[ih2] + r * std::cos(mid);
        zm = g.oz[ih2] + r * std::sin(mid);
        const double rm2 = (xm - xp1) * (xm - xp1) + (zm - zp1) * (zm - zp1);
        if (rm2 > r12sq) high = mid;
        else if (rm2 == r12sq) break;
        else low = mid;
    }
    p.x_in = xm;
    p.z_in = zm;
    p.slope_rad = snap(atn2(zm - g.oz[ih2], xm - g.ox[ih2]), threshold) - 0.5 * units::pi;
    return p;
}

}  // namespace sweep::models::obstacle
