// The model input as JSON -> typed structs, with every check that does not need the physics.
// This is the only place the obstacle model sees JSON. Errors are sweep::InputError with a JSON
// pointer relative to the model input and a message naming the expected type or range.
//
// Input layout (all lengths in, forces lb, angles deg; see README.md "Input"):
//   { "vehicle": {...}, "terrain": {"rolling_resistance": {"front","rear","trailer"},
//     "friction": {...}}, "obstacle": {"height_in","approach_angle_deg","width_in"},
//     "grade_percent": 0, "options": {...} }
#pragma once

#include <nlohmann/json.hpp>

#include "models/obstacle/crossing.hpp"
#include "models/obstacle/options.hpp"
#include "models/obstacle/vehicle.hpp"
#include "sweep/input.hpp"

namespace sweep::models::obstacle {

struct RunInput {
    VehicleInput vehicle;
    Terrain terrain;
    Obstacle obstacle;  // height_in as given (>= 0); the ditch sign is applied by cross()
    double grade_percent = 0.0;
    Options options;
};

RunInput parse_input(const nlohmann::json& input);
// The same, read through `root`: a view of the model's declarations (sweep/input_declarations.hpp),
// e.g. one that records what is read.
RunInput parse_input(const InputView& root);

}  // namespace sweep::models::obstacle
