// Executes a study's runs on a oneTBB arena; the calling thread receives every finished run (the
// single thread that writes HDF5) through a bounded queue, so memory stays flat whatever the run
// count.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>

#include "sweep/axes.hpp"
#include "sweep/model.hpp"
#include "sweep/results.hpp"
#include "sweep/study.hpp"

namespace sweep {

struct Progress {
    std::uint64_t done = 0;
    std::uint64_t failed = 0;
    std::uint64_t flagged = 0;
    std::uint64_t total = 0;
    double elapsed_s = 0.0;
};

struct RunnerOptions {
    unsigned threads = 0;  // 0: every core
    Selection selection;
    bool fail_fast = false;
    std::optional<double> time_budget_s;  // per run; the study's, else the model's default
    std::size_t queue_capacity = 1024;
    const std::atomic<bool>* interrupt = nullptr;  // set (e.g. by SIGINT) to stop taking new runs
    const std::vector<bool>* skip_rows = nullptr;  // per selection row: already done (resume)

    // All called on the calling thread: each finished run, a tick at least every tick_interval_s
    // (for time-based flushing), progress after each run.
    std::function<void(RunRecord&&)> sink;
    std::function<void()> tick;
    double tick_interval_s = 0.25;
    std::function<void(const Progress&)> on_progress;
};

struct RunnerSummary {
    std::uint64_t ok = 0;
    std::uint64_t failed = 0;
    std::uint64_t flagged = 0;
    std::uint64_t not_run = 0;
    std::uint64_t skipped = 0;  // done by an earlier session (resume)
    bool interrupted = false;
    unsigned threads = 1;
    double wall_s = 0.0;
};

// Runs one run in isolation: never throws; exceptions become failed records.
RunRecord execute_run(const Model& model, const RunPlan& plan, std::uint64_t run_id, const RunContext& context);

RunnerSummary run_study(const Study& study, const Model& model, const RunPlan& plan, const RunnerOptions& options);

unsigned resolve_threads(unsigned requested);

}  // namespace sweep
