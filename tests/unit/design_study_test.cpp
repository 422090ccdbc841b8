// The saltelli and morris axis kinds as a study file gives them: sizes, the design's bookkeeping on
// the axis, and the messages for bad settings.
#include <gtest/gtest.h>

#include "sweep/error.hpp"
#include "sweep/study.hpp"

namespace {

sweep::Study study(const std::string& axes) {
    return sweep::parse_study(R"({"model": "oscillator", "axes": )" + axes + "}", "/tmp/s.json");
}

std::string error(const std::string& axes) {
    try {
        study(axes);
    } catch (const sweep::FileInputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(DesignAxis, SizesAndBookkeeping) {
    const auto s = study(R"([{"saltelli": {"n": 10, "params": {"a": [0, 1], "b": [2, 4]}, "second_order": true}}])");
    ASSERT_EQ(s.axes.size(), 1u);
    EXPECT_EQ(s.axes[0].kind, sweep::Axis::Kind::saltelli);
    EXPECT_EQ(s.axes[0].size(), 10u * 6u);
    ASSERT_TRUE(s.axes[0].design);
    EXPECT_EQ(s.axes[0].design->matrix(6 + 3), "BA_1");
    for (const auto& v : s.axes[0].params[1].values) {
        EXPECT_GE(v.get<double>(), 2.0);
        EXPECT_LT(v.get<double>(), 4.0);
    }
    const auto m = study(R"([{"morris": {"trajectories": 7, "levels": 6, "seed": 3, "params": {"a": [0, 1], "b": [2, 4], "c": [-1, 1]}}}])");
    EXPECT_EQ(m.axes[0].size(), 7u * 4u);
    EXPECT_EQ(m.axes[0].design->matrix(0), "base");
}

TEST(DesignAxis, SameValuesWhateverElseTheStudySays) {
    const auto a = study(R"([{"saltelli": {"n": 16, "seed": 9, "params": {"a": [0, 1], "b": [0, 1]}}}])");
    const auto b = study(R"([{"param": "c", "values": [1]}, {"saltelli": {"n": 16, "seed": 9, "params": {"a": [0, 1], "b": [0, 1]}}}])");
    EXPECT_EQ(a.axes[0].params[0].values, b.axes[1].params[0].values);
    const auto shifted = study(R"([{"saltelli": {"n": 16, "seed": 10, "params": {"a": [0, 1], "b": [0, 1]}}}])");
    EXPECT_NE(a.axes[0].params[0].values, shifted.axes[0].params[0].values);
}

TEST(DesignAxis, BadSettingsAreNamed) {
    EXPECT_EQ(error(R"([{"morris": {"trajectories": 4, "levels": 5, "params": {"a": [0, 1]}}}])"),
              "/tmp/s.json: /axes/0/morris/levels: expected an even number of levels (Morris' delta = levels / (2 (levels - 1)) needs it), got 5");
    EXPECT_EQ(error(R"([{"saltelli": {"n": 1, "params": {"a": [0, 1]}}}])"),
              "/tmp/s.json: /axes/0/saltelli/n: value 1 out of range (expected an integer in [2, 33333333])");
    EXPECT_EQ(error(R"([{"saltelli": {"n": 8, "params": {"a": [1, 0]}}}])"),
              "/tmp/s.json: /axes/0/saltelli/params/a: expected [low, high] with low < high");
    EXPECT_EQ(error(R"([{"saltelli": {"n": 8, "params": {"a": [0, 1]}}}, {"morris": {"trajectories": 4, "params": {"b": [0, 1]}}}])"),
              "/tmp/s.json: /axes/1: a study has at most one saltelli or morris axis (the first is /axes/0)");
    std::string many;
    for (int i = 0; i < 17; ++i) many += (i ? ", " : "") + std::string("\"p") + std::to_string(100 + i) + "\": [0, 1]";
    EXPECT_EQ(error(R"([{"saltelli": {"n": 8, "params": {)" + many + "}}}]"),
              "/tmp/s.json: /axes/0/saltelli/params: expected at most 16 parameters (A and B take two Sobol' dimensions each) (got 17)");
    EXPECT_EQ(error(R"([{"saltelli": {"n": 8, "params": {"a": [0, 1]}, "order": 2}}])"),
              "/tmp/s.json: /axes/0/saltelli/order: unknown field \"order\"");
}

}  // namespace
