// The DYMOL model as the engine sees it.
#pragma once

#include <memory>

#include "sweep/model.hpp"

namespace sweep::models {

std::shared_ptr<const sweep::Model> make_dymol_model();

}  // namespace sweep::models
