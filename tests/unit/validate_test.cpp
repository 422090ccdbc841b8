#include <gtest/gtest.h>

#include "oscillator_model.hpp"
#include "sweep/error.hpp"
#include "sweep/study.hpp"
#include "sweep/validate.hpp"

namespace {
std::string error_of(const std::string& text) {
    const auto model = sweep::models::make_oscillator_model();
    try {
        const auto s = sweep::parse_study(text, "s.json");
        sweep::validate_study(s, *model);
    } catch (const sweep::FileInputError& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST(Validate, AcceptsAGoodStudy) {
    EXPECT_EQ(error_of(R"({"model": "oscillator", "base": {"options": {"anything": [1, 2]}},
                           "axes": [{"param": "mass_kg", "values": [1, 2]}, {"param": "label", "values": ["a", "b"]}]})"),
              "no error");
}

TEST(Validate, UnknownParameterSuggestsTheClosest) {
    EXPECT_EQ(error_of(R"({"model": "oscillator", "axes": [{"param": "mass_kgs", "values": [1]}]})"),
              "s.json: /axes/0/param: unknown parameter \"mass_kgs\" (did you mean \"mass_kg\"?)");
    EXPECT_EQ(error_of(R"({"model": "oscillator", "base": {"stifness_n_per_m": 3}})"),
              "s.json: /base/stifness_n_per_m: unknown parameter \"stifness_n_per_m\" (did you mean \"stiffness_n_per_m\"?)");
}

TEST(Validate, TypesRangesAndChoices) {
    EXPECT_EQ(error_of(R"({"model": "oscillator", "axes": [{"param": "mass_kg", "values": [1, "heavy"]}]})"),
              "s.json: /axes/0/values/1: expected a number for \"mass_kg\", got a string");
    EXPECT_EQ(error_of(R"({"model": "oscillator", "axes": [{"param": "damping_ratio", "values": [0.1, 1.5]}]})"),
              "s.json: /axes/0/values/1: value 1.5 out of range for \"damping_ratio\" (expected a number in [0, 0.99])");
    EXPECT_EQ(error_of(R"({"model": "oscillator", "base": {"label": "z"}})"),
              "s.json: /base/label: unknown value \"z\" for \"label\" (expected one of \"a\", \"b\", \"c\")");
    EXPECT_EQ(error_of(R"({"model": "oscillator", "axes": [{"param": "modes", "values": [2.5]}]})"),
              "s.json: /axes/0/values/0: expected an integer for \"modes\", got 2.5");
}

TEST(Validate, ModelRulesAreCheckedPerAxisValue) {
    // dt_s < t_end_s is the model's own cross-field rule; the third value breaks it
    EXPECT_EQ(error_of(R"({"model": "oscillator", "base": {"dt_s": 0.01},
                           "axes": [{"param": "t_end_s", "values": [1, 2, 0.005]}]})"),
              "s.json: /base/dt_s: time step must be smaller than t_end_s (0.005 s)");
    EXPECT_EQ(error_of(R"({"model": "oscillator", "axes": [{"zip": {"t_end_s": [1, 2], "dt_s": [0.1, 3]}}]})"),
              "s.json: /axes/0/zip/dt_s/1: time step must be smaller than t_end_s (2 s)");
}

TEST(Validate, ParallelChecksReportTheLowestFailingValue) {
    // 2000 values, the model's rule broken from value 1234 on and again at 1999: whatever the
    // thread count or which chunk fails first, the error names value 1234, as a serial loop would.
    std::string values = "[";
    for (int k = 0; k < 2000; ++k) values += (k ? ", " : "") + std::string(k == 1234 || k >= 1999 ? "0.005" : "1");
    values += "]";
    const auto model = sweep::models::make_oscillator_model();
    const auto s = sweep::parse_study(R"({"model": "oscillator", "base": {"dt_s": 0.01},
                                          "axes": [{"param": "label", "values": ["a", "b"]}, {"param": "t_end_s", "values": )" +
                                          values + "}]}",
                                      "s.json");
    for (unsigned threads : {1u, 2u, 4u}) {
        try {
            sweep::validate_study(s, *model, {.threads = threads});
            ADD_FAILURE() << "no error with " << threads << " threads";
        } catch (const sweep::FileInputError& e) {
            EXPECT_STREQ(e.what(), "s.json: /base/dt_s: time step must be smaller than t_end_s (0.005 s)") << threads;
        }
    }
}

TEST(Validate, ChecksEachValueAgainstTheOtherAxesFirstValues) {
    // dt_s = 0.5 is checked with t_end_s = 1 and t_end_s = 0.1 with dt_s = 0.001 (each other's first
    // values): both pass. Checking t_end_s = 0.1 with a dt_s left at 0.5 would reject the study
    // (that run fails at run time, recorded, as the model's rule says).
    EXPECT_EQ(error_of(R"({"model": "oscillator", "axes": [{"zip": {"dt_s": [0.001, 0.5]}},
                                                            {"param": "t_end_s", "values": [1, 0.1]}]})"),
              "no error");
}

