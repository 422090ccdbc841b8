// Entry points the model registry calls: the analytic test functions `ishigami` and `sobol_g`.
#pragma once

#include <memory>

#include "sweep/model.hpp"

namespace sweep::models {

std::shared_ptr<const sweep::Model> make_ishigami_model();
std::shared_ptr<const sweep::Model> make_sobol_g_model();

}  // namespace sweep::models
