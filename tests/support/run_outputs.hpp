// A run's scalar outputs by their declared name, for tests that run a model directly.
#pragma once

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sweep/model.hpp"

namespace sweep::testing {

// The value of output `name` (an indexed output: at `index`, 1-based), NaN when the run has none.
inline double scalar(const Model& model, const RunResult& r, std::string_view name, int index = -1) {
    for (const auto& s : r.scalars) {
        if (model.outputs().at(s.output).name == name && s.index == index) return s.value;
    }
    return std::nan("");
}

// The same, but a missing output is a test failure (thrown), not a NaN that could pass a check.
inline double required_scalar(const Model& model, const RunResult& r, std::string_view name, int index = -1) {
    for (const auto& s : r.scalars) {
        if (model.outputs().at(s.output).name == name && s.index == index) return s.value;
    }
    throw std::runtime_error("no output " + std::string(name));
}

// Every scalar that is not indexed, by name.
inline std::map<std::string, double> scalars(const std::vector<OutputDecl>& outputs, const RunResult& r) {
    std::map<std::string, double> out;
    for (const auto& s : r.scalars) {
        if (s.index < 0) out[outputs.at(s.output).name] = s.value;
    }
    return out;
}

}  // namespace sweep::testing
