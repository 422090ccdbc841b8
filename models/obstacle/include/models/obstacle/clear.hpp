// CLEAR [L2914-3149]: minimum vertical clearance between the vehicle bottom profile (and the hitch)
// and the obstacle polyline at the current position. Negative = interference.
#pragma once

#include <vector>

#include "models/obstacle/geometry.hpp"
#include "models/obstacle/detail/sincos_memo.hpp"
#include "models/obstacle/state.hpp"
#include "models/obstacle/vehicle.hpp"

namespace sweep::models::obstacle {

struct Clearance {
    double clearance_in = 0.0;  // MINCLR
    // IDX of the listing: N = obstacle breakpoint N (1..10), 10000*N = unit-1 bottom point N,
    // 100*N = unit-2 bottom point N, 1111 = hitch.
    int where = 1;
};

// Throws std::runtime_error("CLERR ...") when a trailer point cannot be bracketed (unordered input).
// The directions hitch -> bottom point of the last position, per point, kept by the crossing loop:
// where the pitch did not change (flat ground, a flank), the same angle gives the same cos and sin.
struct ClearMemo {
    std::vector<SinCosMemo> bottom1, bottom2;
};

Clearance clear(const Vehicle& vehicle, const Geometry& geometry, const State& state, ClearMemo* memo = nullptr);

// Height of the obstacle polyline (extrapolated beyond its ends) at x.
double obstacle_height(const Geometry& geometry, double x);

}  // namespace sweep::models::obstacle
