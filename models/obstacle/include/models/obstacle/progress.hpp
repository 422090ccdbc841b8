// Stall detection for the movement loop: MOVEB can keep "solving" without moving the vehicle on
// (tight mode: |dCG| = STEP is met by stepping back and forth; legacy: a residual below the abort
// limit at the same place). The listing would loop until the cap; the port stops after a window.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

namespace sweep::models::obstacle {

// Progress of the CG over the last `window` positions: how far the best x' and the range of z'
// were extended (a climb up a near-vertical face moves z', not x'). A crossing whose progress over
// a full window is below `min_gain` is stalled.
class ProgressWatch {
public:
    static constexpr std::size_t window = 50;

    // Records the CG after a position; true when the last `window` positions extended the CG's
    // reach by less than `min_gain` (in).
    bool stalled_after(double x_cg, double z_cg, double min_gain) {
        if (count_ == 0) { best_x_ = x_cg; z_max_ = z_min_ = z_cg; }
        best_x_ = std::max(best_x_, x_cg);
        z_max_ = std::max(z_max_, z_cg);
        z_min_ = std::min(z_min_, z_cg);
        const double reach = best_x_ + (z_max_ - z_min_);  // grows with every new x' or z' extreme
        const std::size_t slot = count_ % window;
        const bool full = count_ >= window;
        const double gain = full ? reach - reach_[slot] : 0.0;
        reach_[slot] = reach;
        ++count_;
        return full && gain < min_gain;
    }
    std::size_t positions() const { return count_; }

private:
    std::array<double, window> reach_{};
    std::size_t count_ = 0;
    double best_x_ = 0.0, z_max_ = 0.0, z_min_ = 0.0;
};

}  // namespace sweep::models::obstacle
