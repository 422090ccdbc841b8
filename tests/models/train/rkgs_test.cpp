// RKGS on ODEs with closed forms, its call count, the halving logic and error 11.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "models/train/rkgs.hpp"

namespace {

using sweep::models::train::rkgs;
using sweep::models::train::RkgsStatus;

// y0' = y1, y1' = -w^2 y0: the linear oscillator, y0 = cos(w t).
struct Oscillator {
    double w = 2.0 * 3.14159265358979323846;
    std::vector<double> times;
    std::vector<double> values;
    void fct(double, std::vector<double>& y, std::vector<double>& d) {
        d[0] = y[1];
        d[1] = -w * w * y[0];
    }
    bool outp(double x, const std::vector<double>& y, const std::vector<double>&, int) {
        times.push_back(x);
        values.push_back(y[0]);
        return false;
    }
    void midpoint(double) {}
    void accepted(double) {}
    bool poll() { return false; }
};

TEST(TrainRkgs, LinearOscillatorMatchesItsClosedForm) {
    Oscillator o;
    std::vector<double> y = {1.0, 0.0};
    std::vector<double> dery = {0.5, 0.5};
    const double prmt[4] = {0.0, 1.0, 0.005, 1e-3};
    const auto r = rkgs(prmt, y, dery, o);
    ASSERT_EQ(r.status, RkgsStatus::ok);
    EXPECT_NEAR(r.x, 1.0, 1e-12);
    // RK4 with h = 0.005, w h = 0.0314: global error ~ (w h)^4 w t / 120 ~ 5e-8; the Gill constants
    // are the listing's 7-digit literals (.2928932, 1.707107), which add an O(1e-7) local error.
    EXPECT_NEAR(y[0], 1.0, 2e-6);
    EXPECT_NEAR(y[1], 0.0, 2e-5);
    for (std::size_t k = 0; k < o.times.size(); ++k) {
        EXPECT_NEAR(o.values[k], std::cos(o.w * o.times[k]), 2e-6) << "t = " << o.times[k];
    }
}

struct Decay {
    void fct(double, std::vector<double>& y, std::vector<double>& d) { d[0] = -y[0]; }
    bool outp(double, const std::vector<double>&, const std::vector<double>&, int) { return false; }
    void midpoint(double) {}
    void accepted(double) {}
    bool poll() { return false; }
};

TEST(TrainRkgs, ElevenDerivativeCallsPerDoubleStep) {
    // Per accepted double step: 3 stages of the whole step, 3 + 3 of the halves, 1 at the midpoint,
    // 1 at the end; plus the initial call. 10 double steps of 0.1 (h = 0.05).
    Decay d;
    std::vector<double> y = {1.0};
    std::vector<double> dery = {1.0};
    const double prmt[4] = {0.0, 1.0, 0.05, 1.0};
    const auto r = rkgs(prmt, y, dery, d);
    ASSERT_EQ(r.status, RkgsStatus::ok);
    EXPECT_EQ(r.stats.accepted_steps, 10);
    EXPECT_EQ(r.stats.derivative_calls, 1 + 11 * 10);
    EXPECT_EQ(r.stats.error_halvings, 0);
    // h = 0.05 (the halves): RK4 error of exp(-1) ~ h^4/120 * t ~ 5e-8, plus 7-digit Gill constants.
    EXPECT_NEAR(y[0], std::exp(-1.0), 1e-6);
}

TEST(TrainRkgs, HalvesUntilTheErrorBoundHolds) {
    Oscillator o;
    o.w = 40.0;
    std::vector<double> y = {1.0, 0.0};
    std::vector<double> dery = {0.5, 0.5};
    const double prmt[4] = {0.0, 0.5, 0.05, 1e-7};  // w h = 2: far too coarse for this bound
    const auto r = rkgs(prmt, y, dery, o);
    ASSERT_EQ(r.status, RkgsStatus::ok);
    EXPECT_GT(r.stats.error_halvings, 0);
    EXPECT_GT(r.stats.max_ihlf, 2);
    EXPECT_NEAR(y[0], std::cos(40.0 * 0.5), 1e-4);
}

TEST(TrainRkgs, ErrorElevenAfterTenHalvings) {
    Oscillator o;
    std::vector<double> y = {1.0, 0.0};
    std::vector<double> dery = {0.5, 0.5};
    const double prmt[4] = {0.0, 1.0, 0.01, 1e-300};  // unattainable bound
    const auto r = rkgs(prmt, y, dery, o);
    EXPECT_EQ(r.status, RkgsStatus::step_underflow);
    EXPECT_EQ(r.stats.max_ihlf, 10);
    EXPECT_NEAR(r.h, 0.01 / 1024.0, 1e-15);
}

TEST(TrainRkgs, ZeroIntervalAndWrongSignAreErrorsTwelveAndThirteen) {
    Decay d;
    std::vector<double> y = {1.0};
    std::vector<double> dery = {1.0};
    const double zero[4] = {0.0, 1.0, 0.0, 1.0};
    EXPECT_EQ(rkgs(zero, y, dery, d).status, RkgsStatus::zero_step);
    const double backwards[4] = {0.0, -1.0, 0.1, 1.0};
    EXPECT_EQ(rkgs(backwards, y, dery, d).status, RkgsStatus::wrong_sign);
}

}  // namespace
