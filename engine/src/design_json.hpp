// The "saltelli" and "morris" axis kinds of a study file (sweep/design.hpp): their settings read
// and checked, their runs expanded into an axis.
#pragma once

#include <optional>

#include "axis_json.hpp"
#include "sweep/axes.hpp"
#include "sweep/input.hpp"

namespace sweep {

// `spec` is the object under "saltelli" or "morris". Throws InputError naming the setting.
// Refused before its values are laid out when its runs are more than `limit` allows.
Axis parse_design_axis(const InputView& spec, AxisDesign::Method method, const std::string& axis_pointer,
                       const AxisSizeLimit& limit);

// The design of a study document's saltelli or morris axis, read without expanding its runs (for
// `sweep analyze`); nullopt when the study has none. Throws InputError on a bad design.
std::optional<DesignSpec> find_design(const json& document);

}  // namespace sweep
