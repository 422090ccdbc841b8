// Engine overhead per run with a model that does no work: planning a run's input, hashing its
// point, the runner's queue and the HDF5 writer. Run: build/tests/bench/engine_bench
#include <filesystem>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "sweep/runner.hpp"
#include "sweep/study.hpp"
#include "sweep/validate.hpp"

namespace {

namespace fs = std::filesystem;
using sweep::json;

// Reads two numbers and returns three outputs: the cost of a model is nil.
class NullModel final : public sweep::Model {
public:
    std::string_view name() const override { return "null"; }
    std::string_view version() const override { return "1"; }
    std::string_view description() const override { return "does nothing (engine overhead benchmark)"; }
    const std::vector<sweep::ParameterDecl>& parameters() const override {
        static const std::vector<sweep::ParameterDecl> d = {{"a", sweep::ValueType::number, "1"}, {"b", sweep::ValueType::number, "1"}};
        return d;
    }
    const std::vector<sweep::OutputDecl>& outputs() const override {
        static const std::vector<sweep::OutputDecl> d = {{"sum", "1", "a + b"}, {"product", "1", "a b"}, {"difference", "1", "a - b"}};
        return d;
    }
    void check(const json&) const override {}
    sweep::RunResult run(const json& input, const sweep::RunContext&) const override {
        const double a = input.at("a").get<double>(), b = input.at("b").get<double>();
        sweep::RunResult r;
        r.set(0, a + b);
        r.set(1, a * b);
        r.set(2, a - b);
        return r;
    }
};

sweep::Study grid_study(int n_a, int n_b) {
    const json study = {{"model", "null"},
                        {"axes", json::array({json{{"param", "a"}, {"linspace", {{"start", 0}, {"stop", 1}, {"num", n_a}}}},
                                              json{{"param", "b"}, {"linspace", {{"start", 0}, {"stop", 1}, {"num", n_b}}}}})}};
    return sweep::parse_study(study.dump(), "bench.json");
}

void BM_RunInputAndHash(benchmark::State& state) {
    const NullModel model;
    const auto study = grid_study(100, 100);
    const auto plan = sweep::validate_study(study, model);
    std::uint64_t id = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(sweep::execute_run(model, plan, id, {}));
        id = (id + 1) % plan.run_count();
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RunInputAndHash);

// Whole study of 10^4 runs through the runner and one HDF5 write; time per run = engine overhead.
void BM_StudyPerRun(benchmark::State& state) {
    const NullModel model;
    const auto study = grid_study(100, 100);
    const auto plan = sweep::validate_study(study, model);
    const fs::path out = fs::temp_directory_path() / ("sweep-engine-bench-" + std::to_string(::getpid()) + ".h5");
    for (auto _ : state) {
        fs::remove(out);
        std::vector<sweep::RunRecord> records;
        sweep::RunnerOptions options;
        options.threads = static_cast<unsigned>(state.range(0));
        options.selection = {plan.run_count(), 0, 1};
        options.sink = [&](sweep::RunRecord&& r) { records.push_back(std::move(r)); };
        benchmark::DoNotOptimize(sweep::run_study(study, model, plan, options));
        sweep::write_part(out, {study, model, plan, options.selection}, std::move(records), {}, true);
    }
    fs::remove(out);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(plan.run_count()));
    state.counters["us_per_run"] = benchmark::Counter(static_cast<double>(state.iterations() * plan.run_count()),
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
                                                      benchmark::Counter::kIs1000);
}
BENCHMARK(BM_StudyPerRun)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
