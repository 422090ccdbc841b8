// The four force routines of the listing, one coupler / truck / body at a time, so each can be
// checked on a hand-computed case. FCT (simulation.cpp) loops them over the consist exactly as the
// FORTRAN subroutines HCF, TRUCK, CVFS and HFORCE loop over the cars.
//
// Units kips, inches, seconds. Signs as in params.hpp: coupler compression negative.
#pragma once

#include "models/train/params.hpp"

namespace sweep::models::train {

// Derived coupler characteristics of one car end (MAIN1 label 16, equations 1-5).
struct DraftGear {
    double loading_rate = 0;     // ES1 = DK UK / (DK + UK)
    double unloading_rate = 0;   // ES2 = (HL/DST) UK / (HL/DST + UK)
    double solid_rate = 0;       // ES3 = UK
    double loading_travel = 0;   // DS1 = DK DST / ES1
    double unloading_travel = 0; // DS2 = HL / ES2
    double slack_in = 0;         // HCS
};
DraftGear draft_gear(const Car& car);

// Y0 = -0.5 (W + WL) / TVK: the static truck spring displacement (negative = compressed).
double static_truck_displacement(const Car& car);

// ---- HCF: horizontal coupler force of the coupler between car i (front) and car i+1 (rear). ----
struct CouplerForce {
    double force_kips = 0;  // P(I+1)
    double x1_in = 0;       // X1(I): spring displacement on car i's side
    double x2_in = 0;       // X2(I): spring displacement on car i+1's side
};
// `relative_in` = XC(I) = x_i - x_{i+1} + E_i th_i - E_{i+1} th_{i+1}; `previous_in` = XCO(I), the
// value at the last print time, which chooses the loading or unloading branch. `tension_free`: the
// impacted coupler with IC = 0 carries no tension (HCF labels 1-4).
CouplerForce horizontal_coupler_force(double relative_in, double previous_in, const DraftGear& front,
                                      const DraftGear& rear, bool tension_free);

// ---- TRUCK: vertical force of one truck on the car body. ----
struct TruckForce {
    double force_kips = 0;           // FT(I) or RT(I), compressive >= 0 unless friction pulls it below
    double plate_displacement_in = 0;  // FD(I) or RD(I) = y +- B theta
    bool lifted = false;             // A1 + Y0 >= 0: body off the truck spring, force 0
    bool separated = false;          // A1 + Y0 >= PL: the flag IFT / IRT
};
struct TruckSpring {
    double stiffness_kips_per_in = 0;  // TVK
    double bolster_kips_per_in = 0;    // BK
    double travel_in = 0;              // TST
    double friction = 0;               // TF
    TruckFriction kind = TruckFriction::coulomb;
    double static_displacement_in = 0; // Y0
};
// `arm_in` = +B for the front truck, -B for the rear (FAC*B in the listing).
TruckForce truck_vertical_force(double y_in, double pitch_rad, double vy_in_per_s, double pitch_rate_rad_per_s,
                                double arm_in, const TruckSpring& spring);

// ---- CVFS: vertical coupler force of the coupler between car i and car i+1. ----
struct VerticalCoupler {
    double force_kips = 0;  // V(I+1)
    double offset_in = 0;   // SP(I): the slip base carried to the next print (see README)
    bool disengaged = false;  // |SP| > CH
};
struct VerticalCouplerPair {
    double friction_coeff = 0;      // CVF(I)
    double stiffness_front = 0;     // CVK(I)
    double stiffness_rear = 0;      // CVK(I+1)
    double slack_front = 0;         // VCS(I)   (used when the offset is negative)
    double slack_rear = 0;          // VCS(I+1) (used when the offset is >= 0)
};
// `rear_end_height_in` = YR(I) = y_i - C_i th_i + Y0_i, `front_end_height_in` = YF(I+1) =
// y_{i+1} + C_{i+1} th_{i+1} + Y0_{i+1}; `previous_offset_in` = SPO(I); `horizontal_kips` = P(I+1).
VerticalCoupler vertical_coupler_force(double rear_end_height_in, double front_end_height_in,
                                       double previous_offset_in, double horizontal_kips,
                                       const VerticalCouplerPair& pair);

// ---- HFORCE: horizontal force on a lading or truck mass from the body it rides on. ----
struct RidingMass {
    double friction_coeff = 0;   // RLF or THF
    double stiffness = 0;        // RLK or THK
    double weight_kips = 0;      // WL or WT (0: no force)
};
struct RidingForce {
    double force_kips = 0;    // F = FE + FF, on the riding mass (FL, FH or RH)
    double spring_kips = 0;   // FE = SK (x_body - x_mass)
    double friction_kips = 0; // FF
    bool stuck = false;       // relative speed below 1e-4 in/s and friction can hold it
};
// `body_accel` is the body (or centre-plate) acceleration left by the previous FCT call;
// `normal_kips` is WL for lading, FT or RT for a truck.
RidingForce riding_mass_force(double body_accel, double body_velocity, double mass_velocity, double body_x,
                              double mass_x, double normal_kips, const RidingMass& mass);

}  // namespace sweep::models::train
