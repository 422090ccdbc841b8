// The dense kernels hybrj needs per iteration (Householder QR, forming Q, Q^T f, R x), restated
// for the obstacle model's n x n systems (n <= small_max) as plain loops in the exact operation
// order of Eigen 3.4's code paths for these dynamic-size, max-8 types on baseline x86-64 (SSE2
// packets of 2 doubles, no FMA), so that the results are bit-identical to
//   Eigen::HouseholderQR<SmallMatrix> qr(a); qr.matrixQR(); qr.householderQ();
//   q.transpose() * v;   a * v;   r.triangularView<Eigen::Upper>() * v;   v.squaredNorm();
// Eigen spends most of its time for n = 3..6 in expression and size dispatch, not arithmetic.
//
// The orders, from Eigen's sources:
//   * row-major gemv (GeneralMatrixVector.h), which computes q.transpose() * v and the
//     Householder reflector's w = v^T A: per output, two lanes over the pairs of the inner index,
//     each starting at +0, added, then the odd tail, then added to a zeroed result;
//   * sum of squares (Redux.h, linear vectorized, no direct access so aligned from 0): the first
//     pair and the second pair as two packet accumulators, the further quads into them, folded,
//     the last pair, the lanes added, then the odd tail;
//   * upper-triangular matrix * vector (TriangularMatrixVector.h, one panel for n <= 8): column
//     by column into a zeroed result.
#pragma once

#include <cmath>
#include <limits>

#include "models/obstacle/detail/small_types.hpp"

namespace sweep::models::obstacle::small_kernels {

using Index = Eigen::Index;

// sum_k a[k] * b[k] as one row of Eigen's row-major gemv adds it to a zeroed result (n >= 0)
inline double gemv_dot(const double* a, const double* b, Index n) {
    double lane0 = 0.0, lane1 = 0.0;
    Index k = 0;
    for (; k + 2 <= n; k += 2) {
        lane0 = a[k] * b[k] + lane0;
        lane1 = a[k + 1] * b[k + 1] + lane1;
    }
    double sum = lane0 + lane1;
    for (; k < n; ++k) sum += a[k] * b[k];
    return 0.0 + sum;
}

// sum_k a[k]^2 as Eigen's squaredNorm() of a contiguous segment (n >= 1)
inline double squared_norm(const double* a, Index n) {
    if (n < 2) return a[0] * a[0];
    const Index pairs = n / 2 * 2, quads = n / 4 * 4;
    double p0 = a[0] * a[0], p1 = a[1] * a[1];
    if (pairs > 2) {
        double q0 = a[2] * a[2], q1 = a[3] * a[3];
        for (Index k = 4; k < quads; k += 4) {
            p0 += a[k] * a[k];
            p1 += a[k + 1] * a[k + 1];
            q0 += a[k + 2] * a[k + 2];
            q1 += a[k + 3] * a[k + 3];
        }
        p0 += q0;
        p1 += q1;
        if (pairs > quads) {
            p0 += a[quads] * a[quads];
            p1 += a[quads + 1] * a[quads + 1];
        }
    }
    double sum = p0 + p1;
    for (Index k = pairs; k < n; ++k) sum += a[k] * a[k];
    return sum;
}

// H = I - tau v v^T with v = (1, essential) applied from the left to the `cols` columns starting at
// `a` (column stride `stride`, rows 0..m): Eigen's applyHouseholderOnTheLeft.
inline void reflect_columns(double* a, Index stride, Index cols, const double* essential, Index m, double tau) {
    if (m == 0) {  // one row: the block is scaled by 1 - tau
        for (Index j = 0; j < cols; ++j) a[j * stride] *= 1.0 - tau;
        return;
    }
    if (tau == 0.0) return;
    for (Index j = 0; j < cols; ++j) {
        double* col = a + j * stride;
        double w = gemv_dot(col + 1, essential, m);  // essential^T * bottom
        w += col[0];                                 // + row 0
        col[0] -= tau * w;
        for (Index i = 0; i < m; ++i) col[1 + i] -= w * (tau * essential[i]);
    }
}

// In place: R on and above the diagonal, the essential parts of the reflectors below it, and
// their coefficients in tau (Eigen's householder_qr_inplace_unblocked with makeHouseholder).
template <int N = Eigen::Dynamic>
inline void householder_qr(SmallMatrix& a, SmallVector& tau) {
    const Index n = size_or<N>(a.rows());
    tau.resize(n);
    double* data = a.data();
    for (Index k = 0; k < n; ++k) {
        double* col = data + k * n + k;  // column k from the diagonal down
        const Index m = n - k - 1;
        const double c0 = col[0];
        const double tail = m == 0 ? 0.0 : squared_norm(col + 1, m);
        double beta = c0, t = 0.0;
        if (tail <= std::numeric_limits<double>::min()) {
            for (Index i = 1; i <= m; ++i) col[i] = 0.0;
        } else {
            beta = std::sqrt(c0 * c0 + tail);
            if (c0 >= 0.0) beta = -beta;
            const double scale = c0 - beta;
            for (Index i = 1; i <= m; ++i) col[i] = col[i] / scale;
            t = (beta - c0) / beta;
        }
        tau[k] = t;
        col[0] = beta;
        reflect_columns(col + n, n, m, col + 1, m, t);  // the columns right of k, rows k..n-1
    }
}

// Q = H_0 H_1 ... H_{n-1} from householder_qr's output (Eigen's HouseholderSequence::evalTo).
template <int N = Eigen::Dynamic>
inline void householder_q(const SmallMatrix& qr, const SmallVector& tau, SmallMatrix& q) {
    const Index n = size_or<N>(qr.rows());
    q.setIdentity(n, n);
    for (Index k = n - 1; k >= 0; --k) {
        const Index m = n - k - 1;
        reflect_columns(q.data() + k * n + k, n, m + 1, qr.data() + k * n + k + 1, m, tau[k]);
    }
}

// out = a^T v (a square)
template <int N = Eigen::Dynamic>
inline void transpose_times(const SmallMatrix& a, const SmallVector& v, SmallVector& out) {
    const Index n = size_or<N>(a.rows());
    out.resize(n);
    for (Index i = 0; i < n; ++i) out[i] = gemv_dot(a.data() + i * n, v.data(), n);
}

// out = a v (a square), as Eigen's column-major gemv: per row, the columns in order from +0, added to
// a zeroed result
template <int N = Eigen::Dynamic>
inline void times(const SmallMatrix& a, const SmallVector& v, SmallVector& out) {
    const Index n = size_or<N>(a.rows());
    out.resize(n);
    for (Index i = 0; i < n; ++i) {
        double sum = 0.0;
        for (Index j = 0; j < n; ++j) sum = a(i, j) * v[j] + sum;
        out[i] = 0.0 + sum;
    }
}

// out = upper(r) v + add
template <int N = Eigen::Dynamic>
inline void upper_times_plus(const SmallMatrix& r, const SmallVector& v, const SmallVector& add, SmallVector& out) {
    const Index n = size_or<N>(r.rows());
    double sum[small_max] = {};
    for (Index k = 0; k < n; ++k)
        for (Index i = 0; i <= k; ++i) sum[i] += v[k] * r(i, k);
    out.resize(n);
    for (Index i = 0; i < n; ++i) out[i] = sum[i] + add[i];
}

}  // namespace sweep::models::obstacle::small_kernels
