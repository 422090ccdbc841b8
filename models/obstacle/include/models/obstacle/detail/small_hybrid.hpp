// Eigen's HybridNonLinearSolver (MINPACK hybrj, unsupported/Eigen/src/NonLinearOptimization,
// MPL-2.0, Thomas Capricelli) restated for the obstacle model's 3-6 unknowns with storage on the
// stack: Eigen's version allocates ~25 heap blocks per solve (its vectors, the QR, the Givens
// lists), which was a third of the M151 table's time.
//
// The arithmetic is Eigen's, statement for statement (dogleg, r1updt, r1mpyq included), so results
// are bit-identical, except where Eigen's r1updt read an uninitialised rotation (see there). The dense
// kernels (QR, Q, Q^T f, R x) are plain loops in Eigen's operation order (small_kernels.hpp).
// EQSOL uses no variable scaling, so hybrj's diag is 1 and its products and quotients by diag
// (exact) are left out.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Jacobi>
#include <unsupported/Eigen/NonLinearOptimization>

#include "models/obstacle/detail/small_kernels.hpp"
#include "models/obstacle/detail/small_types.hpp"

namespace sweep::models::obstacle {

namespace small_detail {

using Rotations = std::array<Eigen::JacobiRotation<double>, small_max>;

// Eigen's stableNorm() (StableNorm.h, 3.4) for at most small_max entries, without its block
// machinery, which was the largest single cost: one block, max |v_i| as the scale, and the sum of
// squares in the order of Eigen's SSE2 reduction (two lanes over pairs, the pairs of a second
// accumulator folded in, then the odd tail). No FMA: the build targets baseline x86-64.
template <int N = Eigen::Dynamic>
inline double stable_norm(const double* v, Eigen::Index runtime_n) {
    const Eigen::Index n = size_or<N>(runtime_n);
    if (n == 1) return std::abs(v[0]);
    if (n == 0) return 0.;
    double max_abs = 0., abs_sum = 0.;  // abs_sum: NaN exactly when an entry is NaN (all terms >= 0)
    for (Eigen::Index i = 0; i < n; ++i) {
        const double a = std::abs(v[i]);
        abs_sum += a;
        max_abs = a > max_abs ? a : max_abs;
    }
    double scale = 0., inv_scale = 1., ssq = 0.;
    if (abs_sum != abs_sum) max_abs = std::numeric_limits<double>::quiet_NaN();
    if (max_abs > scale) {
        const double tmp = 1. / max_abs;
        if (tmp > Eigen::NumTraits<double>::highest()) {
            inv_scale = Eigen::NumTraits<double>::highest();
            scale = 1. / inv_scale;
        } else if (max_abs > Eigen::NumTraits<double>::highest()) {
            inv_scale = 1.;
            scale = max_abs;
        } else {
            scale = max_abs;
            inv_scale = tmp;
        }
    } else if (max_abs != max_abs) {
        scale = max_abs;
    }
    if (scale > 0.) {
        double e[small_max];
        for (Eigen::Index i = 0; i < n; ++i) {
            const double t = v[i] * inv_scale;
            e[i] = t * t;
        }
        const Eigen::Index pairs = n / 2 * 2, quads = n / 4 * 4;
        double sum;
        if (pairs > 0) {
            double l0 = e[0], l1 = e[1];
            if (pairs > 2) {
                double m0 = e[2], m1 = e[3];
                for (Eigen::Index i = 4; i < quads; i += 4) {
                    l0 += e[i]; l1 += e[i + 1];
                    m0 += e[i + 2]; m1 += e[i + 3];
                }
                l0 += m0; l1 += m1;
                if (pairs > quads) { l0 += e[quads]; l1 += e[quads + 1]; }
            }
            sum = l0 + l1;
            for (Eigen::Index i = pairs; i < n; ++i) sum += e[i];
        } else {
            sum = e[0];
        }
        ssq = sum;  // Eigen: ssq += sum from 0, and 0 + sum has the bits of sum (a sum of squares: +0, > 0 or NaN)
    }
    return scale * std::sqrt(ssq);
}
template <int N = Eigen::Dynamic>
inline double stable_norm(const SmallVector& v) {
    return stable_norm<N>(v.data(), v.size());
}

// hybrj's dogleg (diag = 1). Eigen's row(j).tail().dot() over a row of the column-major R has no
// packet access: a plain sum from the first product. Returns |x| when x is the Gauss-Newton step
// (computed here; the caller's |-x| has the same bits), else -1.
template <int N = Eigen::Dynamic>
inline double dogleg(const SmallMatrix& qrfac, const SmallVector& qtb, double delta, SmallVector& x) {
    using Index = Eigen::Index;
    Index i, j;
    double sum, temp, alpha, bnorm, gnorm, qnorm, sgnorm;
    const double epsmch = Eigen::NumTraits<double>::epsilon();
    const Index n = size_or<N>(qrfac.cols());
    double wa1[small_max], wa2[small_max];
    for (j = n - 1; j >= 0; --j) {
        temp = qrfac(j, j);
        if (temp == 0.) {
            temp = epsmch * qrfac.col(j).head(j + 1).maxCoeff();
            if (temp == 0.) temp = epsmch;
        }
        if (j == n - 1) {
            x[j] = qtb[j] / temp;
        } else {
            double dot = qrfac(j, j + 1) * x[j + 1];
            for (i = j + 2; i < n; ++i) dot += qrfac(j, i) * x[i];
            x[j] = (qtb[j] - dot) / temp;
        }
    }
    qnorm = stable_norm<N>(x);
    if (qnorm <= delta) return qnorm;
    for (i = 0; i < n; ++i) wa1[i] = 0.;
    for (j = 0; j < n; ++j)
        for (i = j; i < n; ++i) wa1[i] += qrfac(j, i) * qtb[j];
    gnorm = stable_norm<N>(wa1, n);
    sgnorm = 0.;
    alpha = delta / qnorm;
    if (gnorm == 0.) goto algo_end;
    for (i = 0; i < n; ++i) wa1[i] /= gnorm;
    for (j = 0; j < n; ++j) {
        sum = 0.;
        for (i = j; i < n; ++i) sum += qrfac(j, i) * wa1[i];
        wa2[j] = sum;
    }
    temp = stable_norm<N>(wa2, n);
    sgnorm = gnorm / temp / temp;
    alpha = 0.;
    if (sgnorm >= delta) goto algo_end;
    bnorm = stable_norm<N>(qtb);
    temp = bnorm / gnorm * (bnorm / qnorm) * (sgnorm / delta);
    temp = temp - delta / qnorm * Eigen::numext::abs2(sgnorm / delta) +
           std::sqrt(Eigen::numext::abs2(temp - delta / qnorm) +
                     (1. - Eigen::numext::abs2(delta / qnorm)) * (1. - Eigen::numext::abs2(sgnorm / delta)));
    alpha = delta / qnorm * (1. - Eigen::numext::abs2(sgnorm / delta)) / temp;
algo_end:
    temp = (1. - alpha) * (std::min)(sgnorm, delta);
    for (i = 0; i < n; ++i) x[i] = temp * wa1[i] + alpha * x[i];
    return -1.;
}

// Eigen's JacobiRotation::makeGivens(p, q) for real scalars (Jacobi.h, 3.4), statement for
// statement, inline: Eigen's out-of-line copy was 7 % of the M151 table's time.
inline Eigen::JacobiRotation<double> make_givens(double p, double q) {
    double c, s;
    if (q == 0.) {
        c = p < 0. ? -1. : 1.;
        s = 0.;
    } else if (p == 0.) {
        c = 0.;
        s = q < 0. ? 1. : -1.;
    } else if (std::abs(p) > std::abs(q)) {
        const double t = q / p;
        double u = std::sqrt(1. + t * t);
        if (p < 0.) u = -u;
        c = 1. / u;
        s = -t * c;
    } else {
        const double t = p / q;
        double u = std::sqrt(1. + t * t);
        if (q < 0.) u = -u;
        s = -1. / u;
        c = -t * s;
    }
    return {c, s};
}

template <int N = Eigen::Dynamic>
inline void r1updt(SmallMatrix& s, const SmallVector& u, Rotations& v_givens, Rotations& w_givens, SmallVector& v,
                   SmallVector& w, bool* sing) {
    using Index = Eigen::Index;
    const Eigen::JacobiRotation<double> identity(1, 0);
    const Index m = size_or<N>(s.rows()), n = size_or<N>(s.cols());
    Index i, j = 1;
    double temp;
    Eigen::JacobiRotation<double> givens;
    w[n - 1] = s(n - 1, n - 1);
    for (j = n - 2; j >= 0; --j) {
        w[j] = 0.;
        if (v[j] != 0.) {
            givens = make_givens(-v[n - 1], v[j]);
            v[n - 1] = givens.s() * v[j] + givens.c() * v[n - 1];
            v_givens[j] = givens;
            for (i = j; i < m; ++i) {
                temp = givens.c() * s(j, i) - givens.s() * w[i];
                w[i] = givens.s() * s(j, i) + givens.c() * w[i];
                s(j, i) = temp;
            }
        } else
            v_givens[j] = identity;
    }
    for (i = 0; i < n; ++i) w[i] += v[n - 1] * u[i];
    *sing = false;
    for (j = 0; j < n - 1; ++j) {
        if (w[j] != 0.) {
            givens = make_givens(-s(j, j), w[j]);
            for (i = j; i < m; ++i) {
                temp = givens.c() * s(j, i) + givens.s() * w[i];
                w[i] = -givens.s() * s(j, i) + givens.c() * w[i];
                s(j, i) = temp;
            }
            w_givens[j] = givens;
        } else {
            // MINPACK's r1updt: no rotation where w(j) = 0. Eigen's port writes v_givens[j] here (a
            // slip) and leaves w_givens[j] unset, so r1mpyq then applied an uninitialised rotation:
            // results depended on the stack contents, different at -j1 and -j2 for a trailer
            // crossing of the M151; the M60A1 tight table takes this branch too.
            w_givens[j] = identity;
        }
        if (s(j, j) == 0.) *sing = true;
    }
    s(n - 1, n - 1) = w[n - 1];
    if (s(j, j) == 0.) *sing = true;
}

template <int M = Eigen::Dynamic, int N = Eigen::Dynamic>
inline void r1mpyq(Eigen::Index runtime_m, Eigen::Index runtime_n, double* a, const Rotations& v_givens,
                   const Rotations& w_givens) {
    const Eigen::Index m = size_or<M>(runtime_m), n = size_or<N>(runtime_n);
    for (Eigen::Index j = n - 2; j >= 0; --j)
        for (Eigen::Index i = 0; i < m; ++i) {
            const double temp = v_givens[j].c() * a[i + m * j] - v_givens[j].s() * a[i + m * (n - 1)];
            a[i + m * (n - 1)] = v_givens[j].s() * a[i + m * j] + v_givens[j].c() * a[i + m * (n - 1)];
            a[i + m * j] = temp;
        }
    for (Eigen::Index j = 0; j < n - 1; ++j)
        for (Eigen::Index i = 0; i < m; ++i) {
            const double temp = w_givens[j].c() * a[i + m * j] + w_givens[j].s() * a[i + m * (n - 1)];
            a[i + m * (n - 1)] = -w_givens[j].s() * a[i + m * j] + w_givens[j].c() * a[i + m * (n - 1)];
            a[i + m * j] = temp;
        }
}

}  // namespace small_detail

// hybrj with external scaling (the only mode EQSOL uses). Functor: int operator()(x, f),
// int recall(f_known, f) (a call whose f is known) and int df(x, f_at_x, jac), negative to stop.
template <class Functor, int N = Eigen::Dynamic>
class SmallHybridSolver {
public:
    using Status = Eigen::HybridNonLinearSolverSpace::Status;
    struct Parameters {
        double factor = 100.;
        Eigen::Index maxfev = 1000;
        double xtol = std::sqrt(Eigen::NumTraits<double>::epsilon());
    };

