// The vector and matrix types of EQSOL: dynamic size, at most small_max, storage on the stack.
//
// The maximum size is 8, not 6, on purpose: Eigen picks its product kernel from the compile-time
// maximum size (EIGEN_CACHEFRIENDLY_PRODUCT_THRESHOLD = 8); below 8 it would switch from gemv to
// coefficient-wise products, which round differently (small_kernels.hpp restates the gemv order;
// the remaining Eigen products, in the Cauchy-step set-up, still rely on it).
#pragma once

#include <Eigen/Core>

namespace sweep::models::obstacle {

inline constexpr int small_max = 8;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, small_max, 1>;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, small_max, small_max>;
static_assert(small_max >= EIGEN_CACHEFRIENDLY_PRODUCT_THRESHOLD, "keep Eigen's gemv kernels (see above)");

// The size n of a system: the template argument N when the solver is instantiated for one size
// (EQSOL does so for 3..6 unknowns: its short loops then unroll), else the run-time size.
template <int N>
constexpr Eigen::Index size_or(Eigen::Index runtime) {
    return N == Eigen::Dynamic ? runtime : N;
}

}  // namespace sweep::models::obstacle
