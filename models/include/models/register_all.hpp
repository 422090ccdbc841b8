#pragma once

#include <memory>
#include <vector>

#include "sweep/model.hpp"

namespace sweep::models {

// Every model built into this binary, in a fixed order.
std::vector<std::shared_ptr<const Model>> all_models();

}  // namespace sweep::models
