// The inputs' distributions of sample and design axes: the normal quantile against published
// values and against its own cdf, the truncated normal in both tails, and what a study file gets.
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "sweep/distribution.hpp"
#include "sweep/error.hpp"
#include "sweep/study.hpp"

namespace {

using sweep::Distribution;

// |a - b| within `ulps` units in the last place of b
::testing::AssertionResult within_ulps(double a, double b, double ulps) {
    const double ulp = std::nextafter(std::fabs(b), INFINITY) - std::fabs(b);
    if (std::fabs(a - b) <= ulps * ulp) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << a << " vs " << b << ": " << std::fabs(a - b) / ulp << " ulps";
}

std::string error(const std::string& axes) {
    try {
        sweep::parse_study(R"({"model": "oscillator", "axes": )" + axes + "}", "/tmp/s.json");
    } catch (const sweep::FileInputError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

// Quantiles of these doubles to 17 digits (mpmath at 60 digits: sqrt(2) erfinv(2p - 1)): within 8
// ulps, the precision one Halley step on erfc gives (erfc itself is good to about 1 ulp).
TEST(Distribution, NormalQuantileAgainstPublishedValues) {
    EXPECT_EQ(sweep::normal_quantile(0.5), 0.0);
    EXPECT_TRUE(within_ulps(sweep::normal_quantile(0.975), 1.9599639845400538, 8));
    EXPECT_TRUE(within_ulps(sweep::normal_quantile(0.9), 1.2815515655446006, 8));
    EXPECT_TRUE(within_ulps(sweep::normal_quantile(0.001), -3.0902323061678136, 8));
    EXPECT_TRUE(within_ulps(sweep::normal_quantile(1e-10), -6.361340902404057, 8));
    EXPECT_TRUE(within_ulps(sweep::normal_quantile(0.02425), -1.972961051311885, 8));  // the region boundary
    EXPECT_EQ(sweep::normal_quantile(0.0), -INFINITY);
    EXPECT_EQ(sweep::normal_quantile(1.0), INFINITY);
}

// quantile(cdf(x)) = x over [-8, 1]: Acklam's approximation alone (1e-9) would fail it.
TEST(Distribution, NormalQuantileInvertsTheCdf) {
    // up to x = 1: above it p = cdf(x) rounds to fewer digits than x needs (the upper tail is checked
    // by symmetry below, at p whose 1 - p is exact)
    for (double x = -8.0; x <= 1.0; x += 0.0625) {
        EXPECT_NEAR(sweep::normal_quantile(sweep::normal_cdf(x)), x, 1e-14 * std::max(1.0, std::fabs(x))) << "x = " << x;
    }
    // symmetry, at p whose 1 - p is exact (binary fractions), in the centre and in both tails
    for (double p : {0.25, 0.125, 0x1p-6, 0x1p-10, 0x1p-20}) {
        EXPECT_TRUE(within_ulps(-sweep::normal_quantile(1.0 - p), sweep::normal_quantile(p), 8)) << "p = " << p;
    }
}

TEST(Distribution, QuantilesOfEachKind) {
    const Distribution uniform{.low = 2.0, .high = 4.0};
    EXPECT_EQ(uniform.quantile(0.25), 2.0 + 0.25 * 2.0);
    EXPECT_EQ(uniform.quantile(1.0), 4.0);
    const Distribution normal{.kind = Distribution::Kind::normal, .mean = 10.0, .sd = 2.0};
    EXPECT_EQ(normal.quantile(0.5), 10.0);
    EXPECT_TRUE(within_ulps(normal.quantile(0.975), 10.0 + 2.0 * 1.9599639845400538, 8));
    EXPECT_TRUE(std::isfinite(normal.quantile(0.0)));  // 2^-33: about 6.3 sd below
    EXPECT_NEAR(normal.quantile(0.0), 10.0 - 2.0 * 6.3, 0.1);
    const Distribution lognormal{.kind = Distribution::Kind::lognormal, .mean = std::log(3.0), .sd = 0.5};
    EXPECT_TRUE(within_ulps(lognormal.quantile(0.5), 3.0, 2));
    // truncated to [5, 6] sd, far in the upper tail: the median splits the tail mass in two
    const Distribution far{.kind = Distribution::Kind::truncnormal, .low = 5.0, .high = 6.0, .mean = 0.0, .sd = 1.0};
    const double median = far.quantile(0.5);
    const auto upper = [](double x) { return 0.5 * std::erfc(x / std::sqrt(2.0)); };
    EXPECT_NEAR((upper(5.0) - upper(median)) / (upper(5.0) - upper(6.0)), 0.5, 1e-12);
    EXPECT_EQ(far.quantile(0.0), 5.0);
    EXPECT_EQ(far.quantile(1.0), 6.0);
    const Distribution around{.kind = Distribution::Kind::truncnormal, .low = -1.0, .high = 1.0, .mean = 0.0, .sd = 1.0};
    EXPECT_NEAR(around.quantile(0.5), 0.0, 1e-15);
    EXPECT_NEAR(around.quantile(0.2), -around.quantile(0.8), 1e-15);
}

// A Saltelli design of normal inputs: its A matrix has the distribution's moments (Sobol' points:
// the error of a mean falls like 1/N, 2^12 points give it to ~1e-3 sd; 0.01 sd is a tenfold margin).
TEST(Distribution, DesignsLayOutTheDistribution) {
    const auto s = sweep::parse_study(R"({"model": "oscillator", "axes": [{"saltelli": {"n": 4096, "seed": 1, "params": {
        "a": {"dist": "normal", "mean": 5, "sd": 2}, "b": {"dist": "truncnormal", "mean": 0, "sd": 1, "low": 0, "high": 3},
        "c": {"dist": "lognormal", "mu": 0, "sigma": 0.25}, "d": [1, 2]}}}]})",
                                      "/tmp/s.json");
    const auto& axis = s.axes.at(0);
    const std::size_t per_block = axis.design->runs_per_block();
    double sum = 0, squares = 0, b_min = 10, b_max = -10, c_log_sum = 0;
    for (std::size_t j = 0; j < 4096; ++j) {
        const double a = axis.params[0].values[j * per_block].get<double>();
        sum += a;
        squares += (a - 5.0) * (a - 5.0);
        const double b = axis.params[1].values[j * per_block].get<double>();
        b_min = std::min(b_min, b);
        b_max = std::max(b_max, b);
        c_log_sum += std::log(axis.params[2].values[j * per_block].get<double>());
    }
    EXPECT_NEAR(sum / 4096, 5.0, 0.02);
    EXPECT_NEAR(std::sqrt(squares / 4096), 2.0, 0.02);
    EXPECT_GE(b_min, 0.0);
    EXPECT_LE(b_max, 3.0);
    EXPECT_NEAR(c_log_sum / 4096, 0.0, 0.0025);
}

