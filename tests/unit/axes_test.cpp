#include <gtest/gtest.h>

#include "sweep/axes.hpp"
#include "sweep/error.hpp"
#include "sweep/study.hpp"

using sweep::json;

namespace {
sweep::Study study(const std::string& axes) {
    return sweep::parse_study(R"({"model": "oscillator", "base": {"x0_m": 0.01}, "axes": )" + axes + "}", "/tmp/s.json");
}
}  // namespace

TEST(Axes, RangeIncludesAStopOnTheGrid) {
    const auto s = study(R"([{"param": "stiffness_n_per_m", "range": {"start": 2, "stop": 14, "step": 1}}])");
    ASSERT_EQ(s.axes[0].size(), 13u);
    EXPECT_EQ(s.axes[0].params[0].values.back(), 14.0);
    const auto t = study(R"([{"param": "x", "range": {"start": 0, "stop": 1, "step": 0.3}}])");
    ASSERT_EQ(t.axes[0].size(), 4u);  // 0, 0.3, 0.6, 0.9: computed as start + k*step, not accumulated
    EXPECT_EQ(t.axes[0].params[0].values[3].get<double>(), 3 * 0.3);
}

TEST(Axes, LinspaceHitsBothEnds) {
    const auto s = study(R"([{"param": "x", "linspace": {"start": 0.1, "stop": 0.7, "num": 7}}])");
    ASSERT_EQ(s.axes[0].size(), 7u);
    EXPECT_EQ(s.axes[0].params[0].values.front(), 0.1);
    EXPECT_EQ(s.axes[0].params[0].values.back(), 0.7);
}

TEST(RunPlan, FirstAxisIsSlowest) {
    const auto s = study(R"([{"param": "a", "values": [1, 2, 3]}, {"param": "b", "values": ["x", "y"]},
                             {"zip": {"c": [10, 20], "d": [100, 200]}}])");
    const sweep::RunPlan plan(s.base, s.axes);
    ASSERT_EQ(plan.run_count(), 12u);
    EXPECT_EQ(plan.indices(0), (std::vector<std::size_t>{0, 0, 0}));
    EXPECT_EQ(plan.indices(1), (std::vector<std::size_t>{0, 0, 1}));
    EXPECT_EQ(plan.indices(2), (std::vector<std::size_t>{0, 1, 0}));
    EXPECT_EQ(plan.indices(11), (std::vector<std::size_t>{2, 1, 1}));
    const json in = plan.input(7);  // a=2, b="y", zip index 1
    EXPECT_EQ(in["a"], 2);
    EXPECT_EQ(in["b"], "y");
    EXPECT_EQ(in["c"], 20);
    EXPECT_EQ(in["d"], 200);
    EXPECT_EQ(in["x0_m"], 0.01);
}

TEST(RunPlan, CasesMergeIntoTheBase) {
    const auto s = study(R"([{"cases": [{"label": "b"}, {"label": "c", "modes": 3}], "name": "variant"}])");
    const sweep::RunPlan plan(s.base, s.axes);
    EXPECT_EQ(plan.input(1), json({{"x0_m", 0.01}, {"label", "c"}, {"modes", 3}}));
    EXPECT_EQ(plan.point(1), json({{"variant", {{"label", "c"}, {"modes", 3}}}}));
}

TEST(RunPlan, TenMillionRunsPlanLazily) {
    const auto s = study(R"([{"param": "a", "linspace": {"start": 0, "stop": 1, "num": 1000}},
                             {"param": "b", "linspace": {"start": 0, "stop": 1, "num": 100}},
                             {"param": "c", "linspace": {"start": 0, "stop": 1, "num": 100}}])");
    const sweep::RunPlan plan(s.base, s.axes);
    EXPECT_EQ(plan.run_count(), 10'000'000u);
    const json last = plan.input(9'999'999);
    EXPECT_EQ(last["a"], 1.0);
    EXPECT_EQ(last["c"], 1.0);
}

TEST(RunPlan, PointHashDependsOnValuesOnly) {
    const auto s = study(R"([{"param": "a", "values": [1, 2]}, {"param": "b", "values": [1, 2]}])");
    const sweep::RunPlan plan(s.base, s.axes);
    EXPECT_NE(plan.point_hash(1), plan.point_hash(2));  // (1,2) vs (2,1)
    const auto t = study(R"([{"param": "b", "values": [2, 1]}, {"param": "a", "values": [2, 1]}])");
    const sweep::RunPlan other(t.base, t.axes);
    EXPECT_EQ(plan.point_hash(0), other.point_hash(3));  // a=1, b=1 in both
}
