#include "columns.hpp"

#include <algorithm>
#include <cmath>

#include "sweep/study.hpp"
#include "sweep/validate.hpp"

namespace sweep::columns {

namespace {

// As typed: booleans as booleans, integers of a parameter declared integer as integers, other
// numbers as doubles, anything else (strings, lists, objects) as text.
h5::Type param_type(const AxisParam& param, const ParameterDecl* decl) {
    const auto& v = param.values;
    if (std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_boolean(); })) return h5::Type::b8;
    if (!std::all_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); })) return h5::Type::str;
    const bool integral = std::all_of(v.begin(), v.end(), [](const json& x) {
        return x.is_number_integer() || (std::abs(x.get<double>()) < 9e15 && x.get<double>() == std::trunc(x.get<double>()));
    });
    return decl && decl->type == ValueType::integer && integral ? h5::Type::i64 : h5::Type::f64;
}

// design.block and design.matrix: which block of a saltelli or morris design a run is in and its
// place there (sweep/design.hpp), derived from the axis index like a case column.
void add_design_columns(const Axis& axis, std::size_t a, std::vector<Spec>& specs) {
    std::string order;
    for (std::size_t d = 0; d < axis.design->dimensions(); ++d) order += (d ? ", " : "") + std::to_string(d + 1) + " " + axis.design->params[d];
    const bool saltelli = axis.kind == Axis::Kind::saltelli;
    Spec block{"design.block", h5::Type::i64, Source::case_index, "1", "design",
               saltelli ? "Saltelli block j of " + axis.pointer + ": the rows of sample j of A and B" : "Morris trajectory of " + axis.pointer};
    Spec matrix{"design.matrix", h5::Type::str, Source::case_label, "", "design",
                saltelli ? "A, B, AB_i (A with input i from B) or BA_i (B with input i from A); inputs: " + order
                         : "base (the trajectory's start) or move_i (input i moved by delta from the previous row); inputs: " + order};
    block.axis = a;
    matrix.axis = a;
    specs.push_back(block);
    specs.push_back(matrix);
}

}  // namespace

std::vector<Spec> fixed(const Model& model, const RunPlan& plan) {
    std::vector<Spec> specs = {
        {"run_id", h5::Type::i64, Source::run_id, "1", "id", "index of the run in the study (first axis slowest)"},
        {"point_hash", h5::Type::u64, Source::point_hash, "1", "id", "FNV-1a 64 of the canonical JSON of the run's swept values"},
        {"status", h5::Type::i8, Source::status, "1", "status", "0 ok, 1 failed, 2 not run, 3 flagged (completed, not reliable); reasons of 1 and 3 in /failures"},
        {"wall_s", h5::Type::f64, Source::wall_s, "s", "timing", "wall-clock time of the model's run() (input building excluded)"},
    };
    for (std::size_t a = 0; a < plan.axes().size(); ++a) {
        const auto& axis = plan.axes()[a];
        if (axis.kind == Axis::Kind::cases) {
            Spec c{axis.case_column, h5::Type::i64, Source::case_index, "1", "parameter", "index into " + axis.pointer + "/cases"};
            c.axis = a;
            specs.push_back(c);
            if (!axis.case_labels.empty()) {
                Spec l{axis.case_column + "_label", h5::Type::str, Source::case_label, "", "parameter",
                       "label of the case (" + axis.pointer + "/labels)"};
                l.axis = a;
                specs.push_back(l);
            }
            continue;
        }
        for (std::size_t p = 0; p < axis.params.size(); ++p) {
            const auto& param = axis.params[p];
            const auto* decl = find_declaration(model, param.path);
            Spec c{param.path.text(), param_type(param, decl),
                   Source::param,     decl ? decl->unit : "",
                   "parameter",       decl ? decl->description : "swept by " + axis.pointer};
            c.axis = a;
            c.param = p;
            specs.push_back(c);
        }
        if (axis.design) add_design_columns(axis, a, specs);
    }
    for (std::uint32_t o = 0; o < model.outputs().size(); ++o) {
        if (!model.outputs()[o].indexed) specs.push_back(output(model, o, -1));
    }
    return specs;
}

Spec output(const Model& model, std::uint32_t output, std::int32_t index) {
    const auto& outputs = model.outputs();
    if (output >= outputs.size()) {
        throw OutputError("model " + std::string(model.name()) + " returned output #" + std::to_string(output) + " but declares only " +
                          std::to_string(outputs.size()));
    }
    const auto& decl = outputs[output];
    const auto type = decl.type == ValueType::integer ? h5::Type::i64 : h5::Type::f64;
    Spec spec{decl.name, type, Source::output, decl.unit, "output", decl.description};
    spec.output = output;
    spec.index = index;
    if (decl.indexed) {
        const std::string idx = std::to_string(index);
        const auto brace = spec.name.find("{i}");
        if (brace != std::string::npos) spec.name.replace(brace, 3, idx);
        else spec.name += "_" + idx;
        spec.description += " (index " + idx + ")";
    }
    return spec;
}

