// Range and linspace axes on the decimal grid the user typed: `0..1 step 0.1` holds the doubles
// nearest to 0, 0.1, 0.2, 0.3, ... (float("0.3")), not the accumulated 0.30000000000000004.
//
// How: each of start, stop and step is read as the shortest decimal that converts back to the same
// double (for a literal of up to 15 significant digits, the literal itself; nlohmann-json keeps
// only the double, and this recovers what was typed). Value k is then computed exactly in decimal
// (integers scaled by a common power of ten: start + k * step, or start + k * (stop - start) /
// (num - 1) for linspace, a fraction expanded far enough to round correctly) and converted once to
// the nearest double. Inputs too far apart in scale for 128-bit integers use the binary formula.
#pragma once

#include <cstdint>
#include <optional>

namespace sweep::decimal_grid {

__extension__ typedef __int128 Int;  // a GCC/Clang extension: exact decimal mantissas times k

// start + k * step (range) or start + k * (stop - start) / intervals (linspace, intervals = num - 1)
// on the decimal grid. make() gives nothing when the decimals do not fit 128-bit integers.
class Grid {
public:
    static std::optional<Grid> range(double start, double step);
    static std::optional<Grid> linspace(double start, double stop, std::uint64_t intervals);
    std::optional<double> value(std::uint64_t k) const;

private:
    Int base_ = 0, slope_ = 0, denominator_ = 1;  // value k = (base + k * slope) / denominator * 10^exponent
    int exponent_ = 0;
};

}  // namespace sweep::decimal_grid
