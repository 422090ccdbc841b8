// One axis object of a study file ({"param", "values"|"range"|"linspace"}, {"zip"}, {"cases"},
// {"sample"}, {"saltelli"}, {"morris"}) read into an Axis with its values laid out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "sweep/axes.hpp"
#include "sweep/input.hpp"

namespace sweep {

// How many values one axis may lay out. An axis's values are materialised when the study is read,
// before the runs are counted, so a typo such as "num": 1e8 would otherwise take gigabytes before
// the study's run limit refused it: an axis is refused as soon as its count is known, against
// the study's "max_runs" (or, with --force, the absolute cap of 1e8 values).
struct AxisSizeLimit {
    std::uint64_t max_values = 0;
    bool forced = false;  // --force: max_values is the absolute cap, not the study's limit

    // Throws InputError at `view`/`key` when `count` values are too many.
    void check(const InputView& view, std::string_view key, double count) const;
};

constexpr std::uint64_t max_axis_values = 100'000'000;

// Throws InputError naming the axis's pointer and key.
Axis parse_axis(const InputView& view, std::size_t index, const AxisSizeLimit& limit);

}  // namespace sweep
