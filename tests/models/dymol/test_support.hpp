// Helpers shared by the DYMOL tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "models/dymol/declarations.hpp"
#include "run_outputs.hpp"
#include "sweep/model.hpp"

namespace dymol_test {

inline std::filesystem::path data_dir() { return std::filesystem::path(SWEEP_TEST_DATA_DIR) / "dymol"; }

// Scalar outputs of a run by name.
inline std::map<std::string, double> scalars(const sweep::RunResult& r) {
    return sweep::testing::scalars(sweep::models::dymol::declared_outputs().decls, r);
}

// The reference truck of the reading notes on a flat road (no profile), as a model input.
inline nlohmann::json truck_input() {
    auto side = [](double load, double sk, double cs, double tk) {
        return nlohmann::json{{"static_load_lb", load},
                              {"suspension_stiffness_lb_per_in", sk},
                              {"suspension_damping_lb_s_per_in", cs},
                              {"tire_stiffness_lb_per_in", tk},
                              {"tire_damping_lb_s_per_in", 5.0}};
    };
    const nlohmann::json pave = {{"stiffness_lb_per_in", 1e5}, {"damping_lb_s_per_in", 100.0}, {"vibrating_weight_lb", 300.0}};
    return {{"title", "flat"},
            {"vehicle",
             {{"name", "TWO-AXLE SINGLE-UNIT TRUCK 26.2K"},
              {"wheelbase_in", 180.0},
              {"front", {{"track_width_in", 78.0}, {"assembly_weight_lb", 1200.0},
                         {"right", side(5200.0, 1500.0, 10.0, 4500.0)}, {"left", side(5000.0, 1600.0, 10.0, 4500.0)}}},
              {"rear", {{"track_width_in", 72.0}, {"assembly_weight_lb", 2000.0},
                        {"right", side(8200.0, 2500.0, 15.0, 5000.0)}, {"left", side(7800.0, 2400.0, 15.0, 5000.0)}}}}},
            {"pavement", {{"front", {{"right", pave}, {"left", pave}}}, {"rear", {{"right", pave}, {"left", pave}}}}},
            {"profile", {{"spacing_in", 0.5}, {"length_in", 750.0}}},
            {"speed_mph", 30.0},
            {"time_limit_s", 10.0},
            {"solver", {{"tolerance", 0.01}}}};
}

}  // namespace dymol_test