    explicit SmallHybridSolver(Functor& functor) : functor_(functor) {}

    Parameters parameters;
    SmallVector fvec, qtf;
    SmallMatrix fjac, R;
    Eigen::Index nfev = 0, njev = 0, iter = 0;
    double fnorm = 0.;

    // `known_f`: f at x when it was computed before (see the functor's recall), else nullptr
    Status solveInit(SmallVector& x, const SmallVector* known_f = nullptr) {
        n_ = size_or<N>(x.size());
        wa1_.resize(n_); wa2_.resize(n_); wa3_.resize(n_); wa4_.resize(n_);
        fvec.resize(n_);
        qtf.resize(n_);
        fjac.resize(n_, n_);
        nfev = 0;
        njev = 0;
        if (n_ <= 0 || parameters.xtol < 0. || parameters.maxfev <= 0 || parameters.factor <= 0.)
            return Eigen::HybridNonLinearSolverSpace::ImproperInputParameters;
        nfev = 1;
        if ((known_f ? functor_.recall(*known_f, fvec) : functor_(x, fvec)) < 0)
            return Eigen::HybridNonLinearSolverSpace::UserAsked;
        fnorm = small_detail::stable_norm<N>(fvec);
        iter = 1;
        ncsuc_ = ncfail_ = nslow1_ = nslow2_ = 0;
        return Eigen::HybridNonLinearSolverSpace::Running;
    }

