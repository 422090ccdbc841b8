#include <algorithm>
#include <cmath>

#include "sweep/sensitivity.hpp"

namespace sweep {
MorrisEstimator::MorrisEstimator(std::size_t dimensions, double delta, BootstrapSettings bootstrap)
    : d_(dimensions), delta_(delta), bootstrap_(bootstrap), sums_((bootstrap.replicates + 1) * (1 + 2 * dimensions), 0.0),
      mean_(dimensions, 0.0), m2_(dimensions, 0.0) {}

void MorrisEstimator::add(const double* f, const std::size_t* moved, const int* direction, std::uint64_t trajectory) {
    std::vector<double> ee(d_, 0.0);
    for (std::size_t s = 1; s <= d_; ++s) ee[moved[s - 1]] = (f[s] - f[s - 1]) / (direction[s - 1] * delta_);
    ++count_;
    for (std::size_t i = 0; i < d_; ++i) {  // Welford: sigma without cancellation
        const double before = mean_[i];
        mean_[i] += (ee[i] - before) / static_cast<double>(count_);
        m2_[i] += (ee[i] - before) * (ee[i] - mean_[i]);
    }
    const std::size_t stride = 1 + 2 * d_;
    for (std::size_t r = 0; r <= bootstrap_.replicates; ++r) {
        const double w = r == 0 ? 1.0 : static_cast<double>(poisson_weight(bootstrap_.seed, r, trajectory));
        if (w == 0.0) continue;
        double* s = sums_.data() + r * stride;
        s[0] += w;
        for (std::size_t i = 0; i < d_; ++i) {
            s[1 + 2 * i] += w * ee[i];
            s[2 + 2 * i] += w * std::abs(ee[i]);
        }
    }
}

MorrisEffects MorrisEstimator::result() const {
    MorrisEffects out;
    out.trajectories = count_;
    const std::size_t stride = 1 + 2 * d_;
    for (std::size_t i = 0; i < d_; ++i) {
        std::vector<double> mu, mu_star;
        for (std::size_t r = 1; r <= bootstrap_.replicates; ++r) {
            const double* s = sums_.data() + r * stride;
            mu.push_back(s[1 + 2 * i] / s[0]);
            mu_star.push_back(s[2 + 2 * i] / s[0]);
        }
        const double w = sums_[0];
        out.mu.push_back(percentile_interval(sums_[1 + 2 * i] / w, std::move(mu), bootstrap_.confidence));
        out.mu_star.push_back(percentile_interval(sums_[2 + 2 * i] / w, std::move(mu_star), bootstrap_.confidence));
        out.sigma.push_back(count_ > 1 ? std::sqrt(m2_[i] / static_cast<double>(count_ - 1)) : NAN);
    }
    return out;
}

}  // namespace sweep
