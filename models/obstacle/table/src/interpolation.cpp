#include "models/obstacle/table/interpolation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "sweep/error.hpp"
#include "sweep/units.hpp"
#include "models/common/number_text.hpp"

namespace sweep::models::obstacle::table {

using models::fixed;

namespace {

// The bracketing interval of `q` on an ascending axis and the weight of its upper end.
struct Bracket {
    std::size_t lower = 0;
    std::size_t upper = 0;
    double t = 0.0;  // weight of `upper`
};

Bracket bracket(const std::vector<double>& axis, double q) {
    Bracket b;
    if (axis.size() == 1 || q <= axis.front()) return b;  // lower = upper = 0
    if (q >= axis.back()) {
        b.lower = b.upper = axis.size() - 1;
        return b;
    }
    const auto it = std::upper_bound(axis.begin(), axis.end(), q);  // first > q; q < back, so valid
    b.upper = static_cast<std::size_t>(it - axis.begin());
    b.lower = b.upper - 1;
    b.t = (q - axis[b.lower]) / (axis[b.upper] - axis[b.lower]);
    return b;
}

// The table prints HOVALS, AVALS and WVALS with 2 decimals: a node stands for +-0.005 around it, so
// a query that close outside the grid is clamped without a warning (an angle given in degrees
// never lands exactly on a printed radian value).
constexpr double print_resolution = 0.005;

// Clamps q to the axis and says so when it is beyond the printed resolution.
double clamp_to(const std::vector<double>& axis, double q, const std::string& what, const std::string& unit,
                double display_scale, std::vector<std::string>& warnings) {
    const double lo = axis.front(), hi = axis.back();
    if (q >= lo && q <= hi) return q;
    const double edge = q < lo ? lo : hi;
    if (std::fabs(q - edge) <= print_resolution) return edge;
    warnings.push_back(what + " " + fixed(q * display_scale, 2) + " " + unit + " is outside the table (" +
                       fixed(lo * display_scale, 2) + " to " + fixed(hi * display_scale, 2) + " " + unit +
                       "): clamped to " + fixed(edge * display_scale, 2) + " " + unit);
    return edge;
}

}  // namespace

InterpolatedValues interpolate(const LegacyTable& table, const ObstacleQuery& query, const std::string& file) {
    InterpolatedValues out;
    const double angle_rad = query.approach_angle_deg * units::deg_to_rad;
    const double h = clamp_to(table.heights_in, query.height_in, "height", "in", 1.0, out.warnings);
    const double a = clamp_to(table.angles_rad, angle_rad, "angle", "deg", units::rad_to_deg, out.warnings);
    const double w = clamp_to(table.widths_in, query.width_in, "width", "in", 1.0, out.warnings);
    const Bracket bh = bracket(table.heights_in, h);
    const Bracket ba = bracket(table.angles_rad, a);
    const Bracket bw = bracket(table.widths_in, w);

    for (int corner = 0; corner < 8; ++corner) {
        const bool uh = corner & 1, ua = corner & 2, uw = corner & 4;
        const double weight = (uh ? bh.t : 1.0 - bh.t) * (ua ? ba.t : 1.0 - ba.t) * (uw ? bw.t : 1.0 - bw.t);
        if (weight == 0.0) continue;
        const std::size_t ih = uh ? bh.upper : bh.lower, ia = ua ? ba.upper : ba.lower, iw = uw ? bw.upper : bw.lower;
        const GridNode& node = table.node(ih, ia, iw);
        const std::string where = "height " + fixed(table.heights_in[ih], 2) + " in, angle " +
                                  fixed(table.angles_rad[ia], 2) + " rad, width " + fixed(table.widths_in[iw], 2) + " in";
        if (!node.has_value) {
            throw FileInputError(file, "line " + std::to_string(node.line),
                                 "no value at " + where + " (" + node.note + "): cannot interpolate there");
        }
        if (node.solver_warning) {
            out.warnings.push_back("the table value at " + where + " (line " + std::to_string(node.line) +
                                   ") is flagged " + node.flag_text);
        }
        out.min_clearance_in += weight * node.min_clearance_in;
        out.max_force_lb += weight * node.max_force_lb;
        out.mean_force_lb += weight * node.mean_force_lb;
    }
    return out;
}

}  // namespace sweep::models::obstacle::table
