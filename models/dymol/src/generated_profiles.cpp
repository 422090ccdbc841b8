#include "models/dymol/generated_profiles.hpp"

#include <cmath>

namespace sweep::models::dymol {

double Crossing::total_length_in() const {
    // Main program: X=A1+A2+B1+B2+T1+T2+C1+C2+D1+D2+EE
    return approach_length_in + departure_length_in + ramp_length_in + exit_ramp_length_in +
           rail_top_width_in + exit_rail_top_width_in + gap_width_in + exit_gap_width_in +
           flangeway_width_in + exit_flangeway_width_in + middle_length_in;
}

double crossing_height_in(const Crossing& c, double x) {
    // FUNCTION XBUMP(IX), XISTB = IX*DSPACE.
    if (x <= c.approach_length_in) return 0.0;
    const double xx1 = c.approach_length_in;
    const double xx2 = xx1 + c.ramp_length_in;
    const double xx3 = xx2 + c.gap_width_in;
    const double xx4 = xx3 + c.rail_top_width_in;
    const double xx5 = xx4 + c.flangeway_width_in;
    const double xx6 = xx5 + c.middle_length_in;
    const double xx7 = xx6 + c.exit_flangeway_width_in;
    const double xx8 = xx7 + c.exit_rail_top_width_in;
    const double xx9 = xx8 + c.exit_gap_width_in;
    const double xx10 = xx9 + c.exit_ramp_length_in;
    const double surface = c.ramp_toe_step_in + c.ramp_rise_in;  // SM1+BH1: the crossing surface
    // The listing tests every segment in turn and the last true test wins; the segments are
    // disjoint, so the first match is the same answer.
    if (x >= xx1 && x <= xx2) return c.ramp_toe_step_in + c.ramp_rise_in / c.ramp_length_in * (x - xx1);
    if (x > xx2 && x <= xx3) return surface - c.gap_depth_in;
    if (x > xx3 && x <= xx4) return surface + c.rail_height_in;
    if (x > xx4 && x <= xx5) return surface - c.flangeway_depth_in;
    if (x > xx5 && x <= xx6) return surface;
    if (x > xx6 && x <= xx7) return surface - c.exit_flangeway_depth_in;
    if (x > xx7 && x <= xx8) return surface + c.exit_rail_height_in;
    if (x > xx8 && x <= xx9) return surface - c.exit_gap_depth_in;
    if (x > xx9 && x <= xx10) return surface - c.exit_ramp_rise_in / c.exit_ramp_length_in * (x - xx9);
    return surface - (c.exit_ramp_rise_in + c.exit_ramp_toe_step_in);  // x > XX10
}

double bump_height_in(const Bumps& b, double x) {
    // FUNCTION FBUMP(IX): XFAKE(3)=STRBMP, (4)=NMBMPS, (5)=BMPHT, (6)=BMPWDT, (7)=BMPSPA.
    if (b.width_in == 0.0) return 0.0;
    if (b.start_in <= 0.0) return 0.0;
    if (b.count == 0) return 0.0;
    if (x < b.start_in) return 0.0;  // XFAKE(11) (a start offset) is 0
    const double last_end = b.start_in + static_cast<double>(b.count - 1) * b.spacing_in + b.width_in;
    if (x > last_end) return 0.0;
    double height = 0.0;
    for (long long k = 0; k < b.count; ++k) {
        const double x1 = b.start_in + static_cast<double>(k) * b.spacing_in;
        const double x2 = x1 + b.width_in;
        if (x >= x1 && x <= x2) height = b.height_in * std::sin(units::listing_two_pi * (x - x1) / (x2 - x1));
    }
    return height;
}

}  // namespace sweep::models::dymol
