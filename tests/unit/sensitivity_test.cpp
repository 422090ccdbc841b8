// The Sobol' and Morris estimators on the designs sweep lays out, against the closed-form indices
// of the Ishigami and G functions (the functions are written out here: the engine's tests link no
// model).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "sweep/design.hpp"
#include "sweep/sampling.hpp"
#include "sweep/sensitivity.hpp"

namespace {

using namespace sweep;
constexpr double pi = std::numbers::pi;

double ishigami(const std::vector<double>& x) {
    return std::sin(x[0]) + 7.0 * std::pow(std::sin(x[1]), 2) + 0.1 * std::pow(x[2], 4) * std::sin(x[0]);
}

const std::vector<double> g_a = {0.0, 1.0, 4.5, 9.0, 99.0, 99.0};
double sobol_g(const std::vector<double>& x) {
    double y = 1.0;
    for (std::size_t i = 0; i < g_a.size(); ++i) y *= (std::abs(4.0 * x[i] - 2.0) + g_a[i]) / (1.0 + g_a[i]);
    return y;
}

struct GIndices {
    std::vector<double> first, total;
};
GIndices g_indices() {
    std::vector<double> v;
    double product = 1.0;
    for (double a : g_a) v.push_back(1.0 / (3.0 * (1.0 + a) * (1.0 + a))), product *= 1.0 + v.back();
    GIndices out;
    for (double vi : v) out.first.push_back(vi / (product - 1.0)), out.total.push_back(vi * product / (1.0 + vi) / (product - 1.0));
    return out;
}

// Runs a design through `f` with inputs mapped from the unit cube onto [lo, hi].
template <class F, class Add>
void evaluate(const DesignSettings& s, std::size_t d, double lo, double hi, F&& f, Add&& add) {
    AxisDesign design;
    design.params.assign(d, "x");
    const auto unit = design_unit_values(s, design);
    const std::size_t per_block = design.runs_per_block();
    std::vector<double> x(d), y(per_block);
    for (std::size_t j = 0; j < s.blocks; ++j) {
        for (std::size_t p = 0; p < per_block; ++p) {
            for (std::size_t i = 0; i < d; ++i) x[i] = lo + unit[i][j * per_block + p] * (hi - lo);
            y[p] = f(x);
        }
        add(design, j, y);
    }
}

SobolIndices sobol_of(std::size_t n, std::size_t d, double lo, double hi, double (*f)(const std::vector<double>&), bool second,
                      std::size_t replicates) {
    SobolEstimator est(d, second, {replicates, 42, 0.95});
    DesignSettings s{.method = AxisDesign::Method::saltelli, .blocks = n, .second_order = second};
    evaluate(s, d, lo, hi, f, [&](const AxisDesign&, std::size_t j, const std::vector<double>& y) { est.add(y.data(), j); });
    return est.result();
}

TEST(Sobol, IshigamiAtTwoToTheThirteen) {
    const auto s = sobol_of(8192, 3, -pi, pi, ishigami, false, 300);
    const double first[] = {0.3139, 0.4424, 0.0}, total[] = {0.5576, 0.4424, 0.2437};
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(s.first[i].estimate, first[i], 0.02) << i;
        EXPECT_NEAR(s.total[i].estimate, total[i], 0.02) << i;
        EXPECT_LE(s.first[i].low, first[i]) << i;
        EXPECT_GE(s.first[i].high, first[i]) << i;
        EXPECT_LE(s.total[i].low, total[i]) << i;
        EXPECT_GE(s.total[i].high, total[i]) << i;
        EXPECT_LT(s.first[i].high - s.first[i].low, 0.2) << i;  // an interval that says something
    }
    EXPECT_NEAR(s.mean, 3.5, 0.05);  // E y = a / 2
    EXPECT_NEAR(s.variance, 13.8446, 0.3);
    EXPECT_EQ(s.blocks, 8192u);
}

TEST(Sobol, IshigamiSecondOrderFindsTheX1X3Interaction) {
    const auto s = sobol_of(8192, 3, -pi, pi, ishigami, true, 0);
    EXPECT_NEAR(s.second[0][2].estimate, 0.2437, 0.03);  // V13 / V
    EXPECT_NEAR(s.second[0][1].estimate, 0.0, 0.03);
    EXPECT_NEAR(s.second[1][2].estimate, 0.0, 0.03);
    EXPECT_NEAR(s.first[0].estimate, 0.3139, 0.02);  // the BA rows leave S1 as it was
}

