#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/analytic/indices.hpp"
#include "models/analytic/plugin.hpp"
#include "sweep/error.hpp"

namespace {

using namespace sweep::models;
constexpr double pi = std::numbers::pi;

double run_y(const sweep::Model& model, const sweep::json& input) {
    const auto result = model.run(input, {});
    EXPECT_TRUE(result.ok()) << result.message;
    return result.scalars.at(0).value;
}

TEST(Ishigami, ValuesAtHandComputedPoints) {
    const auto model = make_ishigami_model();
    // sin(pi/2) + 7 sin^2(pi/2) + 0.1 * 2^4 * sin(pi/2) = 1 + 7 + 1.6
    EXPECT_NEAR(run_y(*model, {{"x1", pi / 2}, {"x2", pi / 2}, {"x3", 2.0}}), 9.6, 1e-12);
    EXPECT_NEAR(run_y(*model, {{"x1", 0.0}, {"x2", 0.0}, {"x3", 3.0}}), 0.0, 1e-12);
    EXPECT_NEAR(run_y(*model, {{"x1", -pi / 2}, {"x2", pi / 2}, {"x3", 1.0}, {"a", 2.0}, {"b", 0.5}}), -1.0 + 2.0 - 0.5, 1e-12);
}

TEST(Ishigami, IndicesMatchThePublishedFigures) {
    // Saltelli et al. (2008), Global Sensitivity Analysis: The Primer, section 4.9 (a = 7, b = 0.1).
    const auto s = analytic::ishigami_indices(7.0, 0.1);
    EXPECT_NEAR(s.first[0], 0.3139, 5e-5);
    EXPECT_NEAR(s.first[1], 0.4424, 5e-5);
    EXPECT_EQ(s.first[2], 0.0);
    EXPECT_NEAR(s.total[0], 0.5576, 5e-5);
    EXPECT_NEAR(s.total[1], 0.4424, 5e-5);
    EXPECT_NEAR(s.total[2], 0.2437, 5e-5);
    EXPECT_NEAR(s.variance, 13.8446, 5e-4);
}

TEST(SobolG, ValuesAtHandComputedPoints) {
    const auto model = make_sobol_g_model();
    // Default a = (0, 1, 4.5, 9, 99, 99); x = 0.5 everywhere makes every factor a/(1+a): 0 for a_1 = 0.
    EXPECT_EQ(run_y(*model, sweep::json::object()), 0.0);
    // x1 = 1: |4 - 2| + 0 = 2 over 1; the others at x = 0 give (2 + a)/(1 + a).
    const sweep::json in = {{"a", {0.0, 1.0}}, {"x1", 1.0}, {"x2", 0.0}};
    EXPECT_NEAR(run_y(*model, in), 2.0 * 3.0 / 2.0, 1e-12);
}

TEST(SobolG, RefusesAnInputBeyondTheCoefficients) {
    const auto model = make_sobol_g_model();
    try {
        model->check({{"a", {0.0, 1.0}}, {"x3", 0.2}});
        FAIL() << "x3 accepted with two coefficients";
    } catch (const sweep::InputError& e) {
        EXPECT_EQ(e.pointer(), "/x3");
        EXPECT_EQ(e.message(), "the function has 2 inputs (one per coefficient in a)");
    }
}

TEST(SobolG, IndicesFollowTheClosedForm) {
    const auto s = analytic::sobol_g_indices({0.0, 1.0, 4.5, 9.0, 99.0, 99.0});
    // V_i = 1/(3 (1 + a_i)^2): 1/3, 1/12, 1/90.75, 1/300, 1/30000, 1/30000.
    const double v[] = {1.0 / 3, 1.0 / 12, 1.0 / 90.75, 1.0 / 300, 1.0 / 30000, 1.0 / 30000};
    double product = 1.0;
    for (double vi : v) product *= 1.0 + vi;
    for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(s.first[i], v[i] / (product - 1.0), 1e-15);
        EXPECT_NEAR(s.total[i], v[i] * product / (1.0 + v[i]) / (product - 1.0), 1e-15);
    }
    EXPECT_NEAR(s.first[0], 0.71634, 5e-6);  // V_1 / V by hand: (1/3) / 0.4653267
    EXPECT_NEAR(s.total[0], 0.78726, 5e-6);
}

}  // namespace
