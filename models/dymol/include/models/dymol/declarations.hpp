// What the DYMOL model declares to the engine: every input path, every output and series.
#pragma once

#include <cstdint>
#include <vector>

#include "models/dymol/params.hpp"
#include "sweep/model.hpp"

namespace sweep::models::dymol {

const std::vector<ParameterDecl>& parameter_declarations();
const std::vector<OutputDecl>& output_declarations();
const std::vector<SeriesDecl>& series_declarations();

// Output column indices (into output_declarations()).
namespace out {
inline constexpr std::uint32_t per_wheel = 5;  // peak, min, peak time, coefficient, lift-off steps
inline constexpr std::uint32_t peak_load(std::size_t w) { return static_cast<std::uint32_t>(w) * per_wheel + 0; }
inline constexpr std::uint32_t min_load(std::size_t w) { return static_cast<std::uint32_t>(w) * per_wheel + 1; }
inline constexpr std::uint32_t peak_time(std::size_t w) { return static_cast<std::uint32_t>(w) * per_wheel + 2; }
inline constexpr std::uint32_t load_coefficient(std::size_t w) { return static_cast<std::uint32_t>(w) * per_wheel + 3; }
inline constexpr std::uint32_t liftoff_steps(std::size_t w) { return static_cast<std::uint32_t>(w) * per_wheel + 4; }
inline constexpr std::uint32_t maysmeter = 4 * per_wheel;
inline constexpr std::uint32_t steps = maysmeter + 1;
inline constexpr std::uint32_t output_steps = maysmeter + 2;
inline constexpr std::uint32_t max_passes = maysmeter + 3;
inline constexpr std::uint32_t mean_passes = maysmeter + 4;
inline constexpr std::uint32_t convergence_failures = maysmeter + 5;
inline constexpr std::uint32_t time_step = maysmeter + 6;
}  // namespace out

// Series indices (into series_declarations()).
namespace ser {
inline constexpr std::uint32_t time = 0;
inline constexpr std::uint32_t distance = 1;
inline constexpr std::uint32_t excitation(std::size_t w) { return 2 + static_cast<std::uint32_t>(w); }
inline constexpr std::uint32_t load(std::size_t w) { return 6 + static_cast<std::uint32_t>(w); }
inline constexpr std::uint32_t maysmeter = 10;
}  // namespace ser

}  // namespace sweep::models::dymol
