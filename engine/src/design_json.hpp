// The "saltelli" and "morris" axis kinds of a study file (sweep/design.hpp): their settings read
// and checked, their runs expanded into an axis.
#pragma once

#include <optional>

#include "sweep/axes.hpp"
#include "sweep/input.hpp"

namespace sweep {

// `spec` is the object under "saltelli" or "morris". Throws InputError naming the setting.
Axis parse_design_axis(const InputView& spec, AxisDesign::Method method, const std::string& axis_pointer);

// The design of a study document's saltelli or morris axis, read without expanding its runs (for
// `sweep analyze`); nullopt when the study has none. Throws InputError on a bad design.
std::optional<DesignSpec> find_design(const json& document);

}  // namespace sweep
