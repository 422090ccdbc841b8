// What the obstacle model declares to the engine. The indices RunResult::set and SeriesValue take
// are handed back by the builders that declare each output and series (no positional enum).
#pragma once

#include <cstdint>
#include <vector>

#include "sweep/model.hpp"

namespace sweep::models::obstacle {

const std::vector<ParameterDecl>& declared_parameters();

struct Outputs {
    std::vector<OutputDecl> decls;
    std::uint32_t clrmin, foomax, foo, flag, hovals, avals, wvals, clrmin_location, clrmin_position, foomax_position, positions, step, max_forces_ssq, last_forces_ssq, forces_failed, max_moveb_ssq, weight;
};
const Outputs& declared_outputs();

struct SeriesOutputs {
    std::vector<SeriesDecl> decls;
    std::uint32_t x_cg, z_cg, pitch, clearance, fsum, ctf, fn_front, fn_rear, fn_trailer;
};
const SeriesOutputs& declared_series();

const std::vector<OutcomeDecl>& declared_outcomes();

}  // namespace sweep::models::obstacle
