// Samples of the unit cube for the "sample" axis kind. Every value depends only on the method, n,
// the seed, the dimension and the sample index: never on threads, shards or run order.
//   uniform  independent U[0,1) from a counter-based SplitMix64 stream
//   lhs      Latin hypercube: dimension j puts sample k in stratum perm_j(k) of n, jittered inside it
//   sobol    plain (unscrambled) Sobol' sequence, Joe & Kuo (2008) direction numbers, up to 32
//            dimensions, the all-zero first point skipped; the seed is not used
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace sweep {

enum class SampleMethod { uniform, lhs, sobol };

inline constexpr std::size_t sobol_max_dimensions = 32;

// out[j][k]: dimension j of sample k, in [0, 1).
std::vector<std::vector<double>> unit_samples(SampleMethod method, std::size_t n, std::size_t dimensions, std::uint64_t seed);

// The n-th point (n >= 0, 0 is the origin) of dimension j of the Sobol' sequence.
double sobol_point(std::uint64_t n, std::size_t dimension);
// The same point as a 32-bit fraction (x = bits / 2^32): what a digital shift XORs.
std::uint32_t sobol_bits(std::uint64_t n, std::size_t dimension);

// 64 random bits, and a U[0,1) number (53 of them), that are a pure function of (seed, stream,
// index): a counter-based SplitMix64 stream, the same at any thread count or run order.
std::uint64_t counter_bits(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);
double counter_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

}  // namespace sweep
