// The obstacle model through the sweep::Model interface: declarations, outputs, flagged rows,
// histories, timeouts.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "run_outputs.hpp"

#include "models/obstacle/plugin.hpp"
#include "test_support.hpp"

namespace {

const auto model = sweep::models::make_obstacle_model();

double output(const sweep::RunResult& r, const std::string& name) {
    return sweep::testing::required_scalar(*model, r, name);
}

sweep::RunResult run(const std::string& vehicle, double h, double a, double w, nlohmann::json extra = {},
                     sweep::RunContext context = {}) {
    nlohmann::json in = obstacle_test::run_input(obstacle_test::vehicle_json(vehicle), h, a, w);
    if (!extra.is_null()) in.merge_patch(extra);
    return model->run(in, context);
}

}  // namespace

TEST(ObstacleModel, DeclaresTheColumnsTheTableToolsNeed) {
    EXPECT_EQ(model->name(), "obstacle");
    std::map<std::string, std::string> grid;
    for (const auto& o : model->outputs()) {
        EXPECT_FALSE(o.unit.empty()) << o.name;
        EXPECT_FALSE(o.description.empty()) << o.name;
        grid[o.name] = o.grid_name;
    }
    EXPECT_EQ(grid.at("clrmin_in"), "clrmin");
    EXPECT_EQ(grid.at("foomax_lb"), "foomax");
    EXPECT_EQ(grid.at("foo_lb"), "foo");
    EXPECT_TRUE(grid.count("flag"));
    std::set<std::string> paths;
    for (const auto& p : model->parameters()) paths.insert(p.path);
    for (const char* p : {"obstacle.height_in", "obstacle.approach_angle_deg", "obstacle.width_in", "grade_percent",
                          "vehicle.supports[].x_in", "vehicle.supports[].bogie.limit_up_deg", "terrain.rolling_resistance.front",
                          "vehicle.trailer.support.x_in", "vehicle.spridlers[].radius_in", "options.tolerance"})
        EXPECT_TRUE(paths.count(p)) << p;
}

TEST(ObstacleModel, ANormalRow) {
    const auto r = run("m151", 33.46, 248.0, 141.6);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(output(r, "flag"), 0.0);
    EXPECT_EQ(r.scalars.size(), model->outputs().size());  // every declared output, once
    EXPECT_DOUBLE_EQ(output(r, "hovals_in"), 33.46);
    EXPECT_NEAR(output(r, "avals_rad"), 4.33, 0.005);  // Appendix D prints 4.33
    EXPECT_DOUBLE_EQ(output(r, "vehicle_weight_lb"), 2900.0);
    // Appendix D row 72 prints -15.46 = 18.00 - 33.46: the rear end (hitch height) down in the ditch
    EXPECT_NEAR(output(r, "clrmin_in"), -15.46, 0.005);
    EXPECT_TRUE(r.series.empty());
}

TEST(ObstacleModel, FlatGroundIsAFlaggedCompleteRow) {
    const auto r = run("m151", 15.75, 180.0, 29.88);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(output(r, "flag"), 1.0);
    EXPECT_TRUE(std::isfinite(output(r, "clrmin_in")));
}

TEST(ObstacleModel, BeyondVerticalIsAFlaggedRowWithoutPhysics) {
    // 45 deg of grade + a 68 deg face >= 90 deg
    const auto r = run("m151", 15.75, 112.0, 29.88, {{"grade_percent", 100.0}});
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(output(r, "flag"), 2.0);
    EXPECT_TRUE(std::isnan(output(r, "clrmin_in")));
    EXPECT_EQ(r.message, "OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL: approach angle 112.000 deg, grade 100.000 %");
    // exactly vertical is rejected too (the listing's test is strict)
    EXPECT_EQ(output(run("m151", 15.75, 90.0, 29.88), "flag"), 2.0);
}

