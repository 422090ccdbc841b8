// The time integration of DYMOL (subroutines DRIVER, NATPRO and CLASS1): 11 degrees of freedom,
// Newmark beta = 1/6, gamma = 1/2, iterated to the closure tolerance CLOTOL with at most 31 passes
// per step, lift-off, and the Maysmeter simulation.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "models/dymol/params.hpp"
#include "models/dymol/profile_pipeline.hpp"
#include "sweep/model.hpp"

namespace sweep::models::dymol {

// Degrees of freedom in the order of Table 1 of the report.
inline constexpr std::size_t body_bounce = 0;  // Y0 (in)
inline constexpr std::size_t body_roll = 1;    // PHIX (rad)
inline constexpr std::size_t body_pitch = 2;   // PHIZ (rad)
inline constexpr std::size_t wheel_1r = 3;     // Y1R, Y1L, Y2R, Y2L (in): wheel (tire + 1/2 axle) masses
inline constexpr std::size_t soil_1r = 7;      // PX1R, PX1L, PX2R, PX2L (in): soil or pavement masses
inline constexpr std::size_t dof_count = 11;

struct State {
    std::array<double, dof_count> x{};  // displacement from static equilibrium
    std::array<double, dof_count> v{};  // velocity
    std::array<double, dof_count> a{};  // acceleration
};

// Body and mass properties computed at the top of CLASS1.
struct Derived {
    double body_mass = 0.0;              // BM0 (lb s^2/in)
    double roll_inertia = 0.0;           // BIX (lb s^2 in)
    double pitch_inertia = 0.0;          // BIZ
    double cg_to_front_in = 0.0;         // X3
    double cg_to_rear_in = 0.0;          // X2 = BODWT1 * X12 / BODTOT
    std::array<double, wheel_count> wheel_mass{};  // BM1R, BM1L, BM2R, BM2L
    std::array<double, wheel_count> soil_mass{};   // BMPV1R, ...
};
Derived derive(const Params& params);

struct WheelStats {
    double peak_lb = 0.0;         // largest total load on an output step
    double min_lb = 0.0;          // smallest total load on an output step
    double peak_time_s = 0.0;     // time of the (first) peak
    long long liftoff_steps = 0;  // steps whose final pass had the wheel off the pavement
};

struct Series {
    std::vector<double> time_s, distance_in, maysmeter_in;
    std::array<std::vector<double>, wheel_count> excitation_in;  // VR(1,1), VL(1,1), VR(2,1), VL(2,1)
    std::array<std::vector<double>, wheel_count> load_lb;        // TDF1R, TDF1L, TDF2R, TDF2L
};

struct SimulationOptions {
    bool want_series = false;
    bool record_bounce = false;         // body_bounce_in on every step (for tests)
    std::optional<State> initial;       // default: at rest in static equilibrium
};

struct SimulationResult {
    Outcome outcome = Outcome::ok;
    std::string message;
    std::array<WheelStats, wheel_count> wheels{};
    double maysmeter_in = 0.0;          // XMAYSA at the end
    long long steps = 0;
    long long output_steps = 0;
    long long max_passes = 0;
    double mean_passes = 0.0;
    long long unconverged_steps = 0;
    double time_step_s = 0.0;           // H
    Series series;
    std::vector<double> body_bounce_in;
};

// Number of steps DRIVER/NATPRO allow: min(INT(TLIM/H) - 1, points - 2).
long long step_count(const Params& params, std::size_t profile_points);

SimulationResult simulate(const Params& params, const WheelPaths& excitation, const RunContext& context,
                          const SimulationOptions& options = {});

}  // namespace sweep::models::dymol