TEST(Sobol, GFunctionAgainstItsClosedForm) {
    const auto s = sobol_of(8192, 6, 0.0, 1.0, sobol_g, false, 200);
    const auto exact = g_indices();
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_NEAR(s.first[i].estimate, exact.first[i], 0.02) << i;
        EXPECT_NEAR(s.total[i].estimate, exact.total[i], 0.02) << i;
        EXPECT_LE(s.total[i].low, exact.total[i] + 1e-3) << i;
        EXPECT_GE(s.total[i].high, exact.total[i] - 1e-3) << i;
    }
}

TEST(Sobol, EstimatesDoNotDependOnTheOutputsOffset) {
    // Centring makes S1 shift-invariant; the uncentred Saltelli (2010) form is not (E f(B) (f(AB) - f(A)) grows with the mean).
    const auto base = sobol_of(1024, 3, -pi, pi, ishigami, false, 0);
    const auto shifted = sobol_of(
        1024, 3, -pi, pi, [](const std::vector<double>& x) { return ishigami(x) + 1e6; }, false, 0);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(base.first[i].estimate, shifted.first[i].estimate, 1e-6) << i;
}

TEST(Morris, MuStarRanksTheGFunctionsInputsInTheAnalyticOrder) {
    MorrisEstimator est(6, 4.0 / 6.0, {200, 7, 0.95});
    DesignSettings s{.method = AxisDesign::Method::morris, .blocks = 200, .seed = 3, .levels = 4};
    std::vector<std::size_t> moved(6);
    std::vector<int> direction(6);
    evaluate(s, 6, 0.0, 1.0, sobol_g, [&](const AxisDesign&, std::size_t r, const std::vector<double>& y) {
        const auto steps = morris_steps(s, 6, r);
        for (std::size_t k = 0; k < 6; ++k) moved[k] = steps[k].input, direction[k] = steps[k].direction;
        est.add(y.data(), moved.data(), direction.data(), r);
    });
    const auto m = est.result();
    // a = (0, 1, 4.5, 9, 99, 99): importance falls with a; x5 and x6 tie (same a).
    for (std::size_t i = 0; i + 2 < 6; ++i) EXPECT_GT(m.mu_star[i].estimate, m.mu_star[i + 1].estimate) << i;
    EXPECT_GT(m.mu_star[3].estimate, std::max(m.mu_star[4].estimate, m.mu_star[5].estimate));
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_GE(m.mu_star[i].estimate, std::abs(m.mu[i].estimate) - 1e-12) << i;
        EXPECT_LE(m.mu_star[i].low, m.mu_star[i].estimate);
        EXPECT_GE(m.mu_star[i].high, m.mu_star[i].estimate);
        EXPECT_GT(m.sigma[i], 0.0);
    }
    EXPECT_EQ(m.trajectories, 200u);
}

TEST(Morris, ALinearFunctionHasItsSlopesAsEffects) {
    // f = 3 x1 - 2 x2 on [0, 1]^2: every elementary effect is exact, sigma is 0.
    MorrisEstimator est(2, 6.0 / 10.0, {});
    DesignSettings s{.method = AxisDesign::Method::morris, .blocks = 20, .seed = 1, .levels = 6};
    evaluate(
        s, 2, 0.0, 1.0, [](const std::vector<double>& x) { return 3.0 * x[0] - 2.0 * x[1]; },
        [&](const AxisDesign&, std::size_t r, const std::vector<double>& y) {
            const auto steps = morris_steps(s, 2, r);
            const std::size_t moved[] = {steps[0].input, steps[1].input};
            const int direction[] = {steps[0].direction, steps[1].direction};
            est.add(y.data(), moved, direction, r);
        });
    const auto m = est.result();
    EXPECT_NEAR(m.mu[0].estimate, 3.0, 1e-12);
    EXPECT_NEAR(m.mu[1].estimate, -2.0, 1e-12);
    EXPECT_NEAR(m.mu_star[1].estimate, 2.0, 1e-12);
    EXPECT_NEAR(m.sigma[0], 0.0, 1e-12);
}

