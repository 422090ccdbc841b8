// EQSOL: Powell's 1970 hybrid method (Harwell NS01A) as used by FORCES and MOVEB, mapped onto
// Eigen's HybridNonLinearSolver (MINPACK hybrj) as ALGORITHM.md Sec. 10.4 recommends (restated
// with stack storage in small_hybrid.hpp: same arithmetic, no heap allocation per solve):
//   * stop as soon as sum f^2 <= ACC after ANY function call (NS01A's only success test), by a
//     functor that records the point and asks the solver to stop;
//   * forward-difference Jacobian with the absolute step DSTEP (NS01A), computed in df();
//   * at most MAXFUN calls, counting the difference probes (NS01A and hybrd both count them);
//   * no variable scaling (hybrj's diag = 1); the first step bound is DMAX (factor = DMAX / |x0|);
//   * on failure the best point seen is returned, with the status (NS01A returned no flag).
#pragma once

#include <cmath>
#include <limits>

#include "models/obstacle/small_hybrid.hpp"

namespace sweep::models::obstacle {

struct EqsolSettings {
    double dstep = 0.001;  // DSTEP: absolute finite-difference step
    double dmax = 100.0;   // DMAX: step bound
    double acc = 1.0;      // ACC: success when sum f^2 <= acc
    int maxfun = 500;      // MAXFUN
    // NS01A's first step: its step bound starts at the Cauchy (steepest-descent) step, not DMAX.
    bool cauchy_first_step = false;
};

enum class EqsolStatus { converged, too_many_calls, no_progress, non_finite };

struct EqsolResult {
    SmallVector x, f;
    double ssq = std::numeric_limits<double>::infinity();
    int calls = 0;
    EqsolStatus status = EqsolStatus::no_progress;
};

// `residual(x, f)` fills f (same size as x). It may be called many times; it must be pure.
inline constexpr int max_restarts = 3;

// One hybrj run from x (at most maxfev calls; first step bound factor * |x|).
template <int N, class Functor>
void run_hybrj(Functor& functor, SmallVector& x, double factor, Eigen::Index maxfev, const SmallVector* known_f) {
    SmallHybridSolver<Functor, N> solver(functor);
    solver.parameters.maxfev = maxfev;
    solver.parameters.xtol = 1e-14;
    solver.parameters.factor = factor;
    auto status = solver.solveInit(x, known_f);
    while (status == Eigen::HybridNonLinearSolverSpace::Running) status = solver.solveOneStep(x);
}

template <class Residual>
EqsolResult eqsol(Residual&& residual, SmallVector x0, const EqsolSettings& settings) {
    struct Functor {
        Residual& residual;
        const EqsolSettings& settings;
        EqsolResult best;
        bool done = false;
        bool non_finite = false;

        int operator()(const SmallVector& x, SmallVector& f) {
            ++best.calls;
            residual(x, f);
            const double ssq = small_kernels::squared_norm(f.data(), f.size());  // f.squaredNorm()
            if (!std::isfinite(ssq)) {
                non_finite = true;
                f.setConstant(1e30);  // keep the solver away from this point
                return best.calls >= settings.maxfun ? -1 : 0;
            }
            if (ssq < best.ssq) {
                best.ssq = ssq;
                best.x = x;
                best.f = f;
            }
            if (ssq <= settings.acc) {
                done = true;
                return -1;
            }
            return best.calls >= settings.maxfun ? -1 : 0;
        }
        // A call at a point already evaluated in this solve, with the f it gave then (the residual
        // is pure): hybrj's f(x) at the start of each Jacobian, the Cauchy set-up's x0 again when
        // hybrj starts, a restart's best point. It counts as a call, as in NS01A; it can neither
        // meet ACC nor improve the best point, as it did neither the first time.
        int recall(const SmallVector& known, SmallVector& f) {
            ++best.calls;
            f = known;
            return best.calls >= settings.maxfun ? -1 : 0;
        }
        SmallVector cached_x{};  // the Cauchy-step set-up's Jacobian, reused by the first iteration
        SmallMatrix cached_jac{};
        SmallVector df_f0{};  // f at the point of the last Jacobian
        // `f_at_x`: f at x when known (the solver's current point), else nullptr
        int df(const SmallVector& x, const SmallVector* f_at_x, SmallMatrix& jac) {
            if (cached_x.size() == x.size() && cached_x == x) {
                jac = cached_jac;
                cached_x.resize(0);
                return 0;
            }
            SmallVector& f0 = df_f0;
            f0.resize(x.size());
            SmallVector f1(x.size()), xp = x;
            if ((f_at_x ? recall(*f_at_x, f0) : (*this)(x, f0)) < 0) return -1;
            for (Eigen::Index j = 0; j < x.size(); ++j) {
                xp[j] = x[j] + settings.dstep;
                if ((*this)(xp, f1) < 0) return -1;
                for (Eigen::Index i = 0; i < x.size(); ++i) jac(i, j) = (f1[i] - f0[i]) / settings.dstep;
                xp[j] = x[j];
            }
            return 0;
        }
    } functor{residual, settings, {}};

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
        if (settings.cauchy_first_step && attempt == 0) {
            SmallMatrix jac(n, n);
            if (functor.df(x, nullptr, jac) < 0) break;  // a probe met ACC (NS01A tests them too)
            SmallVector g, jg_vec;
            small_kernels::transpose_times(jac, functor.df_f0, g);  // g = J^T f
            small_kernels::times(jac, g, jg_vec);                   // J g
            const double jg = small_kernels::squared_norm(jg_vec.data(), n);
            const double g_norm = std::sqrt(small_kernels::squared_norm(g.data(), n));  // Eigen's norm()
            if (jg > 0.0) bound = std::min(bound, std::pow(g_norm, 3) / jg);
            functor.cached_x = x;
            functor.cached_jac = jac;
        }
        const double xnorm = std::sqrt(small_kernels::squared_norm(x.data(), n));  // x.norm()
        const double factor = xnorm > 0.0 ? bound / xnorm : bound;
        const SmallVector* known_f = attempt > 0 ? &functor.best.f
                                     : settings.cauchy_first_step ? &functor.df_f0
                                                                  : nullptr;
        const Eigen::Index maxfev = settings.maxfun - functor.best.calls;
        switch (n) {  // the solver for the model's sizes (MOVEB 3-5, FORCES 3 or 6), else any size
        case 3: run_hybrj<3>(functor, x, factor, maxfev, known_f); break;
        case 4: run_hybrj<4>(functor, x, factor, maxfev, known_f); break;
        case 5: run_hybrj<5>(functor, x, factor, maxfev, known_f); break;
        case 6: run_hybrj<6>(functor, x, factor, maxfev, known_f); break;
        default: run_hybrj<Eigen::Dynamic>(functor, x, factor, maxfev, known_f); break;
        }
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
