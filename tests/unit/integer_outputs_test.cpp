// Integer outputs (OutputDecl::type): stored as int64 columns (their cells and missing_value are
// checked with h5py by tests/cli/test_value_types.py), read back as numbers (NaN where missing), and
// a model that returns a fraction for one fails the run.
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include <gtest/gtest.h>

#include "sweep/output_builder.hpp"
#include "sweep/results.hpp"
#include "sweep/runner.hpp"
#include "sweep/study.hpp"
#include "sweep/validate.hpp"

namespace fs = std::filesystem;

namespace {

// One integer output `count` (the input's "count", or nothing with "emit": false) and one number.
class CountModel : public sweep::Model {
public:
    CountModel() {
        sweep::OutputBuilder b;
        count_ = b.add_integer({"count", "1", "a count"});
        half_ = b.add({"half", "1", "count / 2"});
        outputs_ = b.take();
        params_ = {{"count", sweep::ValueType::number, "1", 0.0}, {"emit", sweep::ValueType::boolean, "", true}};
    }
    std::string_view name() const override { return "count"; }
    std::string_view version() const override { return "1.0.0"; }
    std::string_view description() const override { return "integer outputs"; }
    const std::vector<sweep::ParameterDecl>& parameters() const override { return params_; }
    const std::vector<sweep::OutputDecl>& outputs() const override { return outputs_; }
    void check(const sweep::json&) const override {}
    sweep::RunResult run(const sweep::json& input, const sweep::RunContext&) const override {
        sweep::RunResult r;
        const double count = input.value("count", 0.0);
        if (input.value("emit", true)) r.set(count_, count);
        r.set(half_, count / 2);
        return r;
    }

private:
    std::uint32_t count_ = 0, half_ = 0;
    std::vector<sweep::OutputDecl> outputs_;
    std::vector<sweep::ParameterDecl> params_;
};

TEST(IntegerOutputs, OutputBuilderDeclaresTheType) {
    sweep::OutputBuilder b;
    b.add({"x_m", "m", "a length"});
    b.add_integer({"steps", "1", "steps"});
    const auto decls = b.take();
    EXPECT_EQ(decls[0].type, sweep::ValueType::number);
    EXPECT_EQ(decls[1].type, sweep::ValueType::integer);
}

TEST(IntegerOutputs, AFractionOrAValuePastInt64FailsTheRun) {
    const CountModel model;
    const auto study = sweep::parse_study(R"({"model": "count", "axes": [{"param": "count", "values": [3, 2.5, 1e300]}]})", "s.json");
    const auto plan = sweep::validate_study(study, model);
    const auto whole = sweep::execute_run(model, plan, 0, {});
    EXPECT_EQ(whole.status, sweep::RunStatus::ok);
    const auto fraction = sweep::execute_run(model, plan, 1, {});
    EXPECT_EQ(fraction.status, sweep::RunStatus::failed);
    EXPECT_EQ(fraction.result.outcome, sweep::Outcome::error);
    EXPECT_EQ(fraction.result.message,
              "model count returned 2.5 for the integer output count: not a whole number of the int64 range (a defect of the model; "
              "please report it)");
    const auto huge = sweep::execute_run(model, plan, 2, {});
    EXPECT_EQ(huge.status, sweep::RunStatus::failed);
}

TEST(IntegerOutputs, StoredAsInt64WithAMissingValue) {
    const CountModel model;
    const auto study = sweep::parse_study(
        R"({"model": "count", "axes": [{"cases": [{"count": 7}, {"count": 2.5}, {"count": 4, "emit": false}, {"count": -3}]}]})", "s.json");
    const auto plan = sweep::validate_study(study, model);
    std::vector<sweep::RunRecord> records;
    for (std::uint64_t k = 0; k < plan.run_count(); ++k) records.push_back(sweep::execute_run(model, plan, k, {}));
    const fs::path out = fs::temp_directory_path() / ("sweep-integers-" + std::to_string(::getpid()) + ".h5");
    sweep::write_part(out, {study, model, plan, {plan.run_count(), 0, 1}}, std::move(records), {}, true);
    const auto table = sweep::read_table(out);
    const auto* count = table.column("count");
    ASSERT_NE(count, nullptr);
    EXPECT_EQ((*count)[0], 7.0);
    EXPECT_TRUE(std::isnan((*count)[1]));
    EXPECT_TRUE(std::isnan((*count)[2]));
    EXPECT_EQ((*count)[3], -3.0);
    const auto summary = sweep::read_summary(out);
    for (const auto& c : summary.columns) {
        if (c.name == "count") EXPECT_EQ(c.type, "integer");
        if (c.name == "half") EXPECT_EQ(c.type, "number");
    }
    fs::remove(out);
}

}  // namespace
