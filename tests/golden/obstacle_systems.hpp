// Real OBS78B systems for the solver comparison: the FORCES solve and MOVEB's first solve at chosen
// positions of a crossing, rebuilt from the model's own functions.
//
// The crossing loop of cross() is walked again here (FORCES and MOVEB as the model calls them), and
// at the chosen positions the system each EQSOL call solves is rebuilt: FORCES from force_setup() and
// force_residuals() with the listing's starting values and power-of-ten scaling; MOVEB's first pass
// (every bogie on both wheels) as ELEVAT over wheel3(). The rebuilt system is checked against the
// model: EQSOL on it must give the very point and call count the model's own solve gave.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "models/obstacle/eqsol.hpp"
#include "models/obstacle/geometry.hpp"
#include "models/obstacle/options.hpp"

namespace golden {

using Residual = std::function<void(const sweep::models::obstacle::SmallVector&, sweep::models::obstacle::SmallVector&)>;

struct ObstacleSystem {
    std::string name;  // e.g. "m151 15.75/142/29.88 legacy: FORCES at position 30"
    Residual residual;
    sweep::models::obstacle::SmallVector x0;
    sweep::models::obstacle::EqsolSettings settings;
    // The model's own solve of it: its point (FORCES: EQSOL's x; MOVEB: the CG and pitch after a
    // one-pass MOVEB) and its EQSOL call count.
    sweep::models::obstacle::SmallVector model_x;
    int model_calls = 0;
    bool model_x_known = true;  // false for a MOVEB that re-solved (bogie or spridler state change)
    // Whether the walk's position (CG x', z', pitch) has the bits of cross()'s history there: the
    // walk is the model's crossing (cross() keeps memos; the walk calls FORCES and MOVEB without).
    bool on_the_models_path = false;
};

// The systems of the crossing of `vehicle` (configs/vehicles/<vehicle>.json) over `obstacle` (height
// as in the input: >= 0) on level ground, at the 1-based `positions`.
std::vector<ObstacleSystem> crossing_systems(const std::string& vehicle, const sweep::models::obstacle::Obstacle& obstacle,
                                             sweep::models::obstacle::ToleranceMode tolerance, const std::vector<int>& positions);

}  // namespace golden
