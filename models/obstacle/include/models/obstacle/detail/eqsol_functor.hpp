// EQSOL's internals: the functor that gives hybrj NS01A's stopping rule, call count and
// forward-difference Jacobian, one hybrj run, and NS01A's first step bound (eqsol.hpp).
#pragma once

#include <algorithm>
#include <cmath>

#include "models/obstacle/detail/small_hybrid.hpp"
#include "models/obstacle/detail/small_kernels.hpp"
#include "models/obstacle/eqsol_types.hpp"

namespace sweep::models::obstacle::detail {

// `residual(x, f)` fills f (same size as x). It may be called many times; it must be pure.
template <class Residual>
struct EqsolFunctor {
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
};

// NS01A's first step bound (U15): the length of the Cauchy step of the Jacobian at x, at most
// `bound`; the Jacobian is kept for hybrj's first iteration. False: a probe met ACC.
template <class Functor>
bool cauchy_bound(Functor& functor, const SmallVector& x, double& bound) {
    const Eigen::Index n = x.size();
    SmallMatrix jac(n, n);
    if (functor.df(x, nullptr, jac) < 0) return false;  // a probe met ACC (NS01A tests them too)
    SmallVector g, jg_vec;
    small_kernels::transpose_times(jac, functor.df_f0, g);  // g = J^T f
    small_kernels::times(jac, g, jg_vec);                   // J g
    const double jg = small_kernels::squared_norm(jg_vec.data(), n);
    const double g_norm = std::sqrt(small_kernels::squared_norm(g.data(), n));  // Eigen's norm()
    if (jg > 0.0) bound = std::min(bound, std::pow(g_norm, 3) / jg);
    functor.cached_x = x;
    functor.cached_jac = jac;
    return true;
}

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

// The solver for the model's sizes (MOVEB 3-5, FORCES 3 or 6), else any size.
template <class Functor>
void run_hybrj_sized(Functor& functor, SmallVector& x, double factor, Eigen::Index maxfev, const SmallVector* known_f) {
    switch (x.size()) {
    case 3: run_hybrj<3>(functor, x, factor, maxfev, known_f); break;
    case 4: run_hybrj<4>(functor, x, factor, maxfev, known_f); break;
    case 5: run_hybrj<5>(functor, x, factor, maxfev, known_f); break;
    case 6: run_hybrj<6>(functor, x, factor, maxfev, known_f); break;
    default: run_hybrj<Eigen::Dynamic>(functor, x, factor, maxfev, known_f); break;
    }
}

}  // namespace sweep::models::obstacle::detail
