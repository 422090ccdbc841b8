// The one place the train model's JSON input becomes a typed Problem (and is fully validated).
//
//   {
//     "car_types": { "tank-loaded": { "weight_kips": 85.5, ... }, "box-empty": { ... } },
//     "consist": [ "tank-loaded", { "type": "tank-loaded", "weight_kips": 90.0 }, "box-empty" ],
//     "impact_speed_mph": 12.0,
//     "impacted_car": 3,
//     "options": { "degrees_of_freedom": "lading", "truck_friction": "coulomb",
//                  "impacted_end_coupled": false },
//     "integration": { "t_start_s": 0, "t_end_s": 0.8, "step_s": 0.002, "accuracy": 0.1,
//                      "print_step_s": 0.004 }
//   }
//
// A consist entry is a car type name, or an object with an optional "type" and any per-car fields
// overriding that type (without "type" the object must give every required field).
#pragma once

#include <nlohmann/json.hpp>

#include "models/train/params.hpp"
#include "sweep/input.hpp"

namespace sweep::models::train {

// Throws sweep::InputError with a pointer relative to `input` and a message naming the car and
// field for bad car data.
Problem parse_problem(const nlohmann::json& input);
// The same, read through `root`: a view of the model's declarations (sweep/input_declarations.hpp),
// e.g. one that records what is read.
Problem parse_problem(const InputView& root);

// The option spellings (index = enum value - 1).
const std::vector<std::string>& dof_choices();
const std::vector<std::string>& truck_friction_choices();

}  // namespace sweep::models::train