TEST(Distribution, MessagesNameTheSetting) {
    EXPECT_EQ(error(R"([{"saltelli": {"n": 8, "params": {"a": {"dist": "gauss", "mean": 0, "sd": 1}}}}])"),
              "/tmp/s.json: /axes/0/saltelli/params/a/dist: unknown value \"gauss\" (expected one of \"uniform\", \"normal\", \"lognormal\", \"truncnormal\")");
    EXPECT_EQ(error(R"([{"saltelli": {"n": 8, "params": {"a": {"dist": "normal", "mean": 0, "sd": 0}}}}])"),
              "/tmp/s.json: /axes/0/saltelli/params/a/sd: value 0 out of range (expected a number > 0)");
    EXPECT_EQ(error(R"([{"sample": {"method": "lhs", "n": 8, "params": {"a": {"dist": "truncnormal", "mean": 0, "sd": 1, "low": 2, "high": 1}}}}])"),
              "/tmp/s.json: /axes/0/sample/params/a/high: expected high > low (2)");
    EXPECT_EQ(error(R"([{"morris": {"trajectories": 4, "params": {"a": {"dist": "normal", "mean": 0, "sd": 1}, "b": [0, 1]}}}])"),
              "/tmp/s.json: /axes/0/morris/params/a: a morris design's levels include both ends of the unit interval, where "
              "normal(mean 0, sd 1) has no value (expected [low, high], uniform or truncnormal)");
    EXPECT_EQ(error(R"([{"morris": {"trajectories": 4, "params": {"a": {"dist": "truncnormal", "mean": 0, "sd": 1, "low": -2, "high": 2}, "b": [0, 1]}}}])"),
              "no error");
}
