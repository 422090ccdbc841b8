#include "sweep/runner.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>
#include <utility>

#include <condition_variable>
#include <deque>
#include <mutex>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "sweep/error.hpp"

namespace sweep {
namespace {

using clock = std::chrono::steady_clock;

double seconds_since(clock::time_point start) {
    return std::chrono::duration<double>(clock::now() - start).count();
}

// Producers block when it is full; the consumer can wait with a timeout (for its ticks).
// Workers hand finished records to the writer in batches: a push wakes the writer only once
// `wake_batch` records wait (or for the end marker); otherwise the writer wakes on its tick timeout
// and takes whatever is there. Waking it per record cost two context switches per run, which
// preempted a worker in mid-run on a 2-core machine (the obstacle model's 0.2 ms runs took 12 %
// longer at -j2 than at -j1).
class BoundedQueue {
public:
    BoundedQueue(std::size_t capacity, std::size_t wake_batch)
        : capacity_(capacity), wake_batch_(std::max<std::size_t>(1, std::min(wake_batch, capacity))) {}
    void push(RunRecord&& record, bool wake = false) {
        std::unique_lock lock(mutex_);
        not_full_.wait(lock, [&] { return items_.size() < capacity_; });
        items_.push_back(std::move(record));
        if (wake || items_.size() >= wake_batch_) not_empty_.notify_one();
    }
    // Moves every waiting record into `out` (empty on timeout).
    void pop_all_for(std::deque<RunRecord>& out, std::chrono::duration<double> timeout) {
        std::unique_lock lock(mutex_);
        not_empty_.wait_for(lock, timeout, [&] { return items_.size() >= wake_batch_ || ends_waiting(); });
        out.swap(items_);
        items_.clear();
        lock.unlock();
        not_full_.notify_all();
    }

private:
    bool ends_waiting() const {
        return !items_.empty() && items_.back().run_id == std::numeric_limits<std::uint64_t>::max();
    }
    std::size_t capacity_, wake_batch_;
    std::mutex mutex_;
    std::condition_variable not_full_, not_empty_;
    std::deque<RunRecord> items_;
};

}  // namespace

unsigned resolve_threads(unsigned requested) {
    if (requested > 0) return requested;
    return static_cast<unsigned>(std::max(1, tbb::info::default_concurrency()));
}

namespace {

// The column name of one scalar: an indexed output's "{i}" replaced by its index.
std::string scalar_name(const OutputDecl& decl, std::int32_t index) {
    std::string name = decl.name;
    if (index >= 0) {
        const auto at = name.find("{i}");
        if (at != std::string::npos) name.replace(at, 3, std::to_string(index));
    }
    return name;
}

// A NaN or an infinity is never a clean number, except a NaN in an output that declares what NaN
// means there ("never in tension"). Names the first few offending outputs.
void flag_non_finite(const Model& model, RunResult& result) {
    const auto& outputs = model.outputs();
    std::string names;
    std::size_t count = 0;
    for (const auto& s : result.scalars) {
        if (std::isfinite(s.value) || s.output >= outputs.size()) continue;
        const OutputDecl& decl = outputs[s.output];
        if (std::isnan(s.value) && !decl.nan_means.empty()) continue;
        if (count++ < 3) {
            names += (names.empty() ? "" : ", ") + scalar_name(decl, s.index) + (std::isnan(s.value) ? " is NaN" : " is infinite");
        }
    }
    if (count == 0) return;
    if (count > 3) names += " (and " + std::to_string(count - 3) + " more)";
    result.flag("non_finite_output", names + ": the model produced no usable number there");
}

// An integer output (OutputDecl::type) holds a whole number of int64's range or no value (a
// non-finite one, which flag_non_finite flags): anything else is a defect of the model, and the run fails rather
// than store a rounded number. Names the first offending output.
void check_integers(const Model& model, RunResult& result) {
    const auto& outputs = model.outputs();
    for (const auto& s : result.scalars) {
        if (s.output >= outputs.size() || outputs[s.output].type != ValueType::integer || !std::isfinite(s.value)) continue;
        if (s.value == std::trunc(s.value) && s.value > -9.2e18 && s.value < 9.2e18) continue;
        const std::string name = scalar_name(outputs[s.output], s.index);
        char value[32];
        std::snprintf(value, sizeof value, "%.17g", s.value);
        result.fail(Outcome::error, "model " + std::string(model.name()) + " returned " + value + " for the integer output " + name +
                                        ": not a whole number of the int64 range (a defect of the model; please report it)");
        return;
    }
}

// `budget` > 0: the deadline starts with the model's own clock, as wall_s does, so a timed-out run
// has wall_s >= its budget (the engine's hashing and input building are not charged to it).
// `work` is the thread's input, rewritten in place run after run (RunPlan::fill_input).
RunRecord execute_run(const Model& model, const RunPlan& plan, std::uint64_t run_id, RunContext context,
                      clock::duration budget, json& work) {
    RunRecord record;
    record.run_id = run_id;
    auto start = clock::now();
    try {
        record.point_hash = plan.point_hash(run_id);
        plan.fill_input(run_id, work);
        start = clock::now();  // wall_s is the model's own time: the engine's share is measurable apart
        if (budget.count() > 0) context.deadline = start + budget;
        record.result = model.run(std::as_const(work), context);
        if (!record.result.ok() && record.result.message.empty()) {
            record.result.message = "the model reported " + std::string(to_string(record.result.outcome)) + " without a reason";
        }
    } catch (const InputError& e) {
        record.result = {};
        record.result.fail(Outcome::invalid_input, e.what());
    } catch (const std::exception& e) {
        record.result = {};
        record.result.fail(Outcome::error, e.what());
    } catch (...) {
        record.result = {};
        record.result.fail(Outcome::error, "unknown exception");
    }
    if (record.result.ok()) check_integers(model, record.result);
    if (record.result.ok() && !record.result.flagged()) flag_non_finite(model, record.result);  // a flag explains its NaNs
    record.status = !record.result.ok() ? RunStatus::failed : record.result.flagged() ? RunStatus::flagged : RunStatus::ok;
    if (!record.result.ok()) {
        record.result.scalars.clear();  // a failed run's partial numbers are not results
        record.result.series.clear();
    }
    record.wall_s = seconds_since(start);
    return record;
}

// The per-run time budget: the command's, else the study's, else the model's default. A positive
// budget is at least one clock tick (1e-10 s would round to zero, which means no budget), and one
// past ~30 years is none (the cast would overflow).
clock::duration run_budget(const Study& study, const Model& model, const RunnerOptions& options) {
    const double budget = options.time_budget_s.value_or(study.time_budget_s.value_or(model.default_time_budget_s()));
    auto budget_duration = budget > 1e9 ? clock::duration::zero()
                                        : std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(budget));
    if (budget > 0 && budget <= 1e9 && budget_duration.count() == 0) budget_duration = clock::duration(1);
    return budget_duration;
}

// The calling thread's side: takes finished runs off the queue until the end marker, hands them to
// the sink, counts them and reports progress; ticks the sink's clock. An exception of the sink
// stops the workers and is returned (the queue is drained so that no worker blocks).
std::exception_ptr receive_runs(BoundedQueue& queue, const RunnerOptions& options, clock::time_point start, Progress& progress,
                                std::atomic<bool>& stop) {
    std::exception_ptr writer_error;
    auto last_tick = clock::now();
    const auto tick_interval = std::chrono::duration<double>(options.tick_interval_s);
    std::deque<RunRecord> batch;
    bool ended = false;
    while (!ended) {
        queue.pop_all_for(batch, tick_interval);
        if (!writer_error && options.tick && clock::now() - last_tick >= tick_interval) {
            try {
                options.tick();
            } catch (...) {
                writer_error = std::current_exception();
                stop = true;
            }
            last_tick = clock::now();
        }
        for (RunRecord& record : batch) {
            if (record.run_id == std::numeric_limits<std::uint64_t>::max()) {
                ended = true;
                break;
            }
            if (writer_error) continue;  // drain so the workers never block
            try {
                const bool failed = record.status == RunStatus::failed;
                const bool flagged = record.status == RunStatus::flagged;
                if (options.sink) options.sink(std::move(record));
                ++progress.done;
                if (flagged) ++progress.flagged;
                if (failed) {
                    ++progress.failed;
                    if (options.fail_fast) stop = true;
                }
                if (options.on_progress) {
                    progress.elapsed_s = seconds_since(start);
                    options.on_progress(progress);
                }
            } catch (...) {
                writer_error = std::current_exception();
                stop = true;
            }
        }
        batch.clear();
    }
    return writer_error;
}

}  // namespace

