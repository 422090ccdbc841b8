// The runner in-process: failures captured per run, results identical whatever the thread count.
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include <gtest/gtest.h>

#include "oscillator_model.hpp"
#include "sweep/runner.hpp"
#include "sweep/study.hpp"
#include "sweep/validate.hpp"

namespace fs = std::filesystem;

namespace {
const char* k_study = R"({"model": "oscillator", "base": {"fail_above_stiffness": 650, "modes": 2},
    "axes": [{"param": "mass_kg", "values": [0.5, 1, 2]}, {"param": "stiffness_n_per_m", "range": {"start": 100, "stop": 800, "step": 100}}]})";

// Every run of the study on two threads, collected in memory.
sweep::RunnerSummary run_all(const sweep::Study& study, const sweep::Model& model, const sweep::RunPlan& plan,
                             std::vector<sweep::RunRecord>& records, sweep::RunnerOptions& options) {
    options.threads = 2;
    options.selection = {plan.run_count(), 0, 1};
    options.sink = [&](sweep::RunRecord&& r) { records.push_back(std::move(r)); };
    return sweep::run_study(study, model, plan, options);
}
}

TEST(Runner, ExecuteRunCapturesExceptions) {
    const auto model = sweep::models::make_oscillator_model();
    const auto study = sweep::parse_study(k_study, "s.json");
    const auto plan = sweep::validate_study(study, *model);
    const auto ok = sweep::execute_run(*model, plan, 0, {});
    EXPECT_EQ(ok.status, sweep::RunStatus::ok);
    const auto bad = sweep::execute_run(*model, plan, 7, {});  // k = 800 > 650
    EXPECT_EQ(bad.status, sweep::RunStatus::failed);
    EXPECT_EQ(bad.result.outcome, sweep::Outcome::error);
    EXPECT_EQ(bad.result.message, "stiffness 800 N/m is above fail_above_stiffness");
    EXPECT_TRUE(bad.result.scalars.empty());
}

TEST(Runner, TimeoutIsAnOutcome) {
    const auto model = sweep::models::make_oscillator_model();
    const auto study = sweep::parse_study(R"({"model": "oscillator", "base": {"sleep_s": 5}})", "s.json");
    const auto plan = sweep::validate_study(study, *model);
    sweep::RunContext context;
    context.deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
    const auto r = sweep::execute_run(*model, plan, 0, context);
    EXPECT_EQ(r.result.outcome, sweep::Outcome::timeout);
    EXPECT_LT(r.wall_s, 2.0);  // stopped long before its 5 s
}

TEST(Runner, StudyCompletesAroundFailures) {
    const auto model = sweep::models::make_oscillator_model();
    const auto study = sweep::parse_study(k_study, "s.json");
    const auto plan = sweep::validate_study(study, *model);
    const fs::path out = fs::temp_directory_path() / ("sweep-runner-" + std::to_string(::getpid()) + ".h5");
    std::vector<sweep::RunRecord> records;
    sweep::RunnerOptions options;
    const auto summary = run_all(study, *model, plan, records, options);
    sweep::write_part(out, {study, *model, plan, options.selection}, std::move(records), {}, true);
    EXPECT_EQ(summary.failed, 6u);  // k = 700, 800 for each of 3 masses
    EXPECT_EQ(summary.ok, 18u);
    EXPECT_EQ(summary.not_run, 0u);
    const auto table = sweep::read_table(out);
    ASSERT_EQ(table.status.size(), 24u);
    EXPECT_EQ(table.status[7], 1);
    EXPECT_EQ(table.failure_message[7], "stiffness 800 N/m is above fail_above_stiffness");
    EXPECT_TRUE(std::isnan((*table.column("peak_displacement_m"))[7]));
    EXPECT_GT((*table.column("peak_displacement_m"))[0], 0.0);
    fs::remove(out);
}

// RK4 at h * omega = 100 grows by ~4e6 a step: the state overflows to infinity and then NaN. The
// run completes, but its numbers mean nothing: flagged, with the outputs named, numbers kept.
TEST(Runner, NonFiniteOutputsFlagTheRun) {
    const auto model = sweep::models::make_oscillator_model();
    const auto study = sweep::parse_study(
        R"({"model": "oscillator", "base": {"stiffness_n_per_m": 1e6, "dt_s": 0.1, "t_end_s": 100}})", "s.json");
    const auto plan = sweep::validate_study(study, *model);
    const auto r = sweep::execute_run(*model, plan, 0, {});
    EXPECT_EQ(r.status, sweep::RunStatus::flagged);
    EXPECT_TRUE(r.result.ok());
    EXPECT_EQ(r.result.flag_code, "non_finite_output");
    // (the peak and the error are running maxima: a NaN never replaces them)
    EXPECT_EQ(r.result.message, "final_displacement_m is NaN: the model produced no usable number there");
    EXPECT_FALSE(r.result.scalars.empty()) << "a flagged run keeps its numbers";
}

TEST(Runner, FlaggedRunsAreCountedApart) {
    const auto model = sweep::models::make_oscillator_model();
    const auto study = sweep::parse_study(
        R"({"model": "oscillator", "base": {"dt_s": 0.1, "t_end_s": 100},
            "axes": [{"param": "stiffness_n_per_m", "values": [10, 1e6, 20, 1e6]}]})", "s.json");
    const auto plan = sweep::validate_study(study, *model);
    std::vector<sweep::RunRecord> records;
    sweep::RunnerOptions options;
    const auto summary = run_all(study, *model, plan, records, options);
    EXPECT_EQ(summary.ok, 2u);
    EXPECT_EQ(summary.flagged, 2u);
    EXPECT_EQ(summary.failed, 0u);
    const fs::path out = fs::temp_directory_path() / ("sweep-flagged-" + std::to_string(::getpid()) + ".h5");
    sweep::write_part(out, {study, *model, plan, options.selection}, std::move(records), {}, true);
    const auto table = sweep::read_table(out);
    EXPECT_EQ(table.status, (std::vector<int>{0, 3, 0, 3}));
    EXPECT_EQ(table.failure_code[1], "non_finite_output");
    EXPECT_EQ(table.failure_code[0], "");
    const auto summary_read = sweep::read_summary(out);
    EXPECT_EQ(summary_read.flagged, 2u);
    EXPECT_EQ(summary_read.ok, 2u);
    fs::remove(out);
}