    Status solveOneStep(SmallVector& x) {
        using namespace Eigen::HybridNonLinearSolverSpace;
        small_detail::Rotations v_givens, w_givens;
        bool jeval = true;
        if (functor_.df(x, &fvec, fjac) < 0) return UserAsked;  // fvec is f(x)
        ++njev;  // (hybrj's column norms of the Jacobian set diag only in its mode 1: not computed)
        if (iter == 1) {
            xnorm_ = small_detail::stable_norm<N>(x);
            delta_ = parameters.factor * xnorm_;
            if (delta_ == 0.) delta_ = parameters.factor;
        }
        R.resize(n_, n_);  // QR of the Jacobian: R (and the reflectors), then fjac = Q and qtf = Q^T f
        for (Eigen::Index k = 0; k < n_ * n_; ++k) R.data()[k] = fjac.data()[k];
        small_kernels::householder_qr<N>(R, tau_);
        small_kernels::householder_q<N>(R, tau_, fjac);
        small_kernels::transpose_times<N>(fjac, fvec, qtf);
        for (;;) {
            const double gauss_newton_norm = small_detail::dogleg<N>(R, qtf, delta_, wa1_);
            for (Eigen::Index i = 0; i < n_; ++i) {
                wa1_[i] = -wa1_[i];
                wa2_[i] = x[i] + wa1_[i];
            }
            const double pnorm = gauss_newton_norm >= 0. ? gauss_newton_norm : small_detail::stable_norm<N>(wa1_);
            if (iter == 1) delta_ = (std::min)(delta_, pnorm);
            if (functor_(wa2_, wa4_) < 0) return UserAsked;
            ++nfev;
            const double fnorm1 = small_detail::stable_norm<N>(wa4_);
            double actred = -1.;
            if (fnorm1 < fnorm) actred = 1. - Eigen::numext::abs2(fnorm1 / fnorm);
            small_kernels::upper_times_plus<N>(R, wa1_, qtf, wa3_);  // R p + Q^T f
            const double temp = small_detail::stable_norm<N>(wa3_);
            double prered = 0.;
            if (temp < fnorm) prered = 1. - Eigen::numext::abs2(temp / fnorm);
            double ratio = 0.;
            if (prered > 0.) ratio = actred / prered;
            if (ratio < .1) {
                ncsuc_ = 0;
                ++ncfail_;
                delta_ = .5 * delta_;
            } else {
                ncfail_ = 0;
                ++ncsuc_;
                if (ratio >= .5 || ncsuc_ > 1) delta_ = (std::max)(delta_, pnorm / .5);
                if (std::abs(ratio - 1.) <= .1) delta_ = pnorm / .5;
            }
            if (ratio >= 1e-4) {
                for (Eigen::Index i = 0; i < n_; ++i) {
                    x[i] = wa2_[i];
                    fvec[i] = wa4_[i];
                }
                xnorm_ = small_detail::stable_norm<N>(wa2_);
                fnorm = fnorm1;
                ++iter;
            }
            ++nslow1_;
            if (actred >= .001) nslow1_ = 0;
            if (jeval) ++nslow2_;
            if (actred >= .1) nslow2_ = 0;
            if (delta_ <= parameters.xtol * xnorm_ || fnorm == 0.) return RelativeErrorTooSmall;
            if (nfev >= parameters.maxfev) return TooManyFunctionEvaluation;
            if (.1 * (std::max)(.1 * delta_, pnorm) <= Eigen::NumTraits<double>::epsilon() * xnorm_) return TolTooSmall;
            if (nslow2_ == 5) return NotMakingProgressJacobian;
            if (nslow1_ == 10) return NotMakingProgressIterations;
            if (ncfail_ == 2) break;
            for (Eigen::Index i = 0; i < n_; ++i) wa1_[i] /= pnorm;
            small_kernels::transpose_times<N>(fjac, wa4_, wa2_);
            if (ratio >= 1e-4)
                for (Eigen::Index i = 0; i < n_; ++i) qtf[i] = wa2_[i];
            for (Eigen::Index i = 0; i < n_; ++i) wa2_[i] = (wa2_[i] - wa3_[i]) / pnorm;
            bool sing = false;
            small_detail::r1updt<N>(R, wa1_, v_givens, w_givens, wa2_, wa3_, &sing);
            small_detail::r1mpyq<N, N>(n_, n_, fjac.data(), v_givens, w_givens);
            small_detail::r1mpyq<1, N>(1, n_, qtf.data(), v_givens, w_givens);
            jeval = false;
        }
        return Running;
    }

private:
    Functor& functor_;
    Eigen::Index n_ = 0;
    double delta_ = 0., xnorm_ = 0.;
    Eigen::Index ncsuc_ = 0, ncfail_ = 0, nslow1_ = 0, nslow2_ = 0;
    SmallVector wa1_, wa2_, wa3_, wa4_, tau_;
};

}  // namespace sweep::models::obstacle
