// EQSOL: Powell's 1970 hybrid method (Harwell NS01A) as used by FORCES and MOVEB, mapped onto
// Eigen's HybridNonLinearSolver (MINPACK hybrj), restated with stack storage in
// detail/small_hybrid.hpp (same arithmetic, no heap allocation per solve):
//   * stop as soon as sum f^2 <= ACC after ANY function call (NS01A's only success test), by a
//     functor that records the point and asks the solver to stop;
//   * forward-difference Jacobian with the absolute step DSTEP (NS01A), computed in df();
//   * at most MAXFUN calls, counting the difference probes (NS01A and hybrd both count them);
//   * no variable scaling (hybrj's diag = 1); the first step bound is DMAX (factor = DMAX / |x0|);
//   * on failure the best point seen is returned, with the status (NS01A returned no flag).
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include "models/obstacle/detail/eqsol_functor.hpp"
#include "models/obstacle/eqsol_types.hpp"

namespace sweep::models::obstacle {

inline constexpr int max_restarts = 3;

// `residual(x, f)` fills f (same size as x). It may be called many times; it must be pure.
template <class Residual>
EqsolResult eqsol(Residual&& residual, SmallVector x0, const EqsolSettings& settings) {
    using Functor = detail::EqsolFunctor<std::remove_reference_t<Residual>>;
    Functor functor{residual, settings, {}};
    const Eigen::Index n = x0.size();
    SmallVector x = x0;
    // hybrj gives up when its rank-1 updated Jacobian stops making progress; NS01A then recomputes
    // the Jacobian from scratch at the best point (its "nearby stationary point" branch): restart.
    for (int attempt = 0; attempt < max_restarts + 1 && !functor.done && functor.best.calls < settings.maxfun; ++attempt) {
        if (attempt > 0) {
            if (functor.best.x.size() == 0) break;
            x = functor.best.x;
        }
        double bound = settings.dmax;
        if (settings.cauchy_first_step && attempt == 0 && !detail::cauchy_bound(functor, x, bound)) break;
        const double xnorm = std::sqrt(small_kernels::squared_norm(x.data(), n));  // x.norm()
        const double factor = xnorm > 0.0 ? bound / xnorm : bound;
        const SmallVector* known_f = attempt > 0 ? &functor.best.f
                                     : settings.cauchy_first_step ? &functor.df_f0
                                                                  : nullptr;
        detail::run_hybrj_sized(functor, x, factor, settings.maxfun - functor.best.calls, known_f);
    }

    EqsolResult out = std::move(functor.best);
    if (out.x.size() == 0) {  // nothing finite was ever seen
        out.x = x0;
        out.f = SmallVector::Constant(n, std::numeric_limits<double>::quiet_NaN());
        out.status = EqsolStatus::non_finite;
        return out;
    }
    if (functor.done) out.status = EqsolStatus::converged;
    else if (out.calls >= settings.maxfun) out.status = EqsolStatus::too_many_calls;
    else out.status = functor.non_finite ? EqsolStatus::non_finite : EqsolStatus::no_progress;
    return out;
}

}  // namespace sweep::models::obstacle
