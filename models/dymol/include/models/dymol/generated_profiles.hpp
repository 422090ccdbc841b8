// The generated profiles of DYMOL: the grade crossing (FUNCTION XBUMP) and sine bumps (FUNCTION
// FBUMP), evaluated at profile point g, i.e. at distance x = g * spacing (in). Heights in inches,
// positive up.
#pragma once

#include "models/dymol/params.hpp"

namespace sweep::models::dymol {

// XBUMP: 0 up to A1; first ramp [A1, A1+B1] closed at both ends; every later segment (a, b].
double crossing_height_in(const Crossing& crossing, double x_in);

// FBUMP: height * sin(6.28318 * (x - x1) / width) on [x1, x1 + width] for x1 = start + k*spacing,
// k = 0..count-1; a later bump overrides an earlier one where they touch. Zero when width = 0,
// start <= 0 or count = 0 (the listing's early returns).
double bump_height_in(const Bumps& bumps, double x_in);

}  // namespace sweep::models::dymol
