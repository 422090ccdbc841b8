#include "sweep/distribution.hpp"

#include <cmath>
#include <limits>

namespace sweep {
namespace {

constexpr double smallest_unit = 0x1.0p-33;  // u = 0 of an unbounded distribution
constexpr double sqrt_2pi = 2.50662827463100050242;

// Acklam's coefficients (central region and tails), |relative error| < 1.15e-9 before refinement.
constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                        1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02, 6.680131188771972e+01,
                        -1.328068155288572e+01};
constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                        -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
constexpr double p_low = 0.02425;

double tail(double q) {  // q = sqrt(-2 log p) of the lower tail
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
}

// The standard normal restricted to [alpha, beta] at u, computed on the side of the smaller tail
// probabilities so that a region far in the upper tail keeps its precision.
double truncated_standard(double alpha, double beta, double u) {
    if (alpha > 0.0) return -truncated_standard(-beta, -alpha, 1.0 - u);
    const double lo = normal_cdf(alpha), hi = normal_cdf(beta);
    const double x = normal_quantile(lo + u * (hi - lo));
    return std::fmin(std::fmax(x, alpha), beta);
}

}  // namespace

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double normal_quantile(double p) {
    if (!(p > 0.0)) return -std::numeric_limits<double>::infinity();
    if (!(p < 1.0)) return std::numeric_limits<double>::infinity();
    double x;
    if (p < p_low) {
        x = tail(std::sqrt(-2.0 * std::log(p)));
    } else if (p <= 1.0 - p_low) {
        const double q = p - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
    } else {
        x = -tail(std::sqrt(-2.0 * std::log1p(-p)));
    }
    // one Halley step on the exact cdf (erfc keeps the lower tail's relative precision)
    // e = cdf(x) - p; above the median as (1 - p) - Q(x), Q the upper tail, exact where cdf(x) is near 1
    const double e = p < 0.5 ? normal_cdf(x) - p : (1.0 - p) - 0.5 * std::erfc(x / std::sqrt(2.0));
    const double u = e * sqrt_2pi * std::exp(0.5 * x * x);
    return x - u / (1.0 + 0.5 * x * u);
}

double Distribution::quantile(double u) const {
    switch (kind) {
    case Kind::uniform:
        return u >= 1.0 ? high : low + u * (high - low);
    case Kind::truncnormal:
        if (u <= 0.0) return low;
        if (u >= 1.0) return high;
        return mean + sd * truncated_standard((low - mean) / sd, (high - mean) / sd, u);
    case Kind::normal:
    case Kind::lognormal: {
        const double v = mean + sd * normal_quantile(std::fmin(std::fmax(u, smallest_unit), 1.0 - 0x1.0p-53));
        return kind == Kind::normal ? v : std::exp(v);
    }
    }
    return low;
}

std::string Distribution::describe() const {
    switch (kind) {
    case Kind::uniform: return "uniform(" + format_number(low) + ", " + format_number(high) + ")";
    case Kind::normal: return "normal(mean " + format_number(mean) + ", sd " + format_number(sd) + ")";
    case Kind::lognormal: return "lognormal(mu " + format_number(mean) + ", sigma " + format_number(sd) + ")";
    case Kind::truncnormal: return "truncnormal(mean " + format_number(mean) + ", sd " + format_number(sd) + ", [" + format_number(low) + ", " + format_number(high) + "])";
    }
    return "";
}

Distribution read_distribution(const InputView& params, const std::string& name) {
    Distribution dist;
    if (!params.json().at(name).is_object()) {
        const auto lo_hi = params.numbers(name);
        if (lo_hi.size() != 2 || !(lo_hi[0] < lo_hi[1])) params.fail(name, "expected [low, high] with low < high");
        dist.low = lo_hi[0];
        dist.high = lo_hi[1];
        return dist;
    }
    const auto spec = params.object(name);
    const auto kind = spec.choice("dist", {"uniform", "normal", "lognormal", "truncnormal"});
    const Range positive{.min = 0.0, .min_exclusive = true};
    if (kind == "uniform") {
        spec.only({"dist", "low", "high"});
        dist.low = spec.number("low");
        dist.high = spec.number("high");
    } else if (kind == "lognormal") {
        spec.only({"dist", "mu", "sigma"});
        dist.kind = Distribution::Kind::lognormal;
        dist.mean = spec.number("mu");
        dist.sd = spec.number("sigma", positive);
    } else {
        const bool truncated = kind == "truncnormal";
        if (truncated) spec.only({"dist", "mean", "sd", "low", "high"});
        else spec.only({"dist", "mean", "sd"});
        dist.kind = truncated ? Distribution::Kind::truncnormal : Distribution::Kind::normal;
        dist.mean = spec.number("mean");
        dist.sd = spec.number("sd", positive);
        if (truncated) {
            dist.low = spec.number("low");
            dist.high = spec.number("high");
        }
    }
    if (dist.bounded() && !(dist.low < dist.high)) spec.fail("high", "expected high > low (" + format_number(dist.low) + ")");
    return dist;
}

}  // namespace sweep