TEST(Validate, RunLimitNeedsForce) {
    const auto model = sweep::models::make_oscillator_model();
    // two axes each within the limit, their product (9 runs) past it
    const auto s = sweep::parse_study(R"({"model": "oscillator", "limits": {"max_runs": 5},
                                          "axes": [{"param": "mass_kg", "linspace": {"start": 1, "stop": 2, "num": 3}},
                                                   {"param": "x0_m", "values": [0.01, 0.02, 0.03]}]})",
                                      "s.json");
    EXPECT_THROW(sweep::validate_study(s, *model), sweep::FileInputError);
    EXPECT_EQ(sweep::validate_study(s, *model, {.force = true}).run_count(), 9u);
}

// Usual ranges: a value outside is accepted, with one warning per parameter naming the first value,
// the range, the hint, and how many more values are outside.
TEST(Validate, UsualRangeWarnsOncePerParameter) {
    sweep::ParameterDecl angle;
    angle.path = "angle_deg";
    angle.unit = "deg";
    angle.minimum = 0.0;
    angle.usual_minimum = 90.0;
    angle.usual_maximum = 270.0;
    angle.usual_hint = "degrees, not radians";
    // A model with only this parameter and no rules of its own.
    struct Declared final : sweep::Model {
        std::vector<sweep::ParameterDecl> decls;
        std::string_view name() const override { return "declared"; }
        std::string_view version() const override { return "1"; }
        std::string_view description() const override { return "one parameter"; }
        const std::vector<sweep::ParameterDecl>& parameters() const override { return decls; }
        const std::vector<sweep::OutputDecl>& outputs() const override { static const std::vector<sweep::OutputDecl> none; return none; }
        void check(const sweep::json&) const override {}
        sweep::RunResult run(const sweep::json&, const sweep::RunContext&) const override { return {}; }
    };
    auto model = std::make_shared<Declared>();
    model->decls = {angle};
    const auto study = sweep::parse_study(
        R"({"model": "declared", "base": {"angle_deg": 120}, "axes": [{"param": "angle_deg", "values": [100, 1.95, 2.5, 300]}]})",
        "s.json");
    std::vector<sweep::ValidationWarning> warnings;
    sweep::validate_study(study, *model, {.warnings = &warnings});
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].file, "s.json");
    EXPECT_EQ(warnings[0].pointer, "/axes/0/values/1");
    EXPECT_EQ(warnings[0].message, "value 1.95 of \"angle_deg\" is outside the usual range 90 to 270 deg: degrees, not radians "
                                   "(and 2 more values)");
}

TEST(Validate, ReportsEveryMistakeUpToTwenty) {
    const auto model = sweep::models::make_oscillator_model();
    std::string values;
    for (int k = 0; k < 25; ++k) values += (k ? ", " : "") + std::to_string(2 + k);  // 25 damping ratios above 0.99
    const auto s = sweep::parse_study(R"({"model": "oscillator", "axes": [{"param": "damping_ratio", "values": [)" + values + "]}]}",
                                      "s.json");
    try {
        sweep::validate_study(s, *model);
        FAIL() << "no error";
    } catch (const sweep::FileInputError& e) {
        EXPECT_STREQ(e.what(), "s.json: /axes/0/values/0: value 2 out of range for \"damping_ratio\" (expected a number in [0, 0.99])");
        ASSERT_EQ(e.also().size(), 20u);
        EXPECT_EQ(e.also()[18], "s.json: /axes/0/values/19: value 21 out of range for \"damping_ratio\" (expected a number in [0, 0.99])");
        EXPECT_EQ(e.also()[19], "5 more mistakes not shown (the first 20 are)");
    }
}
