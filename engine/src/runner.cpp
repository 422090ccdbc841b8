#include "sweep/runner.hpp"

#include <chrono>
#include <exception>
#include <thread>

#include <tbb/concurrent_queue.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "sweep/error.hpp"

namespace sweep {
namespace {

using clock = std::chrono::steady_clock;

double seconds_since(clock::time_point start) {
    return std::chrono::duration<double>(clock::now() - start).count();
}

}  // namespace

unsigned resolve_threads(unsigned requested) {
    if (requested > 0) return requested;
    return static_cast<unsigned>(std::max(1, tbb::info::default_concurrency()));
}

RunRecord execute_run(const Model& model, const RunPlan& plan, std::uint64_t run_id, const RunContext& context) {
    RunRecord record;
    record.run_id = run_id;
    const auto start = clock::now();
    try {
        record.point_hash = plan.point_hash(run_id);
        const json input = plan.input(run_id);
        record.result = model.run(input, context);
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
    record.status = record.result.ok() ? RunStatus::ok : RunStatus::failed;
    if (!record.result.ok()) {
        record.result.scalars.clear();  // a failed run's partial numbers are not results
        record.result.series.clear();
    }
    record.wall_s = seconds_since(start);
    return record;
}

RunnerSummary run_study(const Study& study, const Model& model, const RunPlan& plan, ResultsWriter& writer,
                        const RunnerOptions& options) {
    RunnerSummary summary;
    summary.threads = resolve_threads(options.threads);
    const auto start = clock::now();
    const Selection selection = options.selection;
    const std::uint64_t rows = selection.rows();
    const double budget = options.time_budget_s.value_or(study.time_budget_s.value_or(model.default_time_budget_s()));
    const auto budget_duration = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(budget));

    std::atomic<std::uint64_t> next_row{0};
    std::atomic<bool> stop{false};
    tbb::concurrent_bounded_queue<RunRecord> queue;
    queue.set_capacity(static_cast<std::ptrdiff_t>(std::max<std::size_t>(options.queue_capacity, 1)));
    std::exception_ptr worker_error;

    // One task per thread pulling the next row from a shared counter: dynamic scheduling (unequal
    // runs keep every core busy to the end) and rows finish roughly in order (small reorder window).
    std::thread launcher([&] {
        try {
            tbb::task_arena arena(static_cast<int>(summary.threads));
            arena.execute([&] {
                tbb::parallel_for(0u, summary.threads, [&](unsigned) {
                    while (!stop.load(std::memory_order_relaxed)) {
                        if (options.interrupt && options.interrupt->load()) break;
                        const std::uint64_t row = next_row.fetch_add(1);
                        if (row >= rows) break;
                        RunContext context;
                        context.want_series = study.want_series;
                        context.deadline = budget_duration.count() > 0 ? clock::now() + budget_duration : clock::time_point::max();
                        queue.push(execute_run(model, plan, selection.run_id(row), context));
                    }
                });
            });
        } catch (...) {
            worker_error = std::current_exception();
        }
        RunRecord end;
        end.run_id = std::numeric_limits<std::uint64_t>::max();
        queue.push(std::move(end));
    });

    std::exception_ptr writer_error;
    Progress progress;
    progress.total = rows;
    for (;;) {
        RunRecord record;
        queue.pop(record);
        if (record.run_id == std::numeric_limits<std::uint64_t>::max()) break;
        if (writer_error) continue;  // drain so the workers never block
        try {
            const bool failed = record.status == RunStatus::failed;
            writer.add(std::move(record));
            ++progress.done;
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
    launcher.join();
    if (writer_error) std::rethrow_exception(writer_error);
    if (worker_error) std::rethrow_exception(worker_error);

    summary.failed = progress.failed;
    summary.ok = progress.done - progress.failed;
    summary.not_run = rows - progress.done;
    summary.interrupted = summary.not_run > 0 && options.interrupt && options.interrupt->load();
    summary.wall_s = seconds_since(start);
    return summary;
}

}  // namespace sweep
