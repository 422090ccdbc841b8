// Sensitivity designs as axis kinds: the runs a Sobol' (Saltelli) or Morris analysis needs, laid
// out in blocks of consecutive axis indices so `sweep analyze` can stream them. Every value is a
// pure function of the design's settings and the index (never of threads, shards or run order).
//
//   saltelli  block j (j < n) is A, AB_1..AB_D, [BA_1..BA_D with second_order], B, where A and B
//             are points j+1 of a Sobol' sequence in 2D dimensions (A: dimensions 0..D-1, B:
//             D..2D-1), AB_i is A with input i from B and BA_i is B with input i from A. A seed
//             adds a random digital shift (XOR) per dimension; without one the sequence is plain.
//   morris    block r (r < trajectories) is a trajectory of D+1 points on a grid of `levels`
//             levels per input: a random start, then each input in a random order moved once by
//             delta = levels / (2 (levels - 1)) of its range (up from the lower half of the grid,
//             down from the upper half), Morris (1991).
// Inputs are uniform on [low, high].
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sweep/distribution.hpp"

namespace sweep {

struct AxisDesign {
    enum class Method { saltelli, morris };

    Method method = Method::saltelli;
    std::vector<std::string> params;            // input names, in name order (as the study JSON holds them)
    std::vector<Distribution> distributions;  // per input: the quantile function of its unit values
    std::size_t blocks = 0;                     // n (saltelli) or trajectories (morris)
    bool second_order = false;                  // saltelli: BA_i rows too
    unsigned levels = 0;                        // morris
    std::vector<std::uint8_t> moved;            // morris: moved[r * (D+1) + s] = input moved at step s >= 1

    std::size_t dimensions() const { return params.size(); }
    std::size_t runs_per_block() const;
    std::size_t block(std::size_t index) const { return index / runs_per_block(); }
    std::size_t position(std::size_t index) const { return index % runs_per_block(); }
    // "A", "B", "AB_i", "BA_i" (saltelli), "base", "move_i" (morris); i counts from 1 in `params`.
    std::string matrix(std::size_t index) const;
    // saltelli: which input a row's position replaces (AB_i, BA_i), -1 for A and B.
    int saltelli_input(std::size_t position) const;
    bool is_a(std::size_t position) const { return position == 0; }
    bool is_b(std::size_t position) const { return position + 1 == runs_per_block(); }
    bool is_ba(std::size_t position) const { return second_order && position > dimensions() && !is_b(position); }
    // morris: the grid step in unit-cube coordinates.
    double delta() const { return static_cast<double>(levels) / (2.0 * static_cast<double>(levels - 1)); }
};

// The unit-cube values (in [0, 1]) of a design, unit[d][k] for input d and axis index k, and the
// design's bookkeeping (moved inputs for morris).
struct DesignSettings {
    AxisDesign::Method method = AxisDesign::Method::saltelli;
    std::size_t blocks = 0;
    std::uint64_t seed = 0;
    bool seeded = false;  // saltelli: digital shift
    bool second_order = false;
    unsigned levels = 4;
};
std::vector<std::vector<double>> design_unit_values(const DesignSettings& settings, AxisDesign& design);

// Morris trajectory r: each step moves `input` by direction * delta; `start`, when given, gets
// the grid levels (0..levels-1) of the trajectory's first point. What morris_values lays out and
// what `sweep analyze morris` reads back, without the whole design in memory.
struct MorrisStep {
    std::size_t input = 0;
    int direction = 1;
};
std::vector<MorrisStep> morris_steps(const DesignSettings& settings, std::size_t dimensions, std::size_t r,
                                     std::vector<unsigned>* start = nullptr);

// A design's settings as a study file gives them (design_json.cpp reads them).
struct DesignSpec {
    DesignSettings settings;
    AxisDesign design;  // without `moved`
    std::size_t axis = 0;
};

}  // namespace sweep
