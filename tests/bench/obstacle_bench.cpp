// Google Benchmark of the obstacle model: the full 72-obstacle NRMM table of the M151 (the
// Appendix C grid, configs/nrmm-table-m151.json) through Model::run, as the engine calls it.
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "models/obstacle/plugin.hpp"

namespace {

nlohmann::json vehicle(const std::string& name) {
    std::ifstream in(std::string(SWEEP_SOURCE_DIR) + "/configs/vehicles/" + name + ".json");
    return nlohmann::json::parse(in);
}

void table(benchmark::State& state, const std::string& name, const char* tolerance, const char* sampling = "legacy") {
    const auto model = sweep::models::make_obstacle_model();
    const nlohmann::json v = vehicle(name);
    std::vector<nlohmann::json> inputs;
    for (double w : {5.88, 29.88, 141.6})
        for (double a : {112.0, 142.0, 154.0, 164.0, 196.0, 206.0, 218.0, 248.0})
            for (double h : {3.15, 15.75, 33.46})
                inputs.push_back({{"vehicle", v},
                                  {"obstacle", {{"height_in", h}, {"approach_angle_deg", a}, {"width_in", w}}},
                                  {"options", {{"tolerance", tolerance}, {"sampling", sampling}}}});
    const sweep::RunContext context;
    for (auto _ : state) {
        double sum = 0.0;
        for (const auto& in : inputs) sum += model->run(in, context).scalars.at(0).value;
        benchmark::DoNotOptimize(sum);
    }
    state.counters["runs"] = static_cast<double>(inputs.size());
    state.counters["us_per_run"] = benchmark::Counter(static_cast<double>(inputs.size()),
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
}

void BM_M151Table72Legacy(benchmark::State& state) { table(state, "m151", "legacy"); }
void BM_M151Table72Tight(benchmark::State& state) { table(state, "m151", "tight"); }
void BM_M60A1Table72Legacy(benchmark::State& state) { table(state, "m60a1", "legacy"); }
void BM_M151Table72Refined(benchmark::State& state) { table(state, "m151", "tight", "refined"); }

}  // namespace

BENCHMARK(BM_M151Table72Legacy)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_M151Table72Tight)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_M60A1Table72Legacy)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_M151Table72Refined)->Unit(benchmark::kMillisecond);
