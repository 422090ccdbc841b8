// FORCES / CALFUN / NFORCE [L3151-3567]: quasi-static equilibrium of the vehicle at one position
// and the summed tractive force FSUM.
//
// Axes: vehicle-fixed ground-parallel ("superscript F"): origin at the hitch, x forward, z up,
// parallel to the ground-fixed frame. Moments about the hitch, CCW positive. Forces on the vehicle.
// Unknowns XN: 1 common traction coefficient CTFR (+ driving with the powered wheels, - braking
// with the braked ones), 2 FN(1,1), 3 FN(2,1), 4 FN(3,1), 5 FHX, 6 FHZ (hitch force on the trailer;
// the prime mover receives the opposite). Equations: sum Fx, sum Fz, sum M of the prime mover, and
// the same for the trailer.
#pragma once

#include <array>

#include "models/obstacle/eqsol.hpp"
#include "models/obstacle/detail/sincos_memo.hpp"
#include "models/obstacle/state.hpp"
#include "models/obstacle/vehicle.hpp"

namespace sweep::models::obstacle {

using ForceUnknowns = std::array<double, 6>;  // XN, unscaled

// Everything CALFUN needs at one position (set up by FORCES from the State).
struct ForceSetup {
    const Vehicle* vehicle = nullptr;
    std::array<double, support_slots> rolling_resistance{};  // CRR per support (both wheels)
    std::array<BogieState, support_slots> nw{};
    PerWheel<double> drive_factor{}, brake_factor{};  // 1 for a powered (braked) wheel, else 0
    PerWheel<double> slope{};                    // ALPHA
    PerWheel<double> sin_slope{}, cos_slope{};   // SINA, COSA
    std::array<double, support_slots> beam_to_horizontal{};  // BETAP
    std::array<double, support_slots> sin_beam{}, cos_beam{};  // SINB, COSB: of BETAP, fixed during the solve
    std::array<double, support_slots> x_arm{}, z_arm{};      // X(I), Z(I): support point - hitch
    std::array<double, 2> cg_x{}, cg_z{};                    // CGX(k), CGZ(k): CG - hitch
};

struct ForcesMemo;
ForceSetup force_setup(const Vehicle& vehicle, const State& state,
                       const std::array<double, support_slots>& rolling_resistance, ForcesMemo* memo = nullptr);

struct WheelForces {
    PerWheel<double> normal{};    // FN
    PerWheel<double> traction{};  // CTF
    double fsum_lb = 0.0;         // sum FN*CTF over the supports 1..NSUSP
};

// CALFUN + NFORCE: residuals (XX, ZZ, XZM, XXT, ZZT, XZMT) at unscaled unknowns `xn`.
std::array<double, 6> force_residuals(const ForceSetup& setup, const ForceUnknowns& xn,
                                      WheelForces* wheels = nullptr);

struct ForcesResult {
    ForceUnknowns xn{};
    std::array<double, 6> residual{};
    double ssq = 0.0;
    WheelForces wheels;
    EqsolResult solver;
};

// What FORCES keeps from one position to the next (the crossing loop owns it): the sines and
// cosines of the last slopes and beam angles (a wheel on a line element or flat ground keeps its
// slope), and the last solve with everything it depended on. FORCES is a pure function of those
// inputs, so where they are the same bits (the vehicle moving on flat ground) so is the result.
struct ForcesMemo {
    PerWheel<SinCosMemo> slope{};
    std::array<SinCosMemo, support_slots> beam{};
    bool valid = false;
    ForceSetup setup{};
    SmallVector x0{};
    std::array<double, 6> scale{};
    EqsolSettings settings{};
    ForcesResult result{};
    // settings.secant_start: the solution before the last one, and whether the last two solves
    // had the same wheel states (then the next starts from their extrapolation).
    ForceUnknowns before_last{};
    bool secant_valid = false;
};

// FORCES: starting values and scaling as the listing, EQSOL, then CALFUN again at the returned
// point. `xn` holds the previous position's solution on entry (warm start).
ForcesResult forces(const Vehicle& vehicle, const State& state,
                    const std::array<double, support_slots>& rolling_resistance, const ForceUnknowns& xn,
                    const EqsolSettings& settings, ForcesMemo* memo = nullptr);

}  // namespace sweep::models::obstacle