TEST(ObstacleModel, SolverFailureIsAFlaggedRow) {
    // no powered and no braked wheel: FORCES has no traction path (E13) on any slope
    nlohmann::json in = obstacle_test::run_input(obstacle_test::vehicle_json("m151"), 15.75, 142.0, 29.88);
    for (auto& s : in["vehicle"]["supports"]) { s["powered"] = false; s["braked"] = false; }
    const auto r = model->run(in, {});
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(output(r, "flag"), 3.0);
    EXPECT_GT(output(r, "forces_failed_positions"), 0.0);
    EXPECT_NE(r.message.find("EQSOL CANNOT SOLVE FORCE & MOMENT EQS."), std::string::npos) << r.message;
}

TEST(ObstacleModel, HistoriesOnRequest) {
    sweep::RunContext context;
    context.want_series = true;
    const auto r = run("m151", 15.75, 142.0, 29.88, {}, context);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.series.size(), model->series().size());
    const auto positions = static_cast<std::size_t>(output(r, "positions"));
    double lowest = 1e9, largest = -1e9;
    for (const auto& s : r.series) EXPECT_EQ(s.values.size(), positions) << model->series()[s.series].name;
    for (double c : r.series[3].values) lowest = std::min(lowest, c);
    for (double f : r.series[4].values) largest = std::max(largest, f);
    EXPECT_DOUBLE_EQ(lowest, output(r, "clrmin_in"));   // CLRMIN is the minimum of the history
    EXPECT_DOUBLE_EQ(largest, output(r, "foomax_lb"));  // FOOMAX the maximum of FSUM
}

TEST(ObstacleModel, TimesOut) {
    sweep::RunContext context;
    context.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    const auto r = run("m151", 15.75, 142.0, 29.88, {}, context);
    EXPECT_EQ(r.outcome, sweep::Outcome::timeout);
    EXPECT_NE(r.message.find("time budget"), std::string::npos);
}

TEST(ObstacleModel, RunIsPureAndRepeatable) {
    const auto a = run("m60a1", 15.75, 218.0, 29.88), b = run("m60a1", 15.75, 218.0, 29.88);
    ASSERT_EQ(a.scalars.size(), b.scalars.size());
    for (std::size_t i = 0; i < a.scalars.size(); ++i) EXPECT_EQ(a.scalars[i].value, b.scalars[i].value);
}

TEST(ObstacleModel, OptionsSwitchTheUncertainReadings) {
    // U17: a substituted spridler on its own profile rides lower than on the big-wheel profile
    const auto support = run("m60a1", 60.0, 112.0, 141.6);
    const auto own = run("m60a1", 60.0, 112.0, 141.6, {{"options", {{"spridler_profile", "own"}}}});
    ASSERT_TRUE(support.ok());
    ASSERT_TRUE(own.ok());
    EXPECT_NE(output(own, "clrmin_in"), output(support, "clrmin_in"));
    // U1: RAF weights only negative FSUM, so it cannot change FOOMAX
    const auto raf1 = run("m151", 33.46, 164.0, 29.88, {{"options", {{"raf", 1.0}}}});
    const auto raf05 = run("m151", 33.46, 164.0, 29.88);
    EXPECT_EQ(output(raf1, "foomax_lb"), output(raf05, "foomax_lb"));
    EXPECT_LT(output(raf1, "foo_lb"), output(raf05, "foo_lb"));
    // E2: the bottom check changes a 3.15 in, 248 deg, 20 in ditch (opening 22.5 in: case D1, whose
    // 5.7 in sag exceeds the depth in legacy mode): the wheels no longer sink below the bottom
    const auto legacy = run("m151", 3.15, 248.0, 20.0);
    const auto fixed = run("m151", 3.15, 248.0, 20.0, {{"options", {{"ditch_bottom_check", true}}}});
    EXPECT_NE(output(legacy, "foomax_lb"), output(fixed, "foomax_lb"));
    EXPECT_GT(output(fixed, "clrmin_in"), output(legacy, "clrmin_in"));
}
