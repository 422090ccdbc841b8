#include <algorithm>
#include <cmath>

#include "sweep/sampling.hpp"
#include "sweep/sensitivity.hpp"

namespace sweep {
namespace {

constexpr std::uint64_t bootstrap_stream = 0x626f6f74ULL;

// Accumulator layout of one replicate: W, sum gA, sum gB, sum gA^2, sum gB^2, then per input
// P_i = sum gB (gAB_i - gA), Q_i = sum (gAB_i - gA), T_i = sum (gA - gAB_i)^2, then per pair i < j
// X_ij = sum (gBA_i gAB_j - gA gB), Y_ij = sum (gBA_i + gAB_j - gA - gB). All weighted.
enum Head : std::size_t { w_sum, a_sum, b_sum, aa_sum, bb_sum, head_size };

std::size_t pairs(std::size_t d) { return d * (d - 1) / 2; }

}  // namespace

Interval percentile_interval(double estimate, std::vector<double> replicates, double confidence) {
    std::erase_if(replicates, [](double v) { return !std::isfinite(v); });  // a replicate that drew no block
    if (replicates.empty()) return {estimate, estimate, estimate};
    std::sort(replicates.begin(), replicates.end());
    const auto at = [&](double q) {  // linear interpolation between order statistics
        const double pos = q * static_cast<double>(replicates.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(pos));
        const auto hi = std::min(lo + 1, replicates.size() - 1);
        return replicates[lo] + (pos - static_cast<double>(lo)) * (replicates[hi] - replicates[lo]);
    };
    return {estimate, at((1.0 - confidence) / 2.0), at((1.0 + confidence) / 2.0)};
}

unsigned poisson_weight(std::uint64_t seed, std::uint64_t replicate, std::uint64_t block) {
    const double u = counter_uniform(seed, bootstrap_stream + replicate, block);
    double p = std::exp(-1.0), cdf = p;
    unsigned k = 0;
    while (u > cdf && k < 30) {
        ++k;
        p /= k;
        cdf += p;
    }
    return k;
}

SobolEstimator::SobolEstimator(std::size_t dimensions, bool second_order, BootstrapSettings bootstrap)
    : d_(dimensions), second_(second_order), bootstrap_(bootstrap), sums_((bootstrap.replicates + 1) * sum_size(), 0.0) {}

std::size_t SobolEstimator::sum_size() const { return head_size + 3 * d_ + (second_ ? 2 * pairs(d_) : 0); }

void SobolEstimator::accumulate(double* s, double w, const double* g) const {
    const double ga = g[0], gb = g[second_ ? 2 * d_ + 1 : d_ + 1];
    s[w_sum] += w;
    s[a_sum] += w * ga;
    s[b_sum] += w * gb;
    s[aa_sum] += w * ga * ga;
    s[bb_sum] += w * gb * gb;
    double* p = s + head_size;
    for (std::size_t i = 0; i < d_; ++i) {
        const double diff = g[1 + i] - ga;
        p[3 * i] += w * gb * diff;
        p[3 * i + 1] += w * diff;
        p[3 * i + 2] += w * diff * diff;
    }
    if (!second_) return;
    double* x = p + 3 * d_;
    std::size_t k = 0;
    for (std::size_t i = 0; i < d_; ++i) {
        const double ba_i = g[1 + d_ + i];
        for (std::size_t j = i + 1; j < d_; ++j, ++k) {
            const double ab_j = g[1 + j];
            x[2 * k] += w * (ba_i * ab_j - ga * gb);
            x[2 * k + 1] += w * (ba_i + ab_j - ga - gb);
        }
    }
}

void SobolEstimator::add(const double* f, std::uint64_t block) {
    const std::size_t n = second_ ? 2 * d_ + 2 : d_ + 2;
    if (!shifted_) {
        shift_ = f[0];
        shifted_ = true;
    }
    g_.assign(f, f + n);
    for (auto& v : g_) v -= shift_;
    const double* g = g_.data();
    accumulate(sums_.data(), 1.0, g);
    for (std::size_t r = 1; r <= bootstrap_.replicates; ++r) {
        const unsigned w = poisson_weight(bootstrap_.seed, r, block);
        if (w) accumulate(sums_.data() + r * sum_size(), static_cast<double>(w), g);
    }
}

SobolIndices SobolEstimator::estimate(const double* s) const {
    SobolIndices out;
    const double w = s[w_sum];
    const double m = (s[a_sum] + s[b_sum]) / (2.0 * w);
    const double v = (s[aa_sum] + s[bb_sum]) / (2.0 * w) - m * m;
    out.mean = m + shift_;
    out.variance = v;
    const double* p = s + head_size;
    std::vector<double> first(d_);
    for (std::size_t i = 0; i < d_; ++i) {
        first[i] = (p[3 * i] / w - m * p[3 * i + 1] / w) / v;
        out.first.push_back({first[i], first[i], first[i]});
        const double total = p[3 * i + 2] / (2.0 * w) / v;
        out.total.push_back({total, total, total});
    }
    if (!second_) return out;
    const double* x = p + 3 * d_;
    out.second.assign(d_, std::vector<Interval>(d_, Interval{NAN, NAN, NAN}));
    std::size_t k = 0;
    for (std::size_t i = 0; i < d_; ++i) {
        for (std::size_t j = i + 1; j < d_; ++j, ++k) {
            const double s2 = (x[2 * k] / w - m * x[2 * k + 1] / w) / v - first[i] - first[j];
            out.second[i][j] = {s2, s2, s2};
        }
    }
    return out;
}

SobolIndices SobolEstimator::result() const {
    SobolIndices out = estimate(sums_.data());
    out.blocks = static_cast<std::uint64_t>(sums_[w_sum]);
    if (bootstrap_.replicates == 0 || out.blocks == 0) return out;
    std::vector<SobolIndices> reps;
    for (std::size_t r = 1; r <= bootstrap_.replicates; ++r) reps.push_back(estimate(sums_.data() + r * sum_size()));
    const auto interval = [&](double est, auto&& pick) {
        std::vector<double> values;
        for (const auto& rep : reps) values.push_back(pick(rep));
        return percentile_interval(est, std::move(values), bootstrap_.confidence);
    };
    for (std::size_t i = 0; i < d_; ++i) {
        out.first[i] = interval(out.first[i].estimate, [i](const SobolIndices& r) { return r.first[i].estimate; });
        out.total[i] = interval(out.total[i].estimate, [i](const SobolIndices& r) { return r.total[i].estimate; });
        for (std::size_t j = i + 1; second_ && j < d_; ++j) {
            out.second[i][j] = interval(out.second[i][j].estimate, [i, j](const SobolIndices& r) { return r.second[i][j].estimate; });
        }
    }
    return out;
}

}  // namespace sweep
