// What the DYMOL model declares to the engine: every input path, every output and series.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "models/dymol/params.hpp"
#include "sweep/model.hpp"

namespace sweep::models::dymol {

const std::vector<ParameterDecl>& declared_parameters();

// The indices RunResult::set and SeriesValue take, handed back by the builders that declare them.
struct Outputs {
    std::vector<OutputDecl> decls;
    std::array<std::uint32_t, wheel_count> peak_load, min_load, peak_time, load_coefficient, liftoff_steps;
    std::uint32_t maysmeter, steps, output_steps, max_passes, mean_passes, convergence_failures, time_step;
};
const Outputs& declared_outputs();

struct SeriesOutputs {
    std::vector<SeriesDecl> decls;
    std::uint32_t time, distance;
    std::array<std::uint32_t, wheel_count> excitation, load;
    std::uint32_t maysmeter;
};
const SeriesOutputs& declared_series();

}  // namespace sweep::models::dymol