// (output, index) of a stored column of model outputs, if it is one of this model's.
std::optional<std::pair<std::uint32_t, std::int32_t>> output_of(const Model& model, const std::string& column) {
    const auto& outputs = model.outputs();
    for (std::uint32_t o = 0; o < outputs.size(); ++o) {
        const auto& decl = outputs[o];
        if (!decl.indexed) {
            if (decl.name == column) return std::make_pair(o, -1);
            continue;
        }
        const auto brace = decl.name.find("{i}");
        const std::string prefix = brace == std::string::npos ? decl.name + "_" : decl.name.substr(0, brace);
        const std::string suffix = brace == std::string::npos ? "" : decl.name.substr(brace + 3);
        if (column.size() <= prefix.size() + suffix.size() || column.rfind(prefix, 0) != 0 ||
            column.compare(column.size() - suffix.size(), suffix.size(), suffix) != 0) {
            continue;
        }
        const std::string digits = column.substr(prefix.size(), column.size() - prefix.size() - suffix.size());
        if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        const auto index = static_cast<std::int32_t>(std::stol(digits));
        if (output(model, o, index).name == column) return std::make_pair(o, index);
    }
    return std::nullopt;
}

std::vector<double> param_numbers(const Spec& spec, const RunPlan& plan, const std::vector<std::uint64_t>& run_ids) {
    std::vector<double> out;
    out.reserve(run_ids.size());
    const auto& values = plan.axes()[spec.axis].params[spec.param].values;
    for (auto id : run_ids) out.push_back(values[plan.index(id, spec.axis)].get<double>());
    return out;
}

std::vector<std::int64_t> param_integers(const Spec& spec, const RunPlan& plan, const std::vector<std::uint64_t>& run_ids) {
    std::vector<std::int64_t> out;
    out.reserve(run_ids.size());
    const auto& values = plan.axes()[spec.axis].params[spec.param].values;
    for (auto id : run_ids) out.push_back(static_cast<std::int64_t>(values[plan.index(id, spec.axis)].get<double>()));
    return out;
}

std::vector<std::int8_t> param_flags(const Spec& spec, const RunPlan& plan, const std::vector<std::uint64_t>& run_ids) {
    std::vector<std::int8_t> out;
    out.reserve(run_ids.size());
    const auto& values = plan.axes()[spec.axis].params[spec.param].values;
    for (auto id : run_ids) out.push_back(values[plan.index(id, spec.axis)].get<bool>() ? 1 : 0);
    return out;
}

std::vector<std::int64_t> case_indices(const Spec& spec, const RunPlan& plan, const std::vector<std::uint64_t>& run_ids) {
    std::vector<std::int64_t> out;
    out.reserve(run_ids.size());
    const auto& design = plan.axes()[spec.axis].design;
    for (auto id : run_ids) {
        const auto k = plan.index(id, spec.axis);
        out.push_back(static_cast<std::int64_t>(design ? design->block(k) : k));
    }
    return out;
}

std::vector<std::string> param_strings(const Spec& spec, const RunPlan& plan, const std::vector<std::uint64_t>& run_ids) {
    std::vector<std::string> out;
    out.reserve(run_ids.size());
    const auto& axis = plan.axes()[spec.axis];
    for (auto id : run_ids) {
        const auto k = plan.index(id, spec.axis);
        if (spec.source == Source::case_label) {
            out.push_back(axis.design ? axis.design->matrix(k) : axis.case_labels[k]);
        } else {
            const auto& v = axis.params[spec.param].values[k];
            out.push_back(v.is_string() ? v.get<std::string>() : canonical_dump(v));
        }
    }
    return out;
}

std::vector<std::int64_t> integers_of(const std::vector<double>& values) {
    std::vector<std::int64_t> out;
    out.reserve(values.size());
    for (double v : values) out.push_back(!std::isfinite(v) ? h5::missing_integer : static_cast<std::int64_t>(v));
    return out;
}

void write_attrs(hid_t dataset, const Spec& spec) { write_attrs(dataset, spec.type, spec.units, spec.role, spec.description); }

void write_attrs(hid_t dataset, h5::Type type, const std::string& units, const std::string& role, const std::string& description) {
    h5::write_attr(dataset, "units", units);
    h5::write_attr(dataset, "role", role);
    h5::write_attr(dataset, "description", description);
    if (type == h5::Type::i64 && role == "output") h5::write_attr(dataset, h5::missing_attr, h5::missing_integer);
}

h5::Type type_of(hid_t dataset) {
    h5::Handle type(H5Dget_type(dataset), H5Tclose, "dataset type");
    switch (H5Tget_class(type.id())) {
    case H5T_STRING: return h5::Type::str;
    case H5T_ENUM: return h5::Type::b8;
    case H5T_FLOAT: return h5::Type::f64;
    case H5T_INTEGER: {
        const auto size = H5Tget_size(type.id());
        if (size == 1) return h5::Type::i8;
        return H5Tget_sign(type.id()) == H5T_SGN_NONE ? h5::Type::u64 : h5::Type::i64;
    }
    default: throw OutputError("unsupported column type");
    }
}

}  // namespace sweep::columns
