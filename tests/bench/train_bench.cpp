// One 0.8 s run of the Figure 8 consist (five loaded tank cars at 12 mph striking a standing empty
// box car, IJK = 2) through the model interface, as the engine calls it.
#include <benchmark/benchmark.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "models/train/plugin.hpp"

namespace {

nlohmann::json read_json(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

nlohmann::json six_car_input() {
    const std::string cars = SWEEP_SOURCE_DIR "/configs/cars/";
    return {{"car_types",
             {{"tank-loaded", read_json(cars + "train-tank-car-loaded.json")},
              {"box-empty", read_json(cars + "train-box-car-empty.json")}}},
            {"consist", {"tank-loaded", "tank-loaded", "tank-loaded", "tank-loaded", "tank-loaded", "box-empty"}},
            {"impact_speed_mph", 12.0},
            {"impacted_car", 6},
            {"options", {{"degrees_of_freedom", "lading"}, {"truck_friction", "coulomb"}, {"impacted_end_coupled", false}}},
            {"integration", {{"t_start_s", 0.0}, {"t_end_s", 0.8}, {"step_s", 0.002}, {"accuracy", 0.1}, {"print_step_s", 0.004}}}};
}

void BM_TrainSixCars12Mph(benchmark::State& state) {
    const auto model = sweep::models::make_train_model();
    const auto input = six_car_input();
    const sweep::RunContext context;
    for (auto _ : state) {
        auto result = model->run(input, context);
        if (!result.ok()) state.SkipWithError(result.message.c_str());
        benchmark::DoNotOptimize(result);
    }
}
BENCHMARK(BM_TrainSixCars12Mph)->Unit(benchmark::kMicrosecond);

}  // namespace
