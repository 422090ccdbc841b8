// A test-only model with a closed-form answer: the damped linear oscillator
//   m x'' + c x' + k x = 0,  x(0) = x0, x'(0) = 0,  c = 2 zeta sqrt(k m).
// It exercises every engine feature (indexed outputs, series, string and object parameters,
// failures, timeouts) without any physics model. Units: SI.
#pragma once

#include <memory>

#include "sweep/model.hpp"

namespace sweep::models {

std::shared_ptr<const Model> make_oscillator_model();

}  // namespace sweep::models
