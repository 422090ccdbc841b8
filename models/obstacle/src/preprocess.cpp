// Vehicle preprocessor, inline in the OBS78B main program [L1902-2071].
#include <cmath>

#include "models/obstacle/atn2.hpp"
#include "models/obstacle/vehicle.hpp"
#include "sweep/units.hpp"

namespace sweep::models::obstacle {
namespace {

Polar polar(double x, double z) { return {std::hypot(x, z), atn2(z, x)}; }

void copy_support(Vehicle& v, int i, const SupportInput& s) {
    v.x_in[i] = s.x_in;
    v.radius_in[i] = s.radius_in;
    v.hub_radius_in[i] = s.radius_in;
    v.bogie[i] = s.bogie.has_value();
    v.powered[i] = s.powered;
    v.braked[i] = s.braked;
    if (s.bogie) {
        v.bogie_width_in[i] = s.bogie->width_in;
        v.limit_up_rad[i] = s.bogie->limit_up_deg * units::deg_to_rad;
        v.limit_down_rad[i] = s.bogie->limit_down_deg * units::deg_to_rad;
    }
}

// RWLIM/TWLIM: the wheel centres at the bogie limits, "closest to the vehicle" (Fig. II.C.3).
void limit_wheels(Vehicle& v, int i, double xb, double zb) {
    v.to_limit_wheel[i][0] = v.to_support[i];
    v.to_limit_wheel[i][1] = {0.0, 0.0};
    if (!v.bogie[i]) return;
    const double half = 0.5 * v.bogie_width_in[i];
    v.to_limit_wheel[i][0] = polar(xb + half * std::cos(v.limit_up_rad[i]), zb + half * std::sin(v.limit_up_rad[i]));
    v.to_limit_wheel[i][1] = polar(xb - half * std::cos(v.limit_down_rad[i]), zb - half * std::sin(v.limit_down_rad[i]));
}

std::vector<Polar> bottom_polar(const std::vector<ProfilePoint>& points, double refht, double lowering,
                                bool snap_angles) {
    std::vector<Polar> out;
    out.reserve(points.size());
    for (const auto& p : points) {
        const double x = p.x_in;
        const double z = p.z_in - refht - lowering;  // YCLC -= REFHT1; YCLC -= BPRFDL
        double angle = (std::fabs(x) + std::fabs(z) == 0.0) ? 0.0 : atn2(z, x);  // CAW
        if (snap_angles) angle = snap(angle, profile_angle_snap_rad);
        out.push_back({std::hypot(x, z), angle});  // CRW
    }
    return out;
}

void loaded_prime_mover(Vehicle& v, const VehicleInput& in, double refht) {
    // The datum: every height of the vehicle file is above the ground, vehicle empty and at rest
    // (seed OCR lines 543-548, Sec. II.B.1; Table III.A.1 cards 3, 13, 14, 17, 20 at lines 1438,
    // 1384-1390, 1398, 1478-1481; Appendix B labels "VEH. CG ABOVE GROUND", "LOAD CG WRT GROUND",
    // lines 5038-5039). The listing subtracts REFHT1 from each (lines 1883-1899). Other datums were
    // tried on the published rows and are not supported: README.md "The vehicle-file datum".
    // The prime-mover CG with payload (CGFZ negative = downward).
    const double empty1 = -v.load_lb[0] - v.load_lb[1];  // CGFZ1
    const double cgx1 = -(v.load_lb[0] * v.x_in[0] + v.load_lb[1] * v.x_in[1]) / empty1;
    const double cgz1 = in.cg_height_in - refht;
    const double zee1 = in.payload.z_in - refht;
    v.cg_force_z_lb[0] = empty1 - in.payload.weight_lb;
    v.cg_x_in[0] = (empty1 * cgx1 - in.payload.weight_lb * in.payload.x_in) / v.cg_force_z_lb[0];
    v.cg_z_in[0] = (empty1 * cgz1 - in.payload.weight_lb * zee1) / v.cg_force_z_lb[0];
}

// The trailer (second unit), its CG with payload and polar vectors about the hitch.
void trailer_unit(Vehicle& v, const TrailerInput& t, double refht) {
    copy_support(v, trailer_axle, t.support);
    v.load_lb[2] = t.support.load_lb;
    v.tongue_weight_lb = t.tongue_weight_lb;
    v.payload2_lb = t.payload.weight_lb;
    const double empty2 = -v.load_lb[2] - t.tongue_weight_lb;  // CGFZ2
    const double cgx2 = -v.load_lb[2] * v.x_in[2] / empty2;
    const double cgz2 = t.cg_height_in - refht;
    const double zee2 = t.payload.z_in - refht;
    v.cg_force_z_lb[1] = empty2 - t.payload.weight_lb;
    v.cg_x_in[1] = (empty2 * cgx2 - t.payload.weight_lb * t.payload.x_in) / v.cg_force_z_lb[1];
    v.cg_z_in[1] = (empty2 * cgz2 - t.payload.weight_lb * zee2) / v.cg_force_z_lb[1];
    v.hitch_to_cg2 = polar(v.cg_x_in[1], v.cg_z_in[1]);
    const double xhb = v.x_in[2];
    const double zhb = -refht + v.radius_in[2];
    v.to_support[2] = polar(xhb, zhb);
    limit_wheels(v, trailer_axle, xhb, zhb);
}

}  // namespace

Vehicle preprocess(const VehicleInput& in, const PreprocessOptions& options) {
    Vehicle v;
    v.title = in.title;
    v.tracked = in.tracked;
    v.unit_count = in.trailer ? 2 : 1;
    v.support_count = in.trailer ? 3 : 2;
    v.hitch_height_in = in.hitch_height_in;
    const double refht = in.hitch_height_in;

    copy_support(v, front, in.supports[0]);
    copy_support(v, rear, in.supports[1]);
    v.load_lb[0] = in.supports[0].load_lb;
    v.load_lb[1] = in.supports[1].load_lb;
    v.payload1_lb = in.payload.weight_lb;

    loaded_prime_mover(v, in, refht);

    // Polar vectors about CG1. THETOH(1) in [-pi, pi).
    v.cg_to_hitch.r = std::hypot(v.cg_x_in[0], v.cg_z_in[0]);
    const double acg = atn2(v.cg_z_in[0], v.cg_x_in[0]);
    v.cg_to_hitch.angle = acg + units::pi;
    if (v.cg_to_hitch.angle >= units::pi) v.cg_to_hitch.angle = acg - units::pi;
    for (int i : {front, rear}) {
        const double xb = v.x_in[i] - v.cg_x_in[0];
        const double zb = -refht + v.radius_in[i] - v.cg_z_in[0];  // support point = wheel-centre height
        v.to_support[i] = polar(xb, zb);
        limit_wheels(v, i, xb, zb);
    }
    if (in.tracked) {
        for (int k = 0; k < 2; ++k) {
            const int i = front_spridler + k;
            const auto& s = in.spridlers[k];
            v.x_in[i] = s.x_in;
            v.radius_in[i] = s.radius_in;
            v.hub_radius_in[i] = s.radius_in;
            v.spridler_z_in[i] = s.z_in - refht;  // ZS -= REFHT1
            v.powered[i] = {s.powered, false};
            v.braked[i] = {s.braked, false};
            v.to_support[i] = polar(s.x_in - v.cg_x_in[0], v.spridler_z_in[i] - v.cg_z_in[0]);
        }
    }

    if (in.trailer) trailer_unit(v, *in.trailer, refht);

    // Hub-profile radius of tracked vehicles (EFTRAD), profile lowering BPRFDL.
    if (in.tracked) {
        const double spacing = v.x_in[0] - v.x_in[1];
        for (int i : {front, rear}) v.hub_radius_in[i] = in.girderized ? spacing : 0.5 * spacing;
        v.profile_lowering_in = v.hub_radius_in[0] - v.radius_in[0];
    }
    v.bottom1 = bottom_polar(in.bottom_profile, refht, v.profile_lowering_in, options.profile_angle_snap);
    if (in.trailer) v.bottom2 = bottom_polar(in.trailer->bottom_profile, refht, 0.0, options.profile_angle_snap);
    return v;
}

}  // namespace sweep::models::obstacle
