// HCF, TRUCK, CVFS and HFORCE of Appendix A, one element at a time. Statement labels of the
// listing are quoted in the comments so each branch can be found in the FORTRAN.
#include "models/train/forces.hpp"

#include <cmath>

#include "sweep/units.hpp"

namespace sweep::models::train {

DraftGear draft_gear(const Car& car) {
    // MAIN1 DO 16: ES1(I)=UK(I) after ES3(I)=UK(I) is an OCR duplicate (README, interpretation 1).
    DraftGear g;
    const double dk = car.draft_gear_stiffness_kips_per_in;
    const double uk = car.underframe_stiffness_kips_per_in;
    g.loading_rate = dk * uk / (dk + uk);
    const double hlk = car.draft_gear_hysteresis_load_kips / car.draft_gear_travel_in;
    g.unloading_rate = hlk * uk / (hlk + uk);
    g.solid_rate = uk;
    g.loading_travel = dk * car.draft_gear_travel_in / g.loading_rate;
    g.unloading_travel = car.draft_gear_hysteresis_load_kips / g.unloading_rate;
    g.slack_in = car.coupler_slack_in;
    return g;
}

double static_truck_displacement(const Car& car) {
    return -0.5 * (car.weight_kips + car.lading_weight_kips) / car.truck_vertical_stiffness_kips_per_in;
}

CouplerForce horizontal_coupler_force(double relative_in, double previous_in, const DraftGear& front,
                                      const DraftGear& rear, bool tension_free) {
    // Labels 1-4: the impacted coupler, not coupled, carries no tension.
    if (tension_free && relative_in >= 0.0) return {};

    // Labels 5-15: loading or unloading, and the sign IJ of the deflection.
    const double slack = front.slack_in + rear.slack_in;  // HCS2
    int ij = 1;
    bool loading = true;
    if (previous_in >= 0.0) {
        if (relative_in < 0.0) ij = -1;                           // 7
        else if (relative_in >= previous_in) ij = 1;              // 10
        else { ij = 1; loading = false; }                         // 9
    } else {
        if (relative_in >= 0.0) ij = 1;                           // 12 (symmetric reading)
        else if (relative_in <= previous_in) ij = -1;             // 14
        else { ij = -1; loading = false; }                        // 15
    }
    double xc = ij < 0 ? -relative_in : relative_in;              // 16 / 37
    if (xc <= slack) return {};                                   // 18/39 -> 19 (-> 42)

    // 20 / 40: the branch's rates and travels of both cars.
    const double s1 = loading ? front.loading_rate : front.unloading_rate;       // SI(I)
    const double s2 = loading ? rear.loading_rate : rear.unloading_rate;         // SI(I+1)
    const double t1 = loading ? front.loading_travel : front.unloading_travel;   // ST(I)
    const double t2 = loading ? rear.loading_travel : rear.unloading_travel;     // ST(I+1)
    const double u1 = front.solid_rate;                                          // ES3(I)
    const double u2 = rear.solid_rate;                                           // ES3(I+1)

    xc -= slack;  // 21
    const double d1 = s1 * t1;
    const double d2 = s2 * t2;
    int ik = 1;
    if (!(d1 > d2)) {  // 22: car i's gear goes solid first
        const double e1 = d1 / s2;
        const double e2 = t1 + (d2 - d1) / u1;
        const double d3 = t1 + e1;
        const double d4 = e2 + t2;
        ik = xc < d3 ? 1 : (xc > d4 ? 4 : 2);
    } else {  // 27: car i+1's gear goes solid first
        const double e1 = d2 / s1;
        const double e2 = t2 + (d1 - d2) / u2;
        const double d3 = t2 + e1;
        const double d4 = e2 + t1;
        ik = xc < d3 ? 1 : (xc > d4 ? 4 : 3);
    }
    CouplerForce out;
    double& p = out.force_kips;
    switch (ik) {
    case 1:  // 33: both gears on their rate
        p = xc * s1 / (s1 + s2) * s2;
        out.x1_in = p / s1;
        out.x2_in = p / s2;
        break;
    case 2:  // 34: car i solid (underframe only), car i+1 on its rate
        p = (xc - t1 + d1 / u1) * u1 / (s2 + u1) * s2;
        out.x1_in = (p - d1) / u1 + t1;
        out.x2_in = p / s2;
        break;
    case 3:  // 35: car i+1 solid
        p = (xc - t2 + d2 / u2) * u2 / (s1 + u2) * s1;
        out.x1_in = p / s1;
        out.x2_in = (p - d2) / u2 + t2;
        break;
    default:  // 36: both solid
        p = (xc - t1 - t2 + d1 / u1 + d2 / u2) * u1 / (u1 + u2) * u2;
        out.x1_in = (p - d1) / u1 + t1;
        out.x2_in = (p - d2) / u2 + t2;
        break;
    }
    if (ij < 0) {  // 43
        out.force_kips = -out.force_kips;
        out.x1_in = -out.x1_in;
        out.x2_in = -out.x2_in;
    }
    return out;
}

TruckForce truck_vertical_force(double y_in, double pitch_rad, double vy_in_per_s, double pitch_rate_rad_per_s,
                                double arm_in, const TruckSpring& spring) {
    TruckForce out;
    const double a1 = y_in + arm_in * pitch_rad;  // 3
    out.plate_displacement_in = a1;               // 23 / 24
    const double lift = a1 + spring.static_displacement_in;
    if (!(lift < 0.0)) {  // 4-8: lift-off, separation past the bolster pin length
        out.lifted = true;
        out.separated = !(lift < constants::bolster_pin_length_in);
        return out;
    }
    const double a2 = -lift;                                      // 9
    const double da = vy_in_per_s + arm_in * pitch_rate_rad_per_s;
    double ff = 0.0;
    if (spring.kind == TruckFriction::coulomb) {                  // 10-13
        if (da < 0.0) ff = spring.friction;
        else if (da > 0.0) ff = -spring.friction;
    } else {
        ff = -spring.friction * da;                               // 14
    }
    if (a2 > spring.travel_in) {                                  // 19-21: spring bottomed
        out.force_kips = spring.stiffness_kips_per_in * spring.travel_in +
                         spring.bolster_kips_per_in * (a2 - spring.travel_in) + ff;
    } else {                                                      // 16-18
        out.force_kips = spring.stiffness_kips_per_in * a2 + ff;
    }
    return out;
}

VerticalCoupler vertical_coupler_force(double rear_end_height_in, double front_end_height_in,
                                       double previous_offset_in, double horizontal_kips,
                                       const VerticalCouplerPair& pair) {
    VerticalCoupler out;
    const double vf = pair.friction_coeff * std::abs(horizontal_kips);
    const double sp = rear_end_height_in - front_end_height_in - previous_offset_in;
    const double asp = std::abs(sp);
    const double fac = sp >= 0.0 ? 1.0 : -1.0;                      // 2 / 3
    const double slack = sp >= 0.0 ? pair.slack_rear : pair.slack_front;
    if (!(asp > slack)) {                                           // 5: within the slack
        out.offset_in = previous_offset_in;
    } else {
        const double cd = asp - slack;                              // 6
        const double ve = cd / (1.0 / pair.stiffness_front + 1.0 / pair.stiffness_rear);
        if (!(ve > vf)) {                                           // 7: friction holds, no slip
            out.force_kips = fac * ve;
            out.offset_in = previous_offset_in;
        } else {                                                    // 8: slip
            const double ce = cd * vf / ve;
            out.force_kips = fac * vf;
            out.offset_in = fac * (cd - ce) + previous_offset_in;
        }
    }
    out.disengaged = std::abs(out.offset_in) > constants::coupler_height_in;  // DO 11
    return out;
}

RidingForce riding_mass_force(double body_accel, double body_velocity, double mass_velocity, double body_x,
                              double mass_x, double normal_kips, const RidingMass& mass) {
    RidingForce out;
    if (!(mass.weight_kips > 0.0)) return out;  // 1: no horizontal force
    const double ffm = mass.friction_coeff * normal_kips;           // 2
    out.spring_kips = mass.stiffness * (body_x - mass_x);
    const double dv = std::abs(mass_velocity - body_velocity);
    if (dv >= constants::stick_velocity_in_per_s) {                 // 8-10: sliding
        out.friction_kips = mass_velocity >= body_velocity ? -ffm : ffm;
    } else {                                                        // 3
        const double inertia = -mass.weight_kips / sweep::units::g_in_per_s2 * body_accel;
        const double fa = out.spring_kips + inertia;
        if (!(ffm < std::abs(fa))) {                                // 4: no relative motion
            out.friction_kips = -fa;
            out.stuck = true;
        } else {                                                    // 5-7
            out.friction_kips = fa > 0.0 ? -ffm : ffm;
        }
    }
    out.force_kips = out.spring_kips + out.friction_kips;          // 11
    return out;
}

}  // namespace sweep::models::train
