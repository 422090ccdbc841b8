// Google Benchmark of one DYMOL run: the 30 mph grade-crossing reference case (1498 steps), read from
// its card deck once and run through the model as the engine would (JSON in, RunResult out).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "models/dymol/importer.hpp"
#include "models/dymol/plugin.hpp"

namespace {

const nlohmann::json& crossing_input() {
    static const nlohmann::json input =
        sweep::models::dymol::deck_study(std::filesystem::path(SWEEP_SOURCE_DIR) / "tests/data/dymol/crossing_30mph_deck.dat")
            .at("base");
    return input;
}

void BM_DymolCrossing30mph(benchmark::State& state) {
    const auto model = sweep::models::make_dymol_model();
    const auto& input = crossing_input();
    sweep::RunContext context;
    context.want_series = state.range(0) != 0;
    for (auto _ : state) {
        auto result = model->run(input, context);
        if (!result.ok()) state.SkipWithError(result.message.c_str());
        benchmark::DoNotOptimize(result);
    }
    state.SetLabel(context.want_series ? "with series" : "scalars only");
}
BENCHMARK(BM_DymolCrossing30mph)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
