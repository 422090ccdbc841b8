// Placeholders in argv, env values and input templates: "{input_file}", "{workdir}", "{name}" and
// any value of the run's input by its dotted path ("{vehicle.mass_kg}", "{cars.0.weight_kips}").
// "{{" and "}}" stand for literal braces; a brace not opening "{identifier}" is kept as it is.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "sweep/model.hpp"

namespace sweep::models::command {

// The text of `key`, or nullopt when nothing has that name.
using Lookup = std::function<std::optional<std::string>(const std::string& key)>;

// Throws std::invalid_argument "unknown placeholder {key}" for a name `lookup` does not know.
std::string render(const std::string& text, const Lookup& lookup);

// A value of `input` by dotted path (numbers as the shortest text that reads back to the same
// double, strings without quotes, objects and arrays as JSON); nullopt when the path is absent.
std::optional<std::string> value_text(const json& input, const std::string& dotted_path);

}  // namespace sweep::models::command