RunRecord execute_run(const Model& model, const RunPlan& plan, std::uint64_t run_id, const RunContext& context) {
    json work;
    return execute_run(model, plan, run_id, context, clock::duration::zero(), work);
}

RunnerSummary run_study(const Study& study, const Model& model, const RunPlan& plan, const RunnerOptions& options) {
    RunnerSummary summary;
    summary.threads = resolve_threads(options.threads);
    const auto start = clock::now();
    const Selection selection = options.selection;
    const std::uint64_t rows = selection.rows();
    const clock::duration budget_duration = run_budget(study, model, options);

    std::atomic<std::uint64_t> next_row{0};
    std::atomic<bool> stop{false};
    BoundedQueue queue(std::max<std::size_t>(options.queue_capacity, 1), 64);
    const std::vector<bool>* skip = options.skip_rows;
    std::uint64_t skipped = 0;
    if (skip) for (std::uint64_t row = 0; row < rows; ++row) skipped += (*skip)[row] ? 1 : 0;
    std::exception_ptr worker_error;

    // One task per thread pulling the next row from a shared counter: dynamic scheduling (unequal
    // runs keep every core busy to the end) and rows finish roughly in order (small reorder window).
    // Each task body ends with a release on `bodies_done` and the launcher acquires it once
    // parallel_for is over. oneTBB already orders the two, but inside libtbb, which ThreadSanitizer
    // cannot see (not instrumented): this pair shows it that no worker touches this frame any more.
    std::atomic<unsigned> bodies_done{0};
    std::thread launcher([&] {
        try {
            tbb::task_arena arena(static_cast<int>(summary.threads));
            arena.execute([&] {
                tbb::parallel_for(0u, summary.threads, [&](unsigned) {
                    json work;
                    while (!stop.load(std::memory_order_relaxed)) {
                        if (options.interrupt && options.interrupt->load()) break;
                        const std::uint64_t row = next_row.fetch_add(1);
                        if (row >= rows) break;
                        if (skip && (*skip)[row]) continue;
                        RunContext context;
                        context.want_series = study.want_series;
                        context.deadline = clock::time_point::max();  // set from budget_duration at the model's start
                        RunRecord record = execute_run(model, plan, selection.run_id(row), context, budget_duration, work);
                        // --fail-fast: stop the other workers now, not when the writer sees the record
                        // (it wakes every 64 records: a short study would be over by then).
                        if (options.fail_fast && record.status == RunStatus::failed) stop = true;
                        queue.push(std::move(record));
                    }
                    bodies_done.fetch_add(1, std::memory_order_release);
                });
            });
        } catch (...) {
            worker_error = std::current_exception();
        }
        static_cast<void>(bodies_done.load(std::memory_order_acquire));
        RunRecord end;
        end.run_id = std::numeric_limits<std::uint64_t>::max();
        queue.push(std::move(end), true);
    });

    Progress progress;
    progress.total = rows - skipped;
    const std::exception_ptr writer_error = receive_runs(queue, options, start, progress, stop);
    launcher.join();
    if (writer_error) std::rethrow_exception(writer_error);
    if (worker_error) std::rethrow_exception(worker_error);

    summary.failed = progress.failed;
    summary.flagged = progress.flagged;
    summary.ok = progress.done - progress.failed - progress.flagged;
    summary.skipped = skipped;
    summary.not_run = rows - skipped - progress.done;
    summary.interrupted = summary.not_run > 0 && options.interrupt && options.interrupt->load();
    summary.wall_s = seconds_since(start);
    return summary;
}

}  // namespace sweep
