// Samples of the unit cube for the "sample" axis kind. Every value depends only on the method, n,
// the seed, the dimension and the sample index: never on threads, shards or run order.
//   uniform  independent U[0,1) from a counter-based SplitMix64 stream
//   lhs      Latin hypercube: dimension j puts sample k in stratum perm_j(k) of n, jittered inside it
//   sobol    plain (unscrambled) Sobol' sequence, Joe & Kuo (2008) direction numbers, up to 10
//            dimensions, the all-zero first point skipped; the seed is not used
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace sweep {

enum class SampleMethod { uniform, lhs, sobol };

inline constexpr std::size_t sobol_max_dimensions = 10;

// out[j][k]: dimension j of sample k, in [0, 1).
std::vector<std::vector<double>> unit_samples(SampleMethod method, std::size_t n, std::size_t dimensions, std::uint64_t seed);

// The n-th point (n >= 0, 0 is the origin) of dimension j of the Sobol' sequence.
double sobol_point(std::uint64_t n, std::size_t dimension);

}  // namespace sweep
