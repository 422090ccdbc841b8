// The distribution of one sampled or designed input ("sample", "saltelli" and "morris" axes): a
// point u of the unit cube becomes the input's value by the distribution's quantile function, so
// the designs (and their indices) are those of the unit cube whatever the inputs' distributions.
//
//   "p": [low, high]                                          uniform (the default form)
//   "p": {"dist": "uniform", "low": a, "high": b}
//   "p": {"dist": "normal", "mean": m, "sd": s}
//   "p": {"dist": "lognormal", "mu": m, "sigma": s}           exp of a normal(mu, sigma): mu, sigma of the log
//   "p": {"dist": "truncnormal", "mean": m, "sd": s, "low": a, "high": b}
//                                                             normal(m, s) restricted to [a, b]
#pragma once

#include <string>

#include "sweep/input.hpp"

namespace sweep {

struct Distribution {
    enum class Kind { uniform, normal, lognormal, truncnormal };
    Kind kind = Kind::uniform;
    double low = 0.0, high = 1.0;  // uniform, truncnormal
    double mean = 0.0, sd = 1.0;   // normal, truncnormal; mu and sigma of the log for lognormal

    // The value at u in [0, 1]. Uniform: low + u (high - low), high at u >= 1 (as the designs have
    // always laid it out). An unbounded distribution takes u = 0 as 2^-33 (half the 32-bit
    // resolution of the designs' points, about 6.3 standard deviations) and u = 1 as 1 - 2^-53.
    double quantile(double u) const;
    bool bounded() const { return kind == Kind::uniform || kind == Kind::truncnormal; }
    std::string describe() const;  // "normal(mean 0, sd 1)", for messages and `plan`
};

// Reads params[name]: [low, high] or a {"dist": ...} object. Throws InputError at its pointer.
Distribution read_distribution(const InputView& params, const std::string& name);

// The standard normal's cumulative distribution and its inverse (Acklam's rational approximation
// refined by one Halley step on erfc: within a few ulps over (0, 1)).
double normal_cdf(double x);
double normal_quantile(double p);

}  // namespace sweep
