// Executes a study's runs on a oneTBB arena; the calling thread is the single HDF5 writer, fed
// through a bounded queue (memory stays flat whatever the run count).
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
    std::function<void(const Progress&)> on_progress;  // called on the writer thread after each run
};

struct RunnerSummary {
    std::uint64_t ok = 0;
    std::uint64_t failed = 0;
    std::uint64_t not_run = 0;
    bool interrupted = false;
    unsigned threads = 1;
    double wall_s = 0.0;
};

// Runs one run in isolation: never throws; exceptions become failed records.
RunRecord execute_run(const Model& model, const RunPlan& plan, std::uint64_t run_id, const RunContext& context);

RunnerSummary run_study(const Study& study, const Model& model, const RunPlan& plan, ResultsWriter& writer,
                        const RunnerOptions& options);

unsigned resolve_threads(unsigned requested);

}  // namespace sweep
