// MOVEB / ELEVAT [L3568-4240]: advance the prime-mover CG by STEP with every loaded wheel centre on
// its hub profile; the bogie-limit state machine; spridler substitution (tracked vehicles); the
// hitch; trailer placement with WHEEL2.
//
// MOVEB unknowns XL: CG x', z', pitch, then the relative beam angle of each free bogie (both wheels
// loaded). Equations ELEV: the step constraint, then the elevation of each loaded wheel centre
// (or support point) above its hub profile.
#pragma once

#include "models/obstacle/eqsol.hpp"
#include "models/obstacle/geometry.hpp"
#include "models/obstacle/options.hpp"
#include "models/obstacle/detail/sincos_memo.hpp"
#include "models/obstacle/state.hpp"
#include "models/obstacle/vehicle.hpp"

namespace sweep::models::obstacle {

struct MovebResult {
    double ssq = 0.0;    // SSQM: sum of ELEV^2 at the returned point
    int calls = 0;       // EQSOL calls of ELEVAT, all passes
    int passes = 0;      // solves (1 + re-solves after a state change)
    bool passes_exhausted = false;
    bool spridler_substituted = false;  // the returned solve has a spridler in place of a support
};

// The directions of the last position, kept by the crossing loop: where the pitch is the same
// bits (flat ground, a flank), so are their cos and sin. Travel: the grade, the same all along.
struct MovebMemo {
    SinCosMemo travel, hitch;
    std::array<SinCosMemo, 2> support_direction{}, beam_direction{}, limit_direction{}, spridler_direction{};
    // Sampling "refined": the last position's advance of CG x', z' and pitch, and the wheel
    // states it was solved with (-1: none); the next solve of those states starts one such
    // advance further on.
    std::array<double, 3> advance{};
    int advance_states = -1;
};

MovebResult moveb(const Vehicle& vehicle, const Geometry& geometry, State& state, double slope_rad,
                  const Options& options, const EqsolSettings& settings, MovebMemo* memo = nullptr);

// Trailer placement (MOVEB's tail; also used for the initial position's bogie tests): puts the
// trailer support on hub profile 3 behind the hitch, sets THETA(2), the trailer CG, NW(3).
void place_trailer(const Vehicle& vehicle, const Geometry& geometry, State& state, const Options& options);

}  // namespace sweep::models::obstacle
