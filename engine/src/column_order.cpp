// The order `sweep export` writes columns in: what a reader of the study expects to see first.
#include <algorithm>
#include <map>
#include <optional>
#include <tuple>

#include "sweep/export.hpp"

namespace sweep {
namespace {

// The parameter columns of the study's axes, in axis order (zip and sample members in the order
// the plan holds them: the JSON object's key order).
std::vector<std::string> parameter_names(const json& study) {
    std::vector<std::string> out;
    const auto axes = study.find("axes");
    if (axes == study.end() || !axes->is_array()) return out;
    for (std::size_t a = 0; a < axes->size(); ++a) {
        const json& axis = (*axes)[a];
        if (!axis.is_object()) continue;
        if (axis.contains("param") && axis["param"].is_string()) out.push_back(axis["param"].get<std::string>());
        if (axis.contains("zip") && axis["zip"].is_object()) {
            for (const auto& [name, unused] : axis["zip"].items()) out.push_back(name);
        }
        if (axis.contains("sample") && axis["sample"].is_object() && axis["sample"].contains("params") &&
            axis["sample"]["params"].is_object()) {
            for (const auto& [name, unused] : axis["sample"]["params"].items()) out.push_back(name);
        }
        if (axis.contains("cases")) {
            const std::string name = axis.contains("name") && axis["name"].is_string() ? axis["name"].get<std::string>()
                                                                                       : (a == 0 ? "case" : "case_" + std::to_string(a));
            out.push_back(name);
            out.push_back(name + "_label");
        }
    }
    return out;
}

// Where an output column falls in the model's declarations: (declaration, index), or nothing.
std::optional<std::pair<std::size_t, long>> output_rank(const std::string& column, const Model& model) {
    const auto& outputs = model.outputs();
    for (std::size_t d = 0; d < outputs.size(); ++d) {
        const std::string& name = outputs[d].name;
        if (!outputs[d].indexed) {
            if (name == column) return std::make_pair(d, -1L);
            continue;
        }
        const auto brace = name.find("{i}");
        const std::string prefix = brace == std::string::npos ? name + "_" : name.substr(0, brace);
        const std::string suffix = brace == std::string::npos ? "" : name.substr(brace + 3);
        if (column.size() <= prefix.size() + suffix.size() || column.compare(0, prefix.size(), prefix) != 0 ||
            column.compare(column.size() - suffix.size(), suffix.size(), suffix) != 0) {
            continue;
        }
        const std::string digits = column.substr(prefix.size(), column.size() - prefix.size() - suffix.size());
        if (digits.empty() || digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
            continue;
        return std::make_pair(d, std::stol(digits));
    }
    return std::nullopt;
}

}  // namespace

std::vector<std::string> study_column_order(const ResultsSummary& summary, const Model* model) {
    const auto params = parameter_names(summary.study);
    // (group, position in the group, name): groups 0 run_id, 1 status, 2 parameters, 3 outputs,
    // 4 the rest (wall_s, point_hash, ...) in the file's order.
    using Key = std::tuple<int, std::size_t, long, std::size_t>;
    std::vector<std::pair<Key, std::string>> keyed;
    for (std::size_t i = 0; i < summary.columns.size(); ++i) {
        const auto& c = summary.columns[i];
        Key key{4, 0, 0, i};
        if (c.name == "run_id")
            key = {0, 0, 0, i};
        else if (c.name == "status")
            key = {1, 0, 0, i};
        else if (const auto p = std::find(params.begin(), params.end(), c.name); p != params.end() && c.role == "parameter") {
            key = {2, static_cast<std::size_t>(p - params.begin()), 0, i};
        } else if (c.role == "parameter") {
            key = {2, params.size(), 0, i};
        } else if (c.role == "output") {
            const auto rank = model ? output_rank(c.name, *model) : std::nullopt;
            key = rank ? Key{3, rank->first, rank->second, i} : Key{3, model ? model->outputs().size() : 0, 0, i};
        }
        keyed.emplace_back(key, c.name);
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::string> out;
    for (auto& [key, name] : keyed) out.push_back(std::move(name));
    return out;
}

}  // namespace sweep
