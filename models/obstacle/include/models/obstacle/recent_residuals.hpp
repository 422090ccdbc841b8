// The last few residual vectors EQSOL computed, keyed on the bits of x. hybrj evaluates f again
// at its current point each time it forms a Jacobian (the point's f is already known), and the
// Cauchy-step set-up evaluates x0 once for its Jacobian and once more when hybrj starts. The
// residuals are pure functions of x, so a recalled f is exactly what the call would compute.
#pragma once

#include <array>
#include <bit>
#include <cstdint>

#include "models/obstacle/small_types.hpp"

namespace sweep::obstacle {

class RecentResiduals {
public:
    // f computed at exactly this x (bit for bit), or nullptr.
    const SmallVector* find(const SmallVector& x) const {
        for (int k = 0; k < used_; ++k) {
            const int slot = (next_ - 1 - k + slots) % slots;  // newest first
            if (same_bits(x_[slot], x)) return &f_[slot];
        }
        return nullptr;
    }
    void remember(const SmallVector& x, const SmallVector& f) {
        x_[next_] = x;
        f_[next_] = f;
        next_ = (next_ + 1) % slots;
        if (used_ < slots) ++used_;
    }

private:
    // enough for a Jacobian's base point behind its difference probes (at most small_max - 1 + 1)
    static constexpr int slots = small_max;
    static bool same_bits(const SmallVector& a, const SmallVector& b) {
        if (a.size() != b.size()) return false;
        for (Eigen::Index i = 0; i < a.size(); ++i)
            if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
        return true;
    }
    std::array<SmallVector, slots> x_{}, f_{};
    int next_ = 0, used_ = 0;
};

}  // namespace sweep::obstacle
