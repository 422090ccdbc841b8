// One obstacle crossing: the OBS78B obstacle loop body [L2185-2520] — the vertical check, OBGEOM,
// the initial position, the movement loop (CLEAR, FORCES, MOVEB) and the per-obstacle results
// CLRMIN, FOOMAX, FOO.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "models/obstacle/geometry.hpp"
#include "models/obstacle/options.hpp"
#include "models/obstacle/state.hpp"
#include "models/obstacle/vehicle.hpp"

namespace sweep::models::obstacle {

// Terrain-vehicle data of the control file: per assembly (front support, rear support, trailer).
struct Terrain {
    std::array<double, 3> rolling_resistance{};  // RTOW -> CRR
    std::array<double, 3> friction{};            // FMU: read, never used by OBS78B
};

enum class RowFlag : int { normal = 0, flat = 1, beyond_vertical = 2, solver_failure = 3 };

// Per-position histories (opt-in): the report's level-4 clearance history and its force history.
struct History {
    std::vector<double> x_cg_in, z_cg_in, pitch_rad, clearance_in, fsum_lb, traction_coefficient;
    std::array<std::vector<double>, 3> support_normal_force_lb;  // sum over the wheels of a support
};

struct CrossingResult {
    RowFlag flag = RowFlag::normal;
    double clrmin_in = 0.0, foomax_lb = 0.0, foo_lb = 0.0;
    int clrmin_where = 0;     // IDXCLR (see Clearance::where)
    int clrmin_position = 0;  // LOCATC
    int foomax_position = 0;  // LOCATF
    int positions = 0;        // ILOC
    double step_in = 0.0;
    double max_forces_ssq = 0.0, last_forces_ssq = 0.0;
    int forces_failures = 0;  // positions with FORCES sum f^2 above the failure threshold
    double max_moveb_ssq = 0.0;
    bool moveb_aborted = false;   // U14: the listing wrote no row then
    int moveb_state_failures = 0; // positions where the bogie/spridler re-solves hit their cap
    bool aborted_after_spridler = false;  // the aborting MOVEB solve had substituted a spridler
    // Solves that ended above their own tolerance ACC but not above the listing's failure limit
    // (100): the listing printed such rows as normal ones.
    struct Residual {
        int positions = 0;        // positions whose solve ended above ACC
        int worst_position = 0;   // 1-based position of the largest residual
        double worst_ssq = 0.0;   // that residual sum of squares
        double worst_x_cg = 0.0;  // CG x' there (MOVEB: after the advance; FORCES: the position solved)
        double acc = 0.0;         // the solve's tolerance
    };
    Residual moveb_residual, forces_residual;
    std::string message;          // why the row is flagged (empty for a normal row)
    // Numerical failures that leave no usable row (RunResult outcome), empty when the row is usable.
    // stalled: no forward progress over ProgressWatch::window positions.
    enum class Failure { none, timeout, diverged, too_many_positions, stalled } failure = Failure::none;
    std::optional<History> history;
};

CrossingResult cross(const Vehicle& vehicle, const Terrain& terrain, const Obstacle& obstacle,
                     double grade_percent, const Options& options, bool want_history = false,
                     const std::function<bool()>& expired = {});

// The initial position (TEXT steps a-h, listing L2221-2387), exposed for tests.
State initial_position(const Vehicle& vehicle, const Geometry& geometry, const Options& options);

}  // namespace sweep::models::obstacle
