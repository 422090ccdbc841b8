// EQSOL's settings and result (eqsol.hpp solves; these are what the callers keep).
#pragma once

#include <limits>

#include "models/obstacle/detail/small_types.hpp"

namespace sweep::models::obstacle {

struct EqsolSettings {
    double dstep = 0.001;  // DSTEP: absolute finite-difference step
    double dmax = 100.0;   // DMAX: step bound
    double acc = 1.0;      // ACC: success when sum f^2 <= acc
    int maxfun = 500;      // MAXFUN
    // NS01A's first step: its step bound starts at the Cauchy (steepest-descent) step, not DMAX.
    bool cauchy_first_step = false;
    // Sampling "refined" only: the caller starts from the last two solutions extrapolated (its
    // positions are 1/32 in apart), not from the listing's first guess.
    bool secant_start = false;
};

enum class EqsolStatus { converged, too_many_calls, no_progress, non_finite };

struct EqsolResult {
    SmallVector x, f;
    double ssq = std::numeric_limits<double>::infinity();
    int calls = 0;
    EqsolStatus status = EqsolStatus::no_progress;
};

}  // namespace sweep::models::obstacle