TEST(Design, SaltelliRowsShareTheirColumnsAsTheMatricesSay) {
    AxisDesign design;
    design.params = {"p", "q", "r"};
    const auto u = design_unit_values({.method = AxisDesign::Method::saltelli, .blocks = 4, .second_order = true}, design);
    ASSERT_EQ(design.runs_per_block(), 8u);
    for (std::size_t j = 0; j < 4; ++j) {
        const std::size_t a = j * 8, b = j * 8 + 7;
        EXPECT_EQ(design.matrix(a), "A");
        EXPECT_EQ(design.matrix(b), "B");
        for (std::size_t i = 0; i < 3; ++i) {
            EXPECT_EQ(design.matrix(a + 1 + i), "AB_" + std::to_string(i + 1));
            EXPECT_EQ(design.matrix(a + 4 + i), "BA_" + std::to_string(i + 1));
            for (std::size_t d = 0; d < 3; ++d) {
                EXPECT_EQ(u[d][a + 1 + i], d == i ? u[d][b] : u[d][a]);  // AB_i: A with column i from B
                EXPECT_EQ(u[d][a + 4 + i], d == i ? u[d][a] : u[d][b]);  // BA_i: B with column i from A
            }
        }
        // Point 1 of the plain sequence is 0.5 in every dimension: block 0 has A = B (and adds
        // nothing to the numerators); every later block's A and B differ somewhere.
        bool differ = false;
        for (std::size_t d = 0; d < 3; ++d) differ = differ || u[d][a] != u[d][b];
        EXPECT_EQ(differ, j > 0) << j;
        EXPECT_EQ(design.block(a + 5), j);
    }
    // A and B are points 1.. of the Sobol' sequence in dimensions 0-2 and 3-5
    EXPECT_EQ(u[0][0], 0.5);
    EXPECT_EQ(u[0][8], 0.75);
}

TEST(Design, MorrisTrajectoriesStayOnTheGridAndMoveEachInputOnce) {
    AxisDesign design;
    design.params = {"p", "q", "r", "s"};
    const DesignSettings s{.method = AxisDesign::Method::morris, .blocks = 50, .seed = 9, .levels = 6};
    const auto u = design_unit_values(s, design);
    const double delta = design.delta();  // 6 / 10
    for (std::size_t r = 0; r < 50; ++r) {
        std::vector<int> moves(4, 0);
        for (std::size_t p = 1; p <= 4; ++p) {
            const std::size_t k = r * 5 + p;
            std::size_t changed = 0;
            for (std::size_t d = 0; d < 4; ++d) {
                const double level = u[d][k] * 5.0;
                EXPECT_NEAR(level, std::round(level), 1e-12);
                if (u[d][k] != u[d][k - 1]) {
                    ++changed, ++moves[d];
                    EXPECT_NEAR(std::abs(u[d][k] - u[d][k - 1]), delta, 1e-12);
                    EXPECT_EQ(design.matrix(k), "move_" + std::to_string(d + 1));
                }
            }
            EXPECT_EQ(changed, 1u);
        }
        EXPECT_EQ(moves, std::vector<int>(4, 1));
    }
}

TEST(Bootstrap, PoissonWeightsHaveMeanAndVarianceOne) {
    double sum = 0.0, sum2 = 0.0;
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
        const double w = poisson_weight(5, 1 + k % 7, static_cast<std::uint64_t>(k));
        sum += w, sum2 += w * w;
    }
    EXPECT_NEAR(sum / n, 1.0, 0.01);
    EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0, 0.02);
}

}  // namespace

namespace {

TEST(Sobol, DimensionsPastTheTenthMatchAnIndependentTable) {
    // Points 3, 100, 517, 1000 and 1023 of the unscrambled sequence as scipy.stats.qmc.Sobol
    // (its own copy of Joe & Kuo's new-joe-kuo-6.21201) gives them: dimensions 11-32 were added
    // for the saltelli design's 2D dimensions.
    const std::uint64_t n[] = {3, 100, 517, 1000, 1023};
    const std::vector<std::pair<std::size_t, std::vector<double>>> expected = {
        {10, {0.25, 0.4609375, 0.6025390625, 0.0849609375, 0.6787109375}},
        {15, {0.75, 0.4921875, 0.7001953125, 0.3701171875, 0.4638671875}},
        {20, {0.75, 0.7578125, 0.8291015625, 0.5224609375, 0.8662109375}},
        {25, {0.25, 0.0078125, 0.0107421875, 0.9072265625, 0.3759765625}},
        {31, {0.75, 0.4140625, 0.0458984375, 0.1455078125, 0.6142578125}},
    };
    for (const auto& [dimension, values] : expected) {
        for (std::size_t k = 0; k < values.size(); ++k) EXPECT_EQ(sweep::sobol_point(n[k], dimension), values[k]) << dimension << " " << n[k];
    }
}

}  // namespace
