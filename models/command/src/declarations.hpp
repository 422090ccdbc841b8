// What the `command` model declares: the generic list `sweep models command` shows, and the one a
// study gets from its own `base` (its declared outputs, its top-level input keys).
#pragma once

#include <vector>

#include "sweep/model.hpp"

namespace sweep::models::command {

// "command" and its fields, as documentation (the model's check() reads them).
std::vector<ParameterDecl> command_parameters();
// The same, built once: what the model reads "command" through (spec.hpp, command_view).
const std::vector<ParameterDecl>& declared_command_parameters();

// command_parameters() plus one open declaration for each other top-level key of `base`.
std::vector<ParameterDecl> study_parameters(const json& base);

}  // namespace sweep::models::command
