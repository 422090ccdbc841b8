// Entry point the model registry calls: the `train` model (Yin 1980 train action model).
#pragma once

#include <memory>

#include "sweep/model.hpp"

namespace sweep::models {

std::shared_ptr<const sweep::Model> make_train_model();

}  // namespace sweep::models
