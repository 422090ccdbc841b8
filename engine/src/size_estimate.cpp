// The size a study's results file will have, before any run: for `plan` and max_output_bytes.
#include <chrono>

#include "chunk_compressor.hpp"
#include "sweep/runner.hpp"
#include "sweep/validate.hpp"

namespace sweep {

namespace {

constexpr std::uint64_t fixed_bytes = 64 * 1024;
constexpr double trial_budget_s = 30.0;  // per trial run
constexpr std::uint64_t trial_blocks = 4;      // spread over the run_ids,
constexpr std::uint64_t trial_block_runs = 4;  // each of consecutive runs
constexpr double trials_time_s = 0.5;    // no more trials begin after this

// The histories' bytes per run, compressed as the file's filters will: measured on four blocks of
// four consecutive runs spread over the study (the length of a history depends on the run: a
// train impact, a time span). Their samples are compressed together per series, as a chunk of the
// file holds those of neighbouring runs: runs far apart look less alike and compress worse (a
// half more for the oscillator's displacements).
double series_bytes_per_run(const Model& model, const RunPlan& plan) {
    const std::uint64_t n = plan.run_count();
    std::vector<std::uint64_t> trials;
    for (std::uint64_t block = 0; block < trial_blocks; ++block) {
        const std::uint64_t first = block * n / trial_blocks;
        for (std::uint64_t id = first; id < std::min(first + trial_block_runs, n); ++id) {
            if (trials.empty() || id > trials.back()) trials.push_back(id);
        }
    }
    std::vector<std::vector<double>> samples(model.series().size());
    std::uint64_t ran = 0;
    const auto started = std::chrono::steady_clock::now();
    for (const auto id : trials) {
        if (ran > 0 && std::chrono::steady_clock::now() - started > std::chrono::duration<double>(trials_time_s)) break;
        RunContext context;
        context.want_series = true;
        context.deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                   std::chrono::duration<double>(trial_budget_s));
        const RunRecord record = execute_run(model, plan, id, context);
        if (record.status == RunStatus::failed) continue;
        ++ran;
        for (const auto& s : record.result.series) {
            if (s.series < samples.size()) samples[s.series].insert(samples[s.series].end(), s.values.begin(), s.values.end());
        }
    }
    if (ran == 0) return 0.0;
    double bytes = 0.0;
    for (const auto& values : samples) bytes += static_cast<double>(h5::filtered_size(values)) + 8.0 * static_cast<double>(ran);
    return bytes / static_cast<double>(ran);
}

}  // namespace

std::uint64_t estimate_output_bytes(const Model& model, const RunPlan& plan, bool want_series) {
    std::uint64_t columns = 4;  // run_id, point_hash, status, wall_s
    for (const auto& axis : plan.axes()) columns += axis.kind == Axis::Kind::cases ? 2 : axis.params.size() + (axis.design ? 2 : 0);
    for (const auto& decl : model.outputs()) columns += decl.indexed ? 8 : 1;  // a guess of 8 per indexed family
    std::uint64_t bytes = plan.run_count() * columns * 8 + fixed_bytes;
    if (want_series && !model.series().empty() && plan.run_count() > 0) {
        bytes += static_cast<std::uint64_t>(series_bytes_per_run(model, plan) * static_cast<double>(plan.run_count()));
    }
    return bytes;
}

}  // namespace sweep
