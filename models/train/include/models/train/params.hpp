// Typed inputs of the train model: one railcar's parameters, the consist and the run controls.
//
// Source: S. K. Yin, "Theoretical Manual and Users' Guide: Longitudinal-Vertical Train Action Model",
// FRA/ORD-76/278, April 1980 (input §5.1, notation §7, listing Appendix A).
//
// Frames and signs (as in the report, Figure 1):
//   - Cars are numbered 1..N from right to left; the front (right) truck and coupler of car i face
//     car i-1. x points right, so the moving cars travel toward -x (initial velocity -speed).
//   - y is up, measured from the static position of the car body (y = 0 at rest; the truck springs
//     then carry their static deflection Y0 = -(W + WL) / (2 TVK), negative = compressed).
//   - theta is the body pitch, positive when the front (right) end rises (front centre plate at
//     y + B theta, front coupler at y + C theta).
//   - Horizontal coupler force P(i+1) acts between car i and car i+1: compression (buff) is
//     negative, tension (draft) positive. Vertical coupler force V(i+1) likewise between i and i+1.
//
// Units: kips, inches, seconds, radians throughout (the report's units); g = 386.4 in/s^2.
#pragma once

#include <string>
#include <vector>

namespace sweep::models::train {

// Model constants written into the listing (not conversions; each named after its FORTRAN use).
namespace constants {
inline constexpr double bolster_pin_length_in = 10.0;        // TRUCK: PL, separation past this lift
inline constexpr double coupler_height_in = 11.0;            // CVFS: CH, disengagement past this offset
inline constexpr double stick_velocity_in_per_s = 0.0001;    // HFORCE: |dxa - dx| below this = stuck
inline constexpr double first_call_window_s = 0.0001;        // FCT: T <= PRMT(1) + this = first call
inline constexpr double print_lead_s = 0.0001;               // OUTP: T1 = T + ST1 - this
inline constexpr double derivative_flush = 1.0e-20;          // FCT: |DERY| below this set to 0
inline constexpr int max_halvings = 10;                      // RKGS: IHLF > 10 is error 11
}  // namespace constants

// IJK: which degrees of freedom each car has.
enum class DegreesOfFreedom { body = 1, lading = 2, trucks = 3, lading_and_trucks = 4 };
// IT: the friction in the truck vertical force.
enum class TruckFriction { coulomb = 1, viscous = 2 };

inline bool has_lading(DegreesOfFreedom d) {
    return d == DegreesOfFreedom::lading || d == DegreesOfFreedom::lading_and_trucks;
}
inline bool has_trucks(DegreesOfFreedom d) {
    return d == DegreesOfFreedom::trucks || d == DegreesOfFreedom::lading_and_trucks;
}
// NDIM / NC = IJK*2 + 4 state variables per car.
inline int states_per_car(DegreesOfFreedom d) { return static_cast<int>(d) * 2 + 4; }

// One car's parameters (§5.1 / §7), FORTRAN names in the comments.
struct Car {
    std::string type;                            // car type name it came from ("" for decks)
    double weight_kips = 0;                      // W   car body weight
    double lading_weight_kips = 0;               // WL  lading weight
    double truck_weight_kips = 0;                // WT  weight of each truck
    double half_coupler_span_in = 0;             // C   half length between coupler faces
    double half_truck_centers_in = 0;            // B   half distance between truck centres
    double cg_above_center_plate_in = 0;         // H   C.G. height above centre plate
    double cg_above_coupler_in = 0;              // E   C.G. height above coupler
    double pitch_inertia_kip_in_s2 = 0;          // RMI mass moment of inertia
    double underframe_stiffness_kips_per_in = 0; // UK
    double draft_gear_stiffness_kips_per_in = 0; // DK  loading rate
    double draft_gear_hysteresis_load_kips = 0;  // HL
    double draft_gear_travel_in = 0;             // DST
    double coupler_slack_in = 0;                 // HCS horizontal coupler slack (this car's end)
    double truck_vertical_stiffness_kips_per_in = 0;  // TVK
    double bolster_stiffness_kips_per_in = 0;    // BK  rate once the truck spring is solid
    double truck_spring_travel_in = 0;           // TST
    double truck_friction = 0;                   // TF  kips (Coulomb) or kip*s/in (viscous)
    double coupler_vertical_stiffness_kips_per_in = 0;  // CVK
    double coupler_vertical_friction_coeff = 0;  // CVF
    double vertical_coupler_slack_in = 0;        // VCS
    double lading_stiffness_kips_per_in = 0;     // RLK (IJK = 2, 4)
    double lading_friction_coeff = 0;            // RLF (IJK = 2, 4)
    double truck_horizontal_stiffness_kips_per_in = 0;  // THK (IJK = 3, 4)
    double truck_horizontal_friction_coeff = 0;  // THF (IJK = 3, 4)
};

// RKGS controls: PRMT(1..4) and ST1.
struct Integration {
    double t_start_s = 0.0;     // PRMT(1)
    double t_end_s = 0.8;       // PRMT(2)
    double step_s = 0.002;      // PRMT(3) initial increment (the first trial double step is 2x this)
    double accuracy = 0.1;      // PRMT(4) error bound on the weighted step-doubling difference
    double print_step_s = 0.004;  // ST1
};

// One complete run.
struct Problem {
    std::vector<Car> cars;                 // NC cars, car 1 first (rightmost, leading the impact)
    double impact_speed_mph = 0;           // SPEED
    int impacted_car = 2;                  // IM (1-based): cars 1..IM-1 move, IM..NC stand
    DegreesOfFreedom dof = DegreesOfFreedom::lading;  // IJK (the JSON default)
    TruckFriction truck_friction = TruckFriction::coulomb;  // IT
    bool impacted_end_coupled = false;     // IC != 0 (HCF tests IC > 0)
    Integration integration;
};

}  // namespace sweep::models::train
