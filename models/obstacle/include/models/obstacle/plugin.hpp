// The obstacle model (NRMM OBS78B obstacle crossing) as a sweep::Model.
#pragma once

#include <memory>

#include "sweep/model.hpp"

namespace sweep::models {

std::shared_ptr<const sweep::Model> make_obstacle_model();

}  // namespace sweep::models
