#include <map>
#include <string>

#include <gtest/gtest.h>

#include "sweep/axes.hpp"
#include "sweep/error.hpp"
#include "sweep/sampling.hpp"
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
    ASSERT_EQ(t.axes[0].size(), 4u);  // 0, 0.3, 0.6, 0.9: on the decimal grid, not 3 * 0.3 = 0.8999999999999999
    EXPECT_EQ(t.axes[0].params[0].values[3].get<double>(), 0.9);
}

// The doubles nearest to the decimals typed: k / 10 is float("0.k"), never an accumulated 0.30000000000000004.
TEST(Axes, RangeAndLinspaceValuesAreTheDecimalsTyped) {
    const auto s = study(R"([{"param": "x", "range": {"start": 0, "stop": 1, "step": 0.1}},
                             {"param": "y", "range": {"start": 5.88, "stop": 5.0, "step": -0.22}},
                             {"param": "z", "linspace": {"start": 0, "stop": 0.2, "num": 5}},
                             {"param": "w", "linspace": {"start": 1, "stop": 2, "num": 4}}])");
    const auto& x = s.axes[0].params[0].values;
    ASSERT_EQ(x.size(), 11u);
    for (int k = 0; k <= 10; ++k) EXPECT_EQ(x[k].get<double>(), std::stod(k == 10 ? "1" : "0." + std::to_string(k))) << k;
    EXPECT_EQ(x[3].get<double>(), 0.3);
    EXPECT_EQ(x[7].get<double>(), 0.7);
    const auto& y = s.axes[1].params[0].values;
    ASSERT_EQ(y.size(), 5u);
    EXPECT_EQ(y[1].get<double>(), 5.66);
    EXPECT_EQ(y[4].get<double>(), 5.0);
    const auto& z = s.axes[2].params[0].values;
    EXPECT_EQ(z[1].get<double>(), 0.05);
    EXPECT_EQ(z[3].get<double>(), 0.15);
    // (1 * 2 + 2 * 1) / 3 = 4/3: the double nearest to the fraction, correctly rounded
    const auto& w = s.axes[3].params[0].values;
    EXPECT_EQ(w[1].get<double>(), 4.0 / 3.0);
    EXPECT_EQ(w[2].get<double>(), 5.0 / 3.0);
    EXPECT_EQ(w[3].get<double>(), 2.0);
}

// Scales 128-bit integers cannot hold together fall back to start + k * step.
TEST(Axes, RangeOfFarApartScalesUsesTheBinaryFormula) {
    const auto s = study(R"([{"param": "x", "range": {"start": 1e30, "stop": 1e30, "step": 1e-10}}])");
    ASSERT_EQ(s.axes[0].size(), 1u);
    EXPECT_EQ(s.axes[0].params[0].values[0].get<double>(), 1e30);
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
    for (std::uint64_t id = 0; id < plan.run_count(); ++id) {
        for (std::size_t a = 0; a < 3; ++a) EXPECT_EQ(plan.index(id, a), plan.indices(id)[a]) << id << " " << a;
    }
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

// fill_input rewrites only the swept leaves of the thread's previous input: in every order of
// runs it must give exactly input(run_id), and fall back to a fresh copy where leaves overlap.
namespace {
sweep::Study study_with_base(const std::string& base, const std::string& axes) {
    return sweep::parse_study(R"({"model": "oscillator", "base": )" + base + R"(, "axes": )" + axes + "}", "/tmp/s.json");
}
void expect_fill_matches_input(const sweep::RunPlan& plan) {
    json work;
    for (std::uint64_t id = plan.run_count(); id-- > 0;) {  // backwards, then a stride: not the plan's order
        plan.fill_input(id, work);
        ASSERT_EQ(work, plan.input(id)) << "run " << id;
    }
    for (std::uint64_t k = 0; k < plan.run_count(); ++k) {
        const std::uint64_t id = (k * 5) % plan.run_count();
        plan.fill_input(id, work);
        ASSERT_EQ(work, plan.input(id)) << "run " << id;
    }
}
}  // namespace

TEST(RunPlan, FillInputRewritesDisjointLeavesInPlace) {
    const auto s = study_with_base(R"({"x0_m": 0.01, "car": {"mass_kg": 1, "springs": [1, 2, 3]}})",
                                   R"([{"param": "car.springs[1]", "values": [20, 21, 22]},
                                       {"param": "new.deep.leaf", "values": ["p", "q"]},
                                       {"zip": {"car.mass_kg": [5, 6], "car.springs[2]": [30, 31]}},
                                       {"param": "x0_m", "values": [0.1, 0.2, 0.3]}])");
    const sweep::RunPlan plan(s.base, s.axes);
    EXPECT_TRUE(plan.leaves_disjoint());
    expect_fill_matches_input(plan);
}

