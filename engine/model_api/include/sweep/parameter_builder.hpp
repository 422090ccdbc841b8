// Building a model's parameter declarations (sweep::ParameterDecl) so that each reads as one line:
//
//   using namespace sweep::declare;
//   number("vehicle.wheelbase_in", "in").above(0).doc("distance the rear axle trails the front")
//   number("time_limit_s", "s").by_default(10.0).above(0).doc("time limit of the run")
//   integer("solver.max_passes").by_default(31).between(1, 10000).doc("passes per step")
//   string("profile.measured.format").by_default("auto").one_of({"auto", "csv", "hdf5"}).doc("file format")
//   object("vehicle").doc("two-axle vehicle")
//
// Without by_default() a parameter is required (or has no single default). at_least/above set an
// inclusive/exclusive minimum ("0 rejected": above(0)), at_most/below a maximum. A builder converts
// to a ParameterDecl wherever one is expected.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sweep/input.hpp"
#include "sweep/model.hpp"

namespace sweep::declare {

class ParameterBuilder {
public:
    ParameterBuilder(std::string path, ValueType type, std::string unit) {
        decl_.path = std::move(path);
        decl_.type = type;
        decl_.unit = std::move(unit);
    }

    ParameterBuilder& by_default(json value) { decl_.default_value = std::move(value); return *this; }
    ParameterBuilder& at_least(double min) { decl_.minimum = min; decl_.minimum_exclusive = false; return *this; }
    ParameterBuilder& above(double min) { decl_.minimum = min; decl_.minimum_exclusive = true; return *this; }
    ParameterBuilder& at_most(double max) { decl_.maximum = max; decl_.maximum_exclusive = false; return *this; }
    ParameterBuilder& below(double max) { decl_.maximum = max; decl_.maximum_exclusive = true; return *this; }
    ParameterBuilder& between(double min, double max) { return at_least(min).at_most(max); }
    // The bounds of a Range the model's input reader checks (sweep/input.hpp).
    ParameterBuilder& within(const Range& range) {
        decl_.minimum = range.min;
        decl_.maximum = range.max;
        decl_.minimum_exclusive = range.min_exclusive;
        decl_.maximum_exclusive = range.max_exclusive;
        return *this;
    }
    // The range the report was written for: outside it a value is accepted with a warning naming
    // `hint` (the likely slip, e.g. "1.95 looks like radians").
    ParameterBuilder& usually(double min, double max, std::string hint = "") {
        decl_.usual_minimum = min;
        decl_.usual_maximum = max;
        decl_.usual_hint = std::move(hint);
        return *this;
    }
    ParameterBuilder& one_of(std::vector<std::string> choices) { decl_.choices = std::move(choices); return *this; }
    ParameterBuilder& doc(std::string description) { decl_.description = std::move(description); return *this; }
    // A file the run reads (see ParameterDecl::is_file); relative names from the sibling `base_dir_key`.
    ParameterBuilder& input_file(std::string base_dir_key = "") {
        decl_.is_file = true;
        decl_.file_base_dir = std::move(base_dir_key);
        return *this;
    }

    const ParameterDecl& decl() const noexcept { return decl_; }
    operator ParameterDecl() const { return decl_; }  // NOLINT(google-explicit-constructor): reads as a declaration

private:
    ParameterDecl decl_;
};

// A number with its unit ("in", "lb/in", "1" for dimensionless).
inline ParameterBuilder number(std::string path, std::string unit) {
    return {std::move(path), ValueType::number, std::move(unit)};
}
// A count or an index; dimensionless unless a unit is given.
inline ParameterBuilder integer(std::string path, std::string unit = "1") {
    return {std::move(path), ValueType::integer, std::move(unit)};
}
inline ParameterBuilder boolean(std::string path) { return {std::move(path), ValueType::boolean, ""}; }
inline ParameterBuilder string(std::string path) { return {std::move(path), ValueType::string, ""}; }
inline ParameterBuilder object(std::string path) { return {std::move(path), ValueType::object, ""}; }
inline ParameterBuilder array(std::string path) { return {std::move(path), ValueType::array, ""}; }
// Any JSON value: a container the model's check() validates, or a value of more than one type.
inline ParameterBuilder any(std::string path) { return {std::move(path), ValueType::any, ""}; }

// For checks outside the engine's validator: an importer holding a legacy file's values to the
// ranges the model declares.

// The bounds of a declaration as a Range.
inline Range range_of(const ParameterDecl& d) {
    Range r;
    r.min = d.minimum;
    r.max = d.maximum;
    r.min_exclusive = d.minimum_exclusive;
    r.max_exclusive = d.maximum_exclusive;
    return r;
}

// The declaration of `path` ("vehicle.supports[].radius_in"); a missing one is a programming error.
inline const ParameterDecl& declaration(const std::vector<ParameterDecl>& decls, std::string_view path) {
    for (const auto& d : decls) {
        if (d.path == path) return d;
    }
    throw std::logic_error("no parameter declaration \"" + std::string(path) + "\"");
}

// "a number", "an integer", ... as the validator's messages name a declared type.
inline std::string type_name(ValueType type) {
    switch (type) {
    case ValueType::number: return "a number";
    case ValueType::integer: return "an integer";
    case ValueType::boolean: return "a boolean";
    case ValueType::string: return "a string";
    case ValueType::object: return "an object";
    case ValueType::array: return "an array";
    case ValueType::any: return "any value";
    }
    return "any value";
}

// What a declared number may be, in the validator's words: "a number > 0 mph", "an integer in [1, 2]".
inline std::string expected_value(const ParameterDecl& decl) {
    std::string text = type_name(decl.type);
    const std::string bounds = range_of(decl).describe();
    if (!bounds.empty()) text += " " + bounds;
    if (!decl.unit.empty() && decl.unit != "1") text += " " + decl.unit;
    return text;
}

// Why `value`, read as `name` (the legacy field, "EFFRAD(2)") into `where` (the parameter,
// "vehicle.supports[1].radius_in"), is outside the declared range, in the validator's words:
//   EFFRAD(2) = -14 out of range for "vehicle.supports[1].radius_in" (expected a number > 0 in)
// Nothing when it is inside.
inline std::optional<std::string> out_of_range(const ParameterDecl& decl, double value, std::string_view name,
                                               std::string_view where) {
    if (range_of(decl).contains(value)) return std::nullopt;
    std::string message(name);
    message += " = " + format_number(value) + " out of range for \"";
    message += where;
    message += "\" (expected " + expected_value(decl) + ")";
    return message;
}

}  // namespace sweep::declare
