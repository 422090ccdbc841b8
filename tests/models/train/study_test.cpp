// The example studies under configs/ run as the engine would run them: loaded with $refs inlined,
// validated against the model's declarations, expanded, checked and run point by point.
#include <gtest/gtest.h>

#include "run_outputs.hpp"

#include <map>

#include "models/train/importer.hpp"
#include "models/train/plugin.hpp"
#include "sweep/study.hpp"
#include "sweep/validate.hpp"

namespace {

const std::string configs = SWEEP_SOURCE_DIR "/configs";

using sweep::testing::scalar;

TEST(TrainStudies, ImpactSpeedConsistStudyRunsEveryPoint) {
    const auto model = sweep::models::make_train_model();
    const sweep::Study study = sweep::load_study(configs + "/train-impact-speed-consist.json");
    const sweep::RunPlan plan = sweep::validate_study(study, *model);
    ASSERT_EQ(plan.run_count(), 13u * 4u * 2u);  // 2..14 mph x 4 consists x IC = 0, 1
    // peak buff force of the impacted coupler per (consist case, IC), by speed
    std::map<std::pair<std::size_t, std::size_t>, std::vector<double>> peaks;
    for (std::uint64_t id = 0; id < plan.run_count(); ++id) {
        const auto input = plan.input(id);
        model->check(input);
        const sweep::RunResult r = model->run(input, sweep::RunContext{});
        ASSERT_TRUE(r.ok()) << "run " << id << ": " << r.message;
        const auto idx = plan.indices(id);
        peaks[{idx[1], idx[2]}].push_back(scalar(*model, r, "impacted_coupler_peak_buff_force_kips"));
    }
    for (const auto& [key, by_speed] : peaks) {
        ASSERT_EQ(by_speed.size(), 13u);
        for (double p : by_speed) EXPECT_LT(p, 0.0);  // every impact compresses the impacted coupler
        // Harder impacts load the coupler more: 14 mph well above 2 mph for every consist.
        EXPECT_LT(by_speed.back(), 2.0 * by_speed.front()) << "case " << key.first << ", IC " << key.second;
    }
}

TEST(TrainStudies, Figure8StudyReproducesTheImportedDeck) {
    const auto model = sweep::models::make_train_model();
    const sweep::Study study = sweep::load_study(configs + "/train-figure8-sample.json");
    const sweep::RunPlan plan = sweep::validate_study(study, *model);
    ASSERT_EQ(plan.run_count(), 1u);
    const auto imported = sweep::models::train::import_deck(SWEEP_SOURCE_DIR "/tests/data/train/figure8_deck.dat");
    sweep::RunContext context;
    context.want_series = true;
    const sweep::RunResult from_config = model->run(plan.input(0), context);
    const sweep::RunResult from_deck = model->run(imported.at("base"), context);
    ASSERT_TRUE(from_config.ok()) << from_config.message;
    ASSERT_TRUE(from_deck.ok()) << from_deck.message;
    ASSERT_EQ(from_config.scalars.size(), from_deck.scalars.size());
    for (std::size_t k = 0; k < from_config.scalars.size(); ++k) {
        const auto& a = from_config.scalars[k];
        const auto& b = from_deck.scalars[k];
        EXPECT_EQ(a.output, b.output);
        EXPECT_EQ(a.index, b.index);
        if (!(std::isnan(a.value) && std::isnan(b.value))) {
            EXPECT_EQ(a.value, b.value) << model->outputs()[a.output].name;
        }
    }
    ASSERT_EQ(from_config.series.size(), from_deck.series.size());
    for (std::size_t k = 0; k < from_config.series.size(); ++k) {
        EXPECT_EQ(from_config.series[k].values, from_deck.series[k].values);
    }
}

TEST(TrainStudies, PerPositionAxesSwapCarTypesAndOverrideOneCar) {
    // A consist position swept by car type name, another by an object with a per-car override.
    const std::string text = R"({
      "name": "per-position", "model": "train",
      "base": {
        "car_types": {"tank-loaded": {"$ref": "cars/train-tank-car-loaded.json"},
                      "box-empty": {"$ref": "cars/train-box-car-empty.json"}},
        "consist": ["tank-loaded", "tank-loaded", "box-empty"],
        "impact_speed_mph": 8.0, "impacted_car": 3, "integration": {"t_end_s": 0.1}
      },
      "axes": [
        {"param": "consist[2]", "values": ["box-empty", "tank-loaded"]},
        {"param": "consist[0]", "values": ["tank-loaded", {"type": "tank-loaded", "weight_kips": 100.0}]}
      ]
    })";
    const auto model = sweep::models::make_train_model();
    const sweep::Study study = sweep::parse_study(text, configs + "/per-position.json");
    const sweep::RunPlan plan = sweep::validate_study(study, *model);
    ASSERT_EQ(plan.run_count(), 4u);
    std::vector<double> peaks;
    for (std::uint64_t id = 0; id < plan.run_count(); ++id) {
        const sweep::RunResult r = model->run(plan.input(id), sweep::RunContext{});
        ASSERT_TRUE(r.ok()) << r.message;
        peaks.push_back(scalar(*model, r, "impacted_coupler_peak_buff_force_kips"));
    }
    EXPECT_NE(peaks[0], peaks[2]);  // a standing loaded tank car is not an empty box car
    EXPECT_NE(peaks[0], peaks[1]);  // the heavier first car changes the impact
}

TEST(TrainStudies, RunsAreDeterministic) {
    const auto model = sweep::models::make_train_model();
    const sweep::Study study = sweep::load_study(configs + "/train-impact-speed-consist.json");
    const sweep::RunPlan plan = sweep::validate_study(study, *model);
    const auto input = plan.input(plan.run_count() - 1);
    const auto a = model->run(input, sweep::RunContext{});
    const auto b = model->run(input, sweep::RunContext{});
    ASSERT_EQ(a.scalars.size(), b.scalars.size());
    for (std::size_t k = 0; k < a.scalars.size(); ++k) {
        if (!std::isnan(a.scalars[k].value)) {
            EXPECT_EQ(a.scalars[k].value, b.scalars[k].value);
        }
    }
}

}  // namespace