TEST(RunPlan, FillInputRebuildsWhereSweptPathsNest) {
    // "car" replaced whole by one axis while another indexes into it: in place, the second axis
    // would index the previous run's shorter array; a fresh copy of the base every run gives input()
    const auto a = study_with_base(R"({"car": {"springs": [1, 2, 3]}})",
                                   R"([{"param": "car.springs[2]", "values": [7, 8]},
                                       {"param": "car", "values": [{"springs": [1, 2, 3]}, {"springs": [4, 5, 6], "x": 1}]}])");
    const sweep::RunPlan nested(a.base, a.axes);
    EXPECT_FALSE(nested.leaves_disjoint());
    expect_fill_matches_input(nested);
    // a case that adds a key the next case lacks must not leave it behind
    const auto b = study_with_base(R"({"x0_m": 0.01})", R"([{"cases": [{"label": "b", "modes": 3}, {"label": "c"}]},
                                                            {"param": "mass_kg", "values": [1, 2]}])");
    const sweep::RunPlan cases(b.base, b.axes);
    EXPECT_FALSE(cases.leaves_disjoint());
    expect_fill_matches_input(cases);
    json work;
    cases.fill_input(0, work);
    cases.fill_input(2, work);
    EXPECT_FALSE(work.contains("modes"));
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

TEST(SampleAxis, LatinHypercubeHitsEveryStratumOnce) {
    const auto s = study(R"([{"sample": {"method": "lhs", "n": 97, "seed": 7,
                                         "params": {"mass_kg": [1, 3], "damping_ratio": [0.0, 0.5], "x0_m": [-1, 1]}}}])");
    ASSERT_EQ(s.axes[0].size(), 97u);
    ASSERT_EQ(s.axes[0].params.size(), 3u);
    const std::map<std::string, std::pair<double, double>> bounds_of = {{"mass_kg", {1, 3}}, {"damping_ratio", {0.0, 0.5}}, {"x0_m", {-1, 1}}};
    for (std::size_t j = 0; j < 3; ++j) {
        const auto bounds = bounds_of.at(s.axes[0].params[j].path.text());
        std::vector<int> hits(97, 0);
        for (const auto& v : s.axes[0].params[j].values) {
            const double u = (v.get<double>() - bounds.first) / (bounds.second - bounds.first);
            ASSERT_GE(u, 0.0);
            ASSERT_LT(u, 1.0);
            ++hits[static_cast<std::size_t>(u * 97)];
        }
        for (std::size_t k = 0; k < 97; ++k) EXPECT_EQ(hits[k], 1) << "param " << j << " stratum " << k;
    }
    // the dimensions are permuted independently (not the same stratum order)
    EXPECT_NE(s.axes[0].params[0].values, s.axes[0].params[1].values);
}

TEST(SampleAxis, ValuesDependOnlyOnMethodSeedAndIndex) {
    const char* a = R"([{"sample": {"method": "uniform", "n": 50, "seed": 11, "params": {"mass_kg": [1, 2]}}}])";
    EXPECT_EQ(study(a).axes[0].params[0].values, study(a).axes[0].params[0].values);
    const auto other_seed = study(R"([{"sample": {"method": "uniform", "n": 50, "seed": 12, "params": {"mass_kg": [1, 2]}}}])");
    EXPECT_NE(study(a).axes[0].params[0].values, other_seed.axes[0].params[0].values);
    // a longer uniform sample starts with the shorter one: sample k never depends on n
    const auto longer = study(R"([{"sample": {"method": "uniform", "n": 80, "seed": 11, "params": {"mass_kg": [1, 2]}}}])");
    for (std::size_t k = 0; k < 50; ++k) EXPECT_EQ(longer.axes[0].params[0].values[k], study(a).axes[0].params[0].values[k]);
}

TEST(Sobol, FirstPointsAreTheKnownSequence) {
    // Dimension 1 is the van der Corput sequence; dimension 2 (Joe-Kuo, s=1, m=1): 0.5, 0.25, 0.75, ...
    const std::vector<double> d0 = {0.5, 0.75, 0.25, 0.375, 0.875, 0.625, 0.125};
    const std::vector<double> d1 = {0.5, 0.25, 0.75, 0.375, 0.875, 0.125, 0.625};
    for (std::size_t k = 0; k < d0.size(); ++k) {
        EXPECT_EQ(sweep::sobol_point(k + 1, 0), d0[k]) << k;
        EXPECT_EQ(sweep::sobol_point(k + 1, 1), d1[k]) << k;
    }
    // every dimension of the first 2^m points (origin included) puts one point in each interval of 2^-m
    for (std::size_t d = 0; d < sweep::sobol_max_dimensions; ++d) {
        std::vector<int> hits(256, 0);
        for (std::uint64_t n = 0; n < 256; ++n) ++hits[static_cast<std::size_t>(sweep::sobol_point(n, d) * 256)];
        for (int h : hits) EXPECT_EQ(h, 1) << "dimension " << d;
    }
}

TEST(SampleAxis, BadSpecsAreNamed) {
    auto error = [](const std::string& axes) {
        try {
            study(axes);
        } catch (const sweep::FileInputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error(R"([{"sample": {"method": "halton", "n": 4, "params": {"a": [0, 1]}}}])"),
              "/tmp/s.json: /axes/0/sample/method: unknown value \"halton\" (expected one of \"uniform\", \"lhs\", \"sobol\")");
    EXPECT_EQ(error(R"([{"sample": {"method": "lhs", "n": 4, "params": {"a": [1, 0]}}}])"),
              "/tmp/s.json: /axes/0/sample/params/a: expected [low, high] with low < high");
    EXPECT_EQ(error(R"([{"sample": {"method": "lhs", "n": 0, "params": {"a": [0, 1]}}}])"),
              "/tmp/s.json: /axes/0/sample/n: value 0 out of range (expected an integer in [1, 100000000])");
}
