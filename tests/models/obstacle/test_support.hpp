// Shared helpers of the obstacle tests: the shipped vehicles and hand-built ones.
#pragma once

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "models/obstacle/input.hpp"
#include "models/obstacle/vehicle.hpp"

namespace obstacle_test {

inline nlohmann::json load_json(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    return nlohmann::json::parse(in);
}

inline nlohmann::json vehicle_json(const std::string& name) {
    return load_json(std::string(SWEEP_CONFIG_DIR) + "/vehicles/" + name + ".json");
}

inline nlohmann::json run_input(const nlohmann::json& vehicle, double height, double angle, double width) {
    return {{"vehicle", vehicle},
            {"obstacle", {{"height_in", height}, {"approach_angle_deg", angle}, {"width_in", width}}}};
}

inline sweep::models::obstacle::VehicleInput vehicle_input(const std::string& name) {
    nlohmann::json in = run_input(vehicle_json(name), 1.0, 150.0, 1.0);
    return sweep::models::obstacle::parse_input(in).vehicle;
}

// A two-axle wheeled vehicle with a flat bottom at 10 in: radius 14 in, axles at x 100 and 20 in,
// loads 1000/1000 lb, hitch at 18 in.
inline sweep::models::obstacle::VehicleInput simple_wheeled() {
    sweep::models::obstacle::VehicleInput v;
    v.title = "test jeep";
    v.hitch_height_in = 18.0;
    v.cg_height_in = 24.0;
    v.supports[0] = {"front", 100.0, 14.0, 1000.0, std::nullopt, {true, false}, {true, false}};
    v.supports[1] = {"rear", 20.0, 14.0, 1000.0, std::nullopt, {true, false}, {true, false}};
    v.bottom_profile = {{120.0, 10.0}, {0.0, 10.0}};
    return v;
}

}  // namespace obstacle_test
