// DYMOL input as typed structs (the physics never sees JSON).
//
// Source: A. Ahmad and R. L. Lytton, "Computation of Dynamic Loads at Grade Crossings; a User's
// Manual of the Computer Program DYMOL", TTI Research Report 164-2 (revised 11-DOF version with a
// flexible pavement).
//
// Units: inch, pound (force), second, radian, as in the report; mass = weight / 386.4.
// Frames and signs: x is distance along the road from the profile origin (in), positive in the
// direction of travel; profile point g (1-based) lies at x = g * spacing. Vertical displacements are
// positive up and measured from static equilibrium. Wheels are numbered as in the report: 1 = front
// axle, 2 = rear axle; R = right, L = left. The rear axle trails the front by the wheelbase (it
// reads the profile wheelbase/spacing points behind the front axle). Roll PHIX is positive when the
// left side rises; pitch PHIZ is positive when the front falls (D1 = Y0 - X3*PHIZ in the listing).
// A tire force is positive in compression; total wheel load = static + dynamic tire force, never
// negative (lift-off).
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace sweep::models::dymol {

// Conversions and listing constants that belong to DYMOL alone (sweep/units.hpp has the shared ones).
namespace units {
// FBUMP's sine argument uses the literal 6.28318, not 2*pi (Appendix C, FUNCTION FBUMP).
inline constexpr double listing_two_pi = 6.28318;
// The profile tapes hold 750 points per record (TAPEWR, PRFAVG, NATPRO).
inline constexpr std::size_t points_per_record = 750;
}  // namespace units

// Wheel order used everywhere: 1R, 1L, 2R, 2L (the listing's order of printed columns).
enum Wheel : std::size_t { front_right = 0, front_left = 1, rear_right = 2, rear_left = 3 };
inline constexpr std::size_t wheel_count = 4;
inline constexpr std::array<const char*, wheel_count> wheel_labels{"1r", "1l", "2r", "2l"};

struct WheelSide {
    double static_load_lb = 0.0;                   // AXWTR(J) / AXWTL(J)
    double suspension_stiffness_lb_per_in = 0.0;   // SKR(J) / SKL(J)
    double suspension_damping_lb_s_per_in = 0.0;   // CSR(J) / CSL(J)
    double tire_stiffness_lb_per_in = 0.0;         // TKR(J) / TKL(J)
    double tire_damping_lb_s_per_in = 0.0;         // CTR(J) / CTL(J)
};

struct Axle {
    double track_width_in = 0.0;       // W(J)
    double assembly_weight_lb = 0.0;   // AXAWT(J): axle, differential, brakes, tires
    WheelSide right;
    WheelSide left;
};

struct Vehicle {
    std::string name;                  // ICLASS
    double wheelbase_in = 0.0;         // |X1(2)|: the rear axle trails the front by this much
    Axle front;                        // axle 1
    Axle rear;                         // axle 2
    double pitch_inertia_factor = 1.0; // XFAKE(9) multiplies BIZ
    double roll_inertia_factor = 1.0;  // XFAKE(10) multiplies BIX
};

struct PavementUnderWheel {
    double stiffness_lb_per_in = 0.0;   // PKR(J) / PKL(J)
    double damping_lb_s_per_in = 0.0;   // CPR(J) / CPL(J)
    double vibrating_weight_lb = 0.0;   // PVWTR(J) / PVWTL(J)
};

// Grade crossing geometry (FUNCTION XBUMP). Lengths along the road, heights vertical, all in inches.
struct Crossing {
    double approach_length_in = 0.0;        // A1: level pavement before the crossing
    double departure_length_in = 0.0;       // A2: level pavement after (only sets the profile length)
    double ramp_length_in = 0.0;            // B1: horizontal length of the first ramp
    double exit_ramp_length_in = 0.0;       // B2
    double gap_width_in = 0.0;              // C1: gap between the first ramp and the first rail
    double exit_gap_width_in = 0.0;         // C2
    double flangeway_width_in = 0.0;        // D1: flangeway between the first rail and the middle
    double exit_flangeway_width_in = 0.0;   // D2
    double rail_top_width_in = 0.0;         // T1
    double exit_rail_top_width_in = 0.0;    // T2
    double middle_length_in = 0.0;          // EE: level middle portion between the rails
    double ramp_toe_step_in = 0.0;          // SM1: step up at the toe of the first ramp
    double exit_ramp_toe_step_in = 0.0;     // SM2
    double ramp_rise_in = 0.0;              // BH1: rise of the first ramp
    double exit_ramp_rise_in = 0.0;         // BH2: fall of the second ramp
    double gap_depth_in = 0.0;              // CH1: depth of gap C1 below the crossing surface
    double exit_gap_depth_in = 0.0;         // CH2
    double rail_height_in = 0.0;            // TH1: rail top above the crossing surface
    double exit_rail_height_in = 0.0;       // TH2
    double flangeway_depth_in = 0.0;        // DH1: depth of flangeway D1 below the crossing surface
    double exit_flangeway_depth_in = 0.0;   // DH2

    double total_length_in() const;         // X = A1+A2+B1+B2+C1+C2+D1+D2+T1+T2+EE (main program)
};

// Full-sine bumps (FUNCTION FBUMP), the same on both wheel paths.
struct Bumps {
    double start_in = 0.0;     // STRBMP
    double height_in = 0.0;    // BMPHT
    double width_in = 0.0;     // BMPWDT
    double spacing_in = 0.0;   // BMPSPA (start to start)
    long long count = 4;       // NMBMPS (the listing forces 4 whenever NREC != 0)
};

enum class ProfileFormat { csv, hdf5 };

struct MeasuredProfile {
    std::filesystem::path file;   // resolved path (absolute, or relative to the working directory)
    ProfileFormat format = ProfileFormat::csv;
    double scale = 1.0;           // XFAKE(8)
};

struct ProfileSpec {
    double spacing_in = 0.0;               // DSPACE
    std::optional<double> length_in;       // profile length; see points()
    double contact_length_in = 8.0;        // tire contact length averaged over (PRFAVG: 8.0/DSPACE+1)
    std::optional<MeasuredProfile> measured;
};

struct Solver {
    double tolerance = 0.01;              // CLOTOL: absolute, on every acceleration (in/s^2, rad/s^2)
    long long max_passes = 31;            // ICOUNT cap (IF(ICOUNT.EQ.30) KONVER=1)
    long long max_unconverged_steps = 1;  // a run with more steps that hit the cap has failed
};

struct Params {
    std::string title;                   // ITITLE
    Vehicle vehicle;
    std::array<PavementUnderWheel, wheel_count> pavement;  // 1R, 1L, 2R, 2L
    std::optional<Crossing> crossing;
    std::optional<Bumps> bumps;
    ProfileSpec profile;
    double speed_mph = 0.0;              // SPEED (card 29; card 6's V is overwritten)
    double time_limit_s = 10.0;          // TLIM
    long long output_every_steps = 2;    // IFREQ (set to 2 by DRIVER)
    Solver solver;

    const WheelSide& side(Wheel w) const;
    double static_load_lb(Wheel w) const { return side(w).static_load_lb; }
};

}  // namespace sweep::models::dymol
