// The /runs column schema of a study (ids, swept parameters, outputs) and how each column's value
// is derived for a row. Shared by the part writer and the assembler.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "h5.hpp"
#include "sweep/axes.hpp"
#include "sweep/model.hpp"
#include "sweep/results.hpp"

namespace sweep::columns {

enum class Source { run_id, point_hash, status, wall_s, param, case_index, case_label, output };

struct Spec {
    std::string name;
    h5::Type type = h5::Type::f64;
    Source source = Source::output;
    std::string units, role, description;
    std::size_t axis = 0;       // param and case columns
    std::size_t param = 0;      // param columns
    std::uint32_t output = 0;   // output columns
    std::int32_t index = -1;    // indexed outputs
};

// run_id, point_hash, status, wall_s, every swept parameter, every non-indexed output.
std::vector<Spec> fixed(const Model& model, const RunPlan& plan);
Spec output(const Model& model, std::uint32_t output, std::int32_t index);  // throws on an undeclared output
// (output, index) of a stored column of model outputs, if it is one of this model's.
std::optional<std::pair<std::uint32_t, std::int32_t>> output_of(const Model& model, const std::string& column);

// Values of a plan-derived column (ids and parameters) for the given run_ids.
std::vector<double> param_numbers(const Spec& spec, const RunPlan& plan, const std::vector<std::uint64_t>& run_ids);
std::vector<std::int64_t> param_integers(const Spec& spec, const RunPlan& plan, const std::vector<std::uint64_t>& run_ids);
std::vector<std::int8_t> param_flags(const Spec& spec, const RunPlan& plan, const std::vector<std::uint64_t>& run_ids);
std::vector<std::int64_t> case_indices(const Spec& spec, const RunPlan& plan, const std::vector<std::uint64_t>& run_ids);
std::vector<std::string> param_strings(const Spec& spec, const RunPlan& plan, const std::vector<std::uint64_t>& run_ids);

// An integer output's cells as stored: NaN or an infinity (no value; flagged) as h5::missing_integer. The runner has made
// sure every other value is a whole number in the int64 range (runner.cpp, check_integers).
std::vector<std::int64_t> integers_of(const std::vector<double>& values);

// units, role, description; and an integer output's missing_value.
void write_attrs(hid_t dataset, const Spec& spec);
void write_attrs(hid_t dataset, h5::Type type, const std::string& units, const std::string& role, const std::string& description);
h5::Type type_of(hid_t dataset);  // the h5::Type a stored column has

}  // namespace sweep::columns
