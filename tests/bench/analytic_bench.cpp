// One evaluation of each analytic test function through the model interface, as the engine calls
// it: the per-run overhead of parsing the JSON input dominates, which is what a study of 10^7
// Ishigami runs costs beyond the engine itself.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "models/analytic/plugin.hpp"

namespace {

void BM_Ishigami(benchmark::State& state) {
    const auto model = sweep::models::make_ishigami_model();
    const nlohmann::json input = {{"x1", 0.3}, {"x2", -1.2}, {"x3", 2.5}};
    for (auto _ : state) benchmark::DoNotOptimize(model->run(input, {}));
}
BENCHMARK(BM_Ishigami);

void BM_SobolG(benchmark::State& state) {
    const auto model = sweep::models::make_sobol_g_model();
    const nlohmann::json input = {{"x1", 0.1}, {"x2", 0.2}, {"x3", 0.3}, {"x4", 0.4}, {"x5", 0.6}, {"x6", 0.7}};
    for (auto _ : state) benchmark::DoNotOptimize(model->run(input, {}));
}
BENCHMARK(BM_SobolG);

}  // namespace
