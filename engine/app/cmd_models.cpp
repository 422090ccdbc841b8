// sweep models [MODEL] [--format text|json]
#include <iostream>

#include "cli.hpp"
#include "sweep/error.hpp"
#include "sweep/input.hpp"

namespace sweep::cli {
namespace {

std::string type_name(ValueType type) {
    switch (type) {
    case ValueType::number: return "number";
    case ValueType::integer: return "integer";
    case ValueType::boolean: return "boolean";
    case ValueType::string: return "string";
    case ValueType::object: return "object";
    case ValueType::array: return "array";
    case ValueType::any: return "any";
    }
    return "any";
}

std::string range_text(const ParameterDecl& d) {
    if (!d.choices.empty()) {
        std::string s;
        for (const auto& c : d.choices) s += (s.empty() ? "" : "|") + c;
        return s;
    }
    Range r{d.minimum, d.maximum, d.minimum_exclusive, d.maximum_exclusive};
    return d.minimum || d.maximum ? r.describe() : "";
}

std::string usual_text(const ParameterDecl& d) {
    if (!d.usual_minimum && !d.usual_maximum) return "";
    return Range{d.usual_minimum, d.usual_maximum, false, false}.describe();
}

// What leaving out a parameter without a single default means, as the models' declarations say
// it: the "absent: ..." or "default: ..." clause of its description ("absent: none", "default:
// width_in"); empty: it is required.
std::string when_absent(const ParameterDecl& d) {
    for (const char* clause : {"absent: ", "default: "}) {
        const auto at = d.description.find(clause);
        if (at == std::string::npos) continue;
        const auto start = at + std::string_view(clause).size();
        return d.description.substr(start, d.description.find(';', start) - start);
    }
    return {};
}

// The declared parent of "a.b[].c" ("a.b[]", else "a.b", else "a"), or nullptr at the top.
const ParameterDecl* parent_of(std::string path, const std::vector<ParameterDecl>& all) {
    for (;;) {
        const auto cut = path.find_last_of(".[");
        if (cut == std::string::npos) return nullptr;
        path.resize(cut);
        for (const auto& d : all)
            if (d.path == path || d.path == path + "[]") return &d;
    }
}

// "required", "required_with" (the optional ancestor it is required within) and "when_absent" of
// one parameter. An object whose every declared member may be left out may be left out too.
json presence(const ParameterDecl& d, const std::vector<ParameterDecl>& all) {
    auto optional = [&](const ParameterDecl& x) { return !x.default_value.is_null() || !when_absent(x).empty(); };
    json out = {{"required", false}, {"required_with", nullptr}, {"when_absent", nullptr}};
    if (!d.default_value.is_null()) return out;
    if (const auto absent = when_absent(d); !absent.empty()) {
        out["when_absent"] = absent;
        return out;
    }
    if (d.type == ValueType::object) {
        bool members = false, all_optional = true;
        for (const auto& x : all) {
            if (x.path.rfind(d.path + ".", 0) != 0 || x.path.find('.', d.path.size() + 1) != std::string::npos) continue;
            members = true;
            all_optional = all_optional && optional(x);
        }
        if (members && all_optional) {
            out["when_absent"] = "every member's default";
            return out;
        }
    }
    for (const auto* p = parent_of(d.path, all); p; p = parent_of(p->path, all)) {
        if (optional(*p)) {
            out["required_with"] = p->path;
            return out;
        }
    }
    out["required"] = true;
    return out;
}

// "default 4", "required", "required with bumps", "optional (absent: none)".
std::string presence_text(const json& p) {
    if (!p["default"].is_null()) return "default " + p["default"].dump();
    if (!p["when_absent"].is_null()) return "optional (absent: " + p["when_absent"].get<std::string>() + ")";
    if (!p["required_with"].is_null()) return "required with " + p["required_with"].get<std::string>();
    return "required";
}

json describe(const Model& m) {
    json params = json::array(), outputs = json::array(), series = json::array(), importers = json::array(), commands = json::array();
    json outcomes = json::array();
    for (const auto& d : m.parameters()) {
        json p = {{"path", d.path},
                  {"type", type_name(d.type)},
                  {"unit", d.unit},
                  {"default", d.default_value},
                  {"range", range_text(d)},
                  {"usual_range", usual_text(d)},
                  {"usual_hint", d.usual_hint},
                  {"description", d.description}};
        p.update(presence(d, m.parameters()));
        params.push_back(p);
    }
    for (const auto& d : m.outputs()) {
        outputs.push_back({{"name", d.name}, {"unit", d.unit}, {"description", d.description}, {"indexed", d.indexed},
                           {"nan_means", d.nan_means}});
    }
    outcomes.push_back({{"code", "ok"}, {"status", "ok"}, {"meaning", "completed; every scalar output finite (or a NaN its output declares)"},
                        {"source", "sweep"}});
    for (const auto& o : m.outcomes()) {
        outcomes.push_back({{"code", o.code}, {"status", o.status}, {"meaning", o.meaning}, {"source", o.source}});
    }
    outcomes.push_back({{"code", "non_finite_output"}, {"status", "flagged"},
                        {"meaning", "a scalar output is NaN or infinite where its declaration gives NaN no meaning"}, {"source", "sweep"}});
    for (const auto& d : m.series()) series.push_back({{"name", d.name}, {"unit", d.unit}, {"description", d.description}});
    for (const auto& i : m.importers()) importers.push_back({{"name", i.name}, {"summary", i.summary}});
    for (const auto& c : m.commands()) commands.push_back({{"name", c.name}, {"summary", c.summary}});
    return {{"name", std::string(m.name())}, {"version", std::string(m.version())}, {"description", std::string(m.description())},
            {"parameters", params}, {"outputs", outputs}, {"series", series}, {"outcomes", outcomes}, {"importers", importers},
            {"commands", commands}};
}

// A plug-in's model also says which file it came from.
json describe_in(const Model& m, const Registry& registry) {
    json d = describe(m);
    if (const auto* origin = registry.origin(m.name())) d["plugin"] = {{"file", origin->file}, {"sha256", origin->sha256}};
    return d;
}

void print_text(const json& d) {
    std::cout << d["name"].get<std::string>() << " " << d["version"].get<std::string>() << ": " << d["description"].get<std::string>()
              << '\n';
    if (d.contains("plugin")) {
        std::cout << "plug-in " << d["plugin"]["file"].get<std::string>() << " (sha256 " << d["plugin"]["sha256"].get<std::string>()
                  << ")\n";
    }
    std::cout << "\nparameters (path, type, unit, default or required, range: meaning)\n";
    for (const auto& p : d["parameters"]) {
        std::cout << "  " << p["path"].get<std::string>() << "  " << p["type"].get<std::string>() << "  [" << p["unit"].get<std::string>()
                  << "]  " << presence_text(p) << (p["range"].get<std::string>().empty() ? "" : "  " + p["range"].get<std::string>())
                  << (p["usual_range"].get<std::string>().empty() ? "" : "  usually " + p["usual_range"].get<std::string>()) << ": "
                  << p["description"].get<std::string>() << '\n';
    }
    std::cout << "\noutputs (name [unit]: meaning; {i} = one column per index)\n";
    for (const auto& o : d["outputs"]) {
        std::cout << "  " << o["name"].get<std::string>() << " [" << o["unit"].get<std::string>() << "]: "
                  << o["description"].get<std::string>()
                  << (o["nan_means"].get<std::string>().empty() ? "" : " (NaN: " + o["nan_means"].get<std::string>() + ")") << '\n';
    }
    std::cout << "\noutcomes (code: run status: meaning [source])\n";
    for (const auto& o : d["outcomes"]) {
        std::cout << "  " << o["code"].get<std::string>() << ": " << o["status"].get<std::string>() << ": "
                  << o["meaning"].get<std::string>() << " [" << o["source"].get<std::string>() << "]\n";
    }
    if (!d["series"].empty()) {
        std::cout << "\nseries (with \"outputs\": {\"series\": true})\n";
        for (const auto& s : d["series"]) {
            std::cout << "  " << s["name"].get<std::string>() << " [" << s["unit"].get<std::string>() << "]: "
                      << s["description"].get<std::string>() << '\n';
        }
    }
    for (const auto& i : d["importers"]) {
        std::cout << "\nimporter: sweep import " << i["name"].get<std::string>() << " FILE: " << i["summary"].get<std::string>() << '\n';
    }
    for (const auto& c : d["commands"]) {
        std::cout << "command: sweep " << c["name"].get<std::string>() << ": " << c["summary"].get<std::string>() << '\n';
    }
}

}  // namespace

void setup_models(CLI::App& app, Context& context) {
    auto name = std::make_shared<std::string>();
    auto format = std::make_shared<std::string>("text");
    auto* cmd = app.add_subcommand("models", "list the models; with a name, its parameters and outputs");
    cmd->add_option("model", *name, "model name");
    cmd->add_option("--format", *format, "text or json")->check(CLI::IsMember({"text", "json"}));
    cmd->callback([name, format, &context] {
        if (name->empty()) {
            json all = json::array();
            for (const auto& m : context.registry.models()) all.push_back(describe_in(*m, context.registry));
            if (*format == "json") {
                std::cout << all.dump(2) << '\n';
                return;
            }
            for (const auto& m : context.registry.models()) {
                const auto* origin = context.registry.origin(m->name());
                std::cout << m->name() << "  " << m->version() << "  " << m->description()
                          << (origin ? " (plug-in " + origin->file + ")" : "") << '\n';
            }
            return;
        }
        const auto model = context.registry.find(*name);
        if (!model) {
            std::vector<std::string> names;
            for (const auto& m : context.registry.models()) names.emplace_back(m->name());
            std::string message = "unknown model \"" + *name + "\"";
            if (auto guess = did_you_mean(*name, names)) message += " (did you mean \"" + *guess + "\"?)";
            throw InputError("", message);
        }
        const json d = describe_in(*model, context.registry);
        if (*format == "json") std::cout << d.dump(2) << '\n';
        else print_text(d);
    });
}

}  // namespace sweep::cli
