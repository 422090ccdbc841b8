// Sensitivity estimators that stream over a design's blocks in constant memory.
//
// Sobol' indices from Saltelli blocks (f(A), f(AB_1..AB_D), [f(BA_1..BA_D)], f(B)), on outputs
// centred by the sample mean m and with V the variance of the 2N values f(A), f(B):
//   S1_i  = mean((f(B) - m) (f(AB_i) - f(A))) / V           Saltelli et al. (2010), Table 2 (b)
//   ST_i  = mean((f(A) - f(AB_i))^2) / (2 V)                 Jansen (1999), Saltelli et al. (2010) (f)
//   S2_ij = mean((f(BA_i) - m)(f(AB_j) - m) - (f(A) - m)(f(B) - m)) / V - S1_i - S1_j   Saltelli (2002)
// Morris elementary effects EE_i = (f(x + delta e_i) - f(x)) / delta in unit-cube coordinates
// (as SALib): mu = mean EE, mu* = mean |EE|, sigma = standard deviation of EE (n - 1).
//
// Confidence intervals come from a Poisson bootstrap over blocks (Hanley & MacGibbon 2006): each
// replicate weighs block j by an independent Poisson(1) count drawn from (seed, replicate, j), so
// the replicates accumulate alongside the estimate in one pass, whatever the block order or count.
// The interval is the percentile interval of the replicates.
#pragma once

#include <cstdint>
#include <vector>

namespace sweep {

struct Interval {
    double estimate = 0.0, low = 0.0, high = 0.0;
};

struct BootstrapSettings {
    std::size_t replicates = 0;  // 0: no intervals (low = high = estimate)
    std::uint64_t seed = 0;
    double confidence = 0.95;
};

// The percentile interval of the replicates (non-finite ones ignored) around `estimate`.
Interval percentile_interval(double estimate, std::vector<double> replicates, double confidence);

// The Poisson(1) weight of block `block` in bootstrap replicate `replicate` (>= 1).
unsigned poisson_weight(std::uint64_t seed, std::uint64_t replicate, std::uint64_t block);

struct SobolIndices {
    std::vector<Interval> first, total;
    std::vector<std::vector<Interval>> second;  // [i][j], i < j; empty without second order
    double mean = 0.0, variance = 0.0;
    std::uint64_t blocks = 0;
};

class SobolEstimator {
public:
    SobolEstimator(std::size_t dimensions, bool second_order, BootstrapSettings bootstrap);
    // One block's outputs in design order: A, AB_1..AB_D, [BA_1..BA_D], B. `block` is its index in
    // the design (it picks the bootstrap weights).
    void add(const double* f, std::uint64_t block);
    SobolIndices result() const;

private:
    std::size_t d_;
    bool second_;
    BootstrapSettings bootstrap_;
    bool shifted_ = false;
    double shift_ = 0.0;        // the first f(A): subtracted from every value for precision only
    std::vector<double> sums_;  // replicate-major blocks of sum_size() accumulators
    std::vector<double> g_;     // the block's shifted values (scratch)
    std::size_t sum_size() const;
    void accumulate(double* sums, double w, const double* g) const;
    SobolIndices estimate(const double* sums) const;
};

struct MorrisEffects {
    std::vector<Interval> mu, mu_star;
    std::vector<double> sigma;
    std::uint64_t trajectories = 0;
};

class MorrisEstimator {
public:
    MorrisEstimator(std::size_t dimensions, double delta, BootstrapSettings bootstrap);
    // One trajectory: f at its D+1 points, and for step s (1..D) the input moved and its direction.
    void add(const double* f, const std::size_t* moved, const int* direction, std::uint64_t trajectory);
    MorrisEffects result() const;

private:
    std::size_t d_;
    double delta_;
    BootstrapSettings bootstrap_;
    std::vector<double> sums_;       // per replicate: weight, then per input sum EE and sum |EE|
    std::vector<double> mean_, m2_;  // Welford for sigma (weights 1)
    std::uint64_t count_ = 0;
};

}  // namespace sweep
