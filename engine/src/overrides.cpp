#include "sweep/overrides.hpp"

#include "sweep/error.hpp"
#include "sweep/json_path.hpp"

namespace sweep {
namespace {

using json = nlohmann::json;

// A value as typed: JSON, or else (a bare word, not starting as JSON would) the text as a string.
json value_of(const std::string& text, const std::string& argument) {
    const json parsed = json::parse(text, nullptr, false);
    if (!parsed.is_discarded()) return parsed;
    const auto first = text.find_first_not_of(" \t");
    if (first != std::string::npos && (text[first] == '{' || text[first] == '[' || text[first] == '"')) {
        throw InputError(argument, "\"" + text + "\" is not valid JSON (a bare word is taken as a string; quote JSON text properly)");
    }
    return text;
}

std::pair<std::string, std::string> split_assignment(const std::string& text, const std::string& argument, const char* form) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(argument, "expected " + std::string(form) + ", got \"" + text + "\"");
    return {text.substr(0, eq), text.substr(eq + 1)};
}

// The axis sweeping `param`, or -1. `kind` gets its kind when it sweeps it among others (zip, sample).
long axis_of(const json& axes, const std::string& param, std::string& kind) {
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const json& a = axes[i];
        if (!a.is_object()) continue;
        if (a.value("param", json()) == param) return static_cast<long>(i);
        const json* zip = a.contains("zip") && a["zip"].is_object() ? &a["zip"] : nullptr;
        const json* sample = a.contains("sample") && a["sample"].is_object() ? &a["sample"] : nullptr;
        const json* params = sample && sample->contains("params") && (*sample)["params"].is_object() ? &(*sample)["params"] : nullptr;
        if ((zip && zip->contains(param)) || (params && params->contains(param))) {
            kind = zip ? "zip" : "sample";
            return static_cast<long>(i);
        }
    }
    return -1;
}

// "V1,V2,..." (JSON values, or bare words taken as strings), "[V1, V2]" or "START:STOP:STEP".
json axis_values(const std::string& text, const std::string& argument) {
    const std::string form = "PARAM=V1,V2,... or PARAM=START:STOP:STEP";
    if (text.empty()) throw InputError(argument, "no values (expected " + form + ")");
    if (text.find(':') != std::string::npos && text.find_first_of("\"{[,") == std::string::npos) {
        json range = json::object();
        std::size_t start = 0;
        for (const char* key : {"start", "stop", "step"}) {
            const auto colon = text.find(':', start);
            const std::string part = text.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
            const json number = json::parse(part, nullptr, false);
            if (!number.is_number() || (colon == std::string::npos) != (std::string(key) == "step")) {
                throw InputError(argument, "\"" + text + "\" is not a range (expected START:STOP:STEP with three numbers)");
            }
            range[key] = number;
            start = colon + 1;
        }
        return {{"range", range}};
    }
    json list = json::parse(text, nullptr, false);  // a JSON array as such, else the list between commas
    if (!list.is_array()) list = json::parse("[" + text + "]", nullptr, false);
    if (list.is_discarded()) {
        list = json::array();
        std::size_t start = 0;
        while (true) {
            const auto comma = text.find(',', start);
            list.push_back(value_of(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), argument));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
    }
    return {{"values", list}};
}

void set_one(json& document, const std::string& text, const std::string& argument, std::vector<OverrideOrigin>& origins) {
    const auto [path_text, value_text] = split_assignment(text, argument, "PATH=VALUE");
    const ParamPath path = ParamPath::parse(path_text, argument);
    std::string kind;
    if (document.contains("axes") && document["axes"].is_array()) {
        const long swept = axis_of(document["axes"], path.text(), kind);
        if (swept >= 0) {
            throw InputError(argument, path.text() + " is swept by /axes/" + std::to_string(swept) + " (use --axis " + path.text() +
                                           "=... to change its values)");
        }
    }
    if (!document.contains("base")) document["base"] = json::object();
    if (!document["base"].is_object()) throw InputError(argument, "the study's base is not an object");
    try {
        path.assign(document["base"], value_of(value_text, argument));
    } catch (const std::out_of_range& e) {
        throw InputError(argument, e.what());
    }
    origins.push_back({"/base" + path.pointer(), argument});
}

void axis_one(json& document, const std::string& text, const std::string& argument, std::vector<OverrideOrigin>& origins) {
    const auto [param_text, values_text] = split_assignment(text, argument, "PARAM=V1,V2,... or PARAM=START:STOP:STEP");
    const ParamPath path = ParamPath::parse(param_text, argument);
    json spec = axis_values(values_text, argument);
    if (!document.contains("axes")) document["axes"] = json::array();
    json& axes = document["axes"];
    if (!axes.is_array()) throw InputError(argument, "the study's axes are not an array");
    std::string kind;
    const long at = axis_of(axes, path.text(), kind);
    if (!kind.empty()) {
        throw InputError(argument,
                         path.text() + " is swept by /axes/" + std::to_string(at) + ", a " + kind + " axis (edit the study to change it)");
    }
    spec["param"] = path.text();
    if (at < 0) {
        axes.push_back(spec);
        origins.push_back({"/axes/" + std::to_string(axes.size() - 1), argument});
        return;
    }
    json& axis = axes[static_cast<std::size_t>(at)];
    for (const char* key : {"values", "range", "linspace"}) axis.erase(key);
    axis.update(spec);
    origins.push_back({"/axes/" + std::to_string(at), argument});
}

}  // namespace

std::vector<OverrideOrigin> apply_overrides(nlohmann::json& document, const StudyOverrides& overrides) {
    std::vector<OverrideOrigin> origins;
    for (std::size_t k = 0; k < overrides.set.size(); ++k) set_one(document, overrides.set[k], "--set #" + std::to_string(k + 1), origins);
    for (std::size_t k = 0; k < overrides.axis.size(); ++k) {
        axis_one(document, overrides.axis[k], "--axis #" + std::to_string(k + 1), origins);
    }
    return origins;
}

}  // namespace sweep
