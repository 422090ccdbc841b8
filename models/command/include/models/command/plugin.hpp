// Entry point the model registry calls: the `command` model (any simulator executable).
#pragma once

#include <memory>

#include "sweep/model.hpp"

namespace sweep::models {

std::shared_ptr<const sweep::Model> make_command_model();

}  // namespace sweep::models
