// Honest solver outcomes: a MOVEB or FORCES solve that ends above its tolerance flags the run, a
// crossing that stops advancing fails after a bounded number of positions, with its reason.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_outputs.hpp"

#include "models/obstacle/crossing.hpp"
#include "models/obstacle/plugin.hpp"
#include "models/obstacle/progress.hpp"
#include "test_support.hpp"

namespace so = sweep::models::obstacle;

namespace {

const auto model = sweep::models::make_obstacle_model();

const std::vector<double> heights = {3.15, 15.75, 33.46};
const std::vector<double> angles = {112, 142, 154, 164, 196, 206, 218, 248};
const std::vector<double> widths = {5.88, 29.88, 141.6};

double output(const sweep::RunResult& r, const std::string& name) {
    return sweep::testing::required_scalar(*model, r, name);
}

nlohmann::json input(const nlohmann::json& vehicle, double h, double a, double w, const char* tolerance) {
    nlohmann::json in = obstacle_test::run_input(vehicle, h, a, w);
    in["options"] = {{"tolerance", tolerance}};
    return in;
}

// A completed run that is not flagged has every MOVEB and FORCES solve within its tolerance.
void expect_clean_means_converged(const nlohmann::json& in, const char* tolerance) {
    const sweep::RunResult r = model->run(in, {});
    const std::string what = in["obstacle"].dump() + " " + tolerance;
    if (!r.ok() || r.flagged()) {
        EXPECT_FALSE(r.message.empty()) << what;
        return;
    }
    const bool tight = std::string(tolerance) == "tight";
    EXPECT_LE(output(r, "max_moveb_ssq_in2"), tight ? 1e-14 : 0.1 * output(r, "step_in")) << what;
    EXPECT_LE(output(r, "max_forces_ssq"), tight ? 1e-8 : 1.0) << what;
}

so::CrossingResult raised_cg_m151(double cg_height_in, double h, double a, double w) {
    nlohmann::json vehicle = obstacle_test::vehicle_json("m151");
    vehicle["cg_height_in"] = cg_height_in;
    const so::RunInput in = so::parse_input(input(vehicle, h, a, w, "tight"));
    return so::cross(so::preprocess(in.vehicle), in.terrain, in.obstacle, 0.0, in.options);
}

}  // namespace

TEST(SolverOutcomes, NoCleanRunOfTheTablesEndsAboveItsTolerance) {
    for (const char* vehicle : {"m151", "m60a1"}) {
        const nlohmann::json v = obstacle_test::vehicle_json(vehicle);
        for (const char* tolerance : {"legacy", "tight"})
            for (double w : widths)
                for (double a : angles)
                    for (double h : heights) expect_clean_means_converged(input(v, h, a, w, tolerance), tolerance);
    }
}

// The dense sweeps that found the silent residuals: 1-40 in, the 68 and 38 deg faces.
TEST(SolverOutcomes, NoCleanRunOfADenseHeightSweepEndsAboveItsTolerance) {
    for (const char* vehicle : {"m151", "m60a1"}) {
        const nlohmann::json v = obstacle_test::vehicle_json(vehicle);
        for (const char* tolerance : {"legacy", "tight"})
            for (double a : {112.0, 142.0, 218.0, 248.0})
                for (double w : {5.88, 141.6})
                    for (int h = 1; h <= 40; ++h) expect_clean_means_converged(input(v, h, a, w, tolerance), tolerance);
    }
}

// M151, 40 in x 248 deg x 5.88 in ditch, legacy: MOVEB ends at 8.99 in^2 against ACC = 0.1 STEP =
// 0.80 in^2; the listing printed the row. The numbers stay; the run is flagged with where and how far.
TEST(SolverOutcomes, AMovebResidualAboveAccFlagsTheRunAndKeepsTheNumbers) {
    const sweep::RunResult r = model->run(input(obstacle_test::vehicle_json("m151"), 40, 248, 5.88, "legacy"), {});
    ASSERT_TRUE(r.flagged());
    EXPECT_EQ(r.flag_code, "moveb_residual");
    EXPECT_EQ(output(r, "flag"), 0.0);  // the listing's row flag: a normal row
    const double ssq = output(r, "max_moveb_ssq_in2");
    EXPECT_GT(ssq, 0.1 * output(r, "step_in"));
    EXPECT_LT(ssq, 100.0);
    EXPECT_NE(r.message.find("MOVEB ended above its tolerance at "), std::string::npos) << r.message;
    char worst[160];
    std::snprintf(worst, sizeof worst, "worst sum ELEV^2 = %.4g in^2 > ACC = %.4g in^2 at position ", ssq,
                  0.1 * output(r, "step_in"));
    EXPECT_NE(r.message.find(worst), std::string::npos) << r.message;
}

// The M151 with its CG raised to 45 and 60 in, tight: MOVEB meets |dCG| = STEP by stepping back and
// forth on some rows. Those now fail within one progress window of the stall (they ran to the
// 200 000-position cap, 2-4 s each); the others complete or are flagged.
TEST(SolverOutcomes, StalledCrossingsOfARaisedCgFailWithinAWindow) {
    int stalled = 0;
    for (double cg : {45.0, 60.0})
        for (double w : widths)
            for (double a : angles)
                for (double h : heights) {
                    const so::CrossingResult r = raised_cg_m151(cg, h, a, w);
                    EXPECT_NE(r.failure, so::CrossingResult::Failure::too_many_positions) << cg << " " << h << " " << a << " " << w;
                    if (r.failure != so::CrossingResult::Failure::stalled) continue;
                    ++stalled;
                    // the stalls start within the first 100 positions: caught one window later
                    EXPECT_LE(r.positions, 100 + int(so::ProgressWatch::window)) << r.message;
                    EXPECT_EQ(r.message.rfind("no progress at x = ", 0), 0u) << r.message;
                    EXPECT_NE(r.message.find("options.tolerance \"legacy\""), std::string::npos) << r.message;
                }
    EXPECT_EQ(stalled, 5);
}

TEST(SolverOutcomes, AStalledRunIsNotConvergedWithItsReason) {
    nlohmann::json vehicle = obstacle_test::vehicle_json("m151");
    vehicle["cg_height_in"] = 45.0;
    const sweep::RunResult r = model->run(input(vehicle, 33.46, 248, 29.88, "tight"), {});
    EXPECT_EQ(r.outcome, sweep::Outcome::not_converged);
    EXPECT_EQ(r.message.rfind("no progress at x = ", 0), 0u) << r.message;
}

// M60A1, tight, 33.46 in x 248 deg x 141.6 in: the abort follows a spridler substitution whose CG
// jump |dCG| = STEP cannot follow; the message says so and names the remedy.
TEST(SolverOutcomes, TheTightSpridlerAbortNamesItsCause) {
    const sweep::RunResult r = model->run(input(obstacle_test::vehicle_json("m60a1"), 33.46, 248, 141.6, "tight"), {});
    ASSERT_TRUE(r.flagged());
    EXPECT_EQ(r.flag_code, "moveb_aborted");
    EXPECT_NE(r.message.find("(after a spridler substitution: the tight step |dCG| = STEP cannot follow the CG jump "
                             "the spridler needs; options.tolerance \"legacy\" lets the CG jump)"),
              std::string::npos)
        << r.message;
}
