#include "sweep/validate.hpp"

#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <map>
#include <set>
#include <thread>
#include <vector>

#include "file_anchor.hpp"
#include "mistakes.hpp"
#include "parallel_check.hpp"
#include "sweep/error.hpp"
#include "sweep/input.hpp"
#include "sweep/parameter_builder.hpp"
#include "sweep/runner.hpp"


namespace sweep {
namespace fs = std::filesystem;
namespace {

std::string number_text(double v) { return format_number(v); }

// Index of the declarations by pattern, and which patterns have declared children.
class Declarations {
public:
    explicit Declarations(const Model& model) {
        for (const auto& decl : model.parameters()) {
            by_pattern_[decl.path] = &decl;
            names_.push_back(decl.path);
        }
    }

    const ParameterDecl* exact(const std::string& pattern) const {
        auto it = by_pattern_.find(pattern);
        return it == by_pattern_.end() ? nullptr : it->second;
    }
    bool has_children(const std::string& pattern) const {
        for (const auto& name : names_) {
            if (name.size() > pattern.size() && name.rfind(pattern, 0) == 0 &&
                (name[pattern.size()] == '.' || name[pattern.size()] == '[')) return true;
        }
        return false;
    }
    // An open container (object/array/any without declared children) at or above `pattern`.
    const ParameterDecl* open_ancestor(const std::string& pattern) const {
        for (std::size_t cut = pattern.size(); cut > 0; --cut) {
            if (cut < pattern.size() && pattern[cut] != '.' && pattern[cut] != '[') continue;
            const auto* decl = exact(pattern.substr(0, cut));
            if (decl && is_container(*decl) && !has_children(decl->path)) return decl;
        }
        return nullptr;
    }
    std::string unknown_message(const std::string& path, const std::string& pattern) const {
        std::string message = "unknown parameter \"" + path + "\"";
        if (auto guess = did_you_mean(pattern, names_)) message += " (did you mean \"" + *guess + "\"?)";
        else message += " (see `sweep models <model>` for the parameters)";
        return message;
    }
    static bool is_container(const ParameterDecl& decl) {
        return decl.type == ValueType::object || decl.type == ValueType::array || decl.type == ValueType::any;
    }

private:
    std::map<std::string, const ParameterDecl*> by_pattern_;
    std::vector<std::string> names_;
};

// Values outside a declaration's usual range: the first one of each parameter and how many.
class UsualRangeNotes {
public:
    void note(const ParameterDecl& decl, double v, const std::string& pointer) {
        if (!decl.usual_minimum && !decl.usual_maximum) return;
        if ((!decl.usual_minimum || v >= *decl.usual_minimum) && (!decl.usual_maximum || v <= *decl.usual_maximum)) return;
        auto [it, added] = index_.try_emplace(decl.path, notes_.size());
        if (added) notes_.push_back({&decl, v, pointer, 0});
        ++notes_[it->second].count;
    }
    // "value 1.95 of obstacle.approach_angle_deg is outside the usual range 90 to 270 deg: HINT (and 7 more values)"
    std::vector<std::pair<std::string, std::string>> messages() const {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& n : notes_) {
            const ParameterDecl& d = *n.decl;
            std::string usual = d.usual_minimum && d.usual_maximum ? number_text(*d.usual_minimum) + " to " + number_text(*d.usual_maximum)
                                : d.usual_minimum                  ? "at least " + number_text(*d.usual_minimum)
                                                                   : "at most " + number_text(*d.usual_maximum);
            std::string text = "value " + number_text(n.first) + " of \"" + d.path + "\" is outside the usual range " + usual +
                               (d.unit.empty() || d.unit == "1" ? "" : " " + d.unit) + (d.usual_hint.empty() ? "" : ": " + d.usual_hint);
            if (n.count > 1) text += " (and " + std::to_string(n.count - 1) + " more values)";
            out.emplace_back(n.pointer, text);
        }
        return out;
    }

private:
    struct Note {
        const ParameterDecl* decl;
        double first;
        std::string pointer;
        std::size_t count;
    };
    std::map<std::string, std::size_t> index_;
    std::vector<Note> notes_;
};

void check_value(const ParameterDecl& decl, const json& value, const std::string& pointer, UsualRangeNotes* notes) {
    auto wrong = [&](const std::string& got) {
        throw InputError(pointer, "expected " + declare::type_name(decl.type) + " for \"" + decl.path + "\", got " + got);
    };
    switch (decl.type) {
    case ValueType::number:
    case ValueType::integer: {
        if (!value.is_number()) wrong(json_type_name(value));
        const double v = value.get<double>();
        if (decl.type == ValueType::integer && std::floor(v) != v) wrong(number_text(v));
        if (!declare::range_of(decl).contains(v)) {
            throw InputError(pointer, "value " + number_text(v) + " out of range for \"" + decl.path + "\" (expected " +
                                          declare::expected_value(decl) + ")");
        }
        if (notes) notes->note(decl, v, pointer);
        break;
    }
    case ValueType::boolean: if (!value.is_boolean()) wrong(json_type_name(value)); break;
    case ValueType::string:
        if (!value.is_string()) wrong(json_type_name(value));
        if (!decl.choices.empty()) {
            const auto s = value.get<std::string>();
            bool found = false;
            std::string list;
            for (const auto& c : decl.choices) {
                found = found || c == s;
                list += (list.empty() ? "\"" : ", \"") + c + "\"";
            }
            if (!found) throw InputError(pointer, "unknown value \"" + s + "\" for \"" + decl.path + "\" (expected one of " + list + ")");
        }
        break;
    case ValueType::object: if (!value.is_object()) wrong(json_type_name(value)); break;
    case ValueType::array: if (!value.is_array()) wrong(json_type_name(value)); break;
    case ValueType::any: break;
    }
}

// Walks a (partial) model input whose root sits at `pattern`, checking every leaf; a bad leaf is
// noted in `mistakes` and the walk goes on.
void walk(const Declarations& decls, const json& node, const std::string& pattern, const std::string& display,
          const std::string& pointer, UsualRangeNotes* notes, Mistakes& mistakes) {
    if (!pattern.empty()) {
        if (const auto* decl = decls.exact(pattern)) {
            // a value of the wrong type: its insides are not worth a mistake each
            if (!node.is_null() && !mistakes.collect([&] { check_value(*decl, node, pointer, notes); })) return;
            if (Declarations::is_container(*decl) && !decls.has_children(pattern)) return;
        } else if (!decls.has_children(pattern)) {
            if (decls.open_ancestor(pattern)) return;
            return mistakes.add(InputError(pointer, decls.unknown_message(display, pattern)));
        }
    }
    if (node.is_object()) {
        for (const auto& [key, value] : node.items()) {
            const std::string sep = pattern.empty() ? "" : ".";
            walk(decls, value, pattern + sep + key, display + sep + key, pointer + "/" + escape_pointer_token(key), notes, mistakes);
        }
    } else if (node.is_array()) {
        for (std::size_t i = 0; i < node.size(); ++i) {
            walk(decls, node[i], pattern + "[]", display + "[" + std::to_string(i) + "]", pointer + "/" + std::to_string(i), notes,
                 mistakes);
        }
    }
}

// Where in the study a model-check error about `input_pointer` points, when `axis` was varied to `k`.
std::string rebase(const std::string& input_pointer, const Axis* axis, std::size_t k) {
    if (axis) {
        if (axis->kind == Axis::Kind::cases) {
            const auto& c = axis->cases[k];
            if (!input_pointer.empty() && c.contains(json::json_pointer(input_pointer))) {
                return axis->pointer + "/cases/" + std::to_string(k) + input_pointer;
            }
        } else {
            for (const auto& param : axis->params) {
                const auto p = param.path.pointer();
                if (input_pointer.rfind(p, 0) == 0 && (input_pointer.size() == p.size() || input_pointer[p.size()] == '/')) {
                    const std::string where = axis->kind == Axis::Kind::zip
                                                  ? axis->pointer + "/zip/" + escape_pointer_token(param.path.text())
                                              : axis->sampled()
                                                  ? axis->params_pointer() + "/" + escape_pointer_token(param.path.text())
                                                  : axis->pointer + "/values";
                    if (axis->sampled()) return where;
                    return where + "/" + std::to_string(k) + input_pointer.substr(p.size());
                }
            }
        }
    }
    return "/base" + input_pointer;
}

}  // namespace

std::shared_ptr<const Model> resolve_model(const Study& study, const Registry& registry) {
    if (auto model = registry.find(study.model)) {
        try {
            auto own = model->for_study(study.base, std::filesystem::absolute(study.file).parent_path());
            return own ? own : model;
        } catch (const InputError& e) {
            auto [where, pointer] = study.locate("/base" + e.pointer());
            throw FileInputError(where.string(), pointer, e.message());
        }
    }
    std::vector<std::string> names;
    std::string list;
    for (const auto& m : registry.models()) {
        names.emplace_back(m->name());
        list += (list.empty() ? "" : ", ") + std::string(m->name());
    }
    std::string message = "unknown model \"" + study.model + "\"";
    if (auto guess = did_you_mean(study.model, names)) message += " (did you mean \"" + *guess + "\"?)";
    message += " (expected one of: " + list + ")";
    throw FileInputError(study.file.string(), "/model", message);
}

const ParameterDecl* find_declaration(const Model& model, const ParamPath& path) {
    const Declarations decls(model);
    const auto pattern = path.pattern();
    if (const auto* d = decls.exact(pattern)) return d;
    return decls.open_ancestor(pattern);
}

namespace {

void check_limits(const Study& study, const Model& model, const RunPlan& plan, const ValidateOptions& options) {
    if (plan.run_count() > study.max_runs && !options.force) {
        throw InputError("/axes", "the study expands to " + std::to_string(plan.run_count()) + " runs, more than the limit of " +
                                      std::to_string(study.max_runs) + " (raise \"limits\": {\"max_runs\": N} or pass --force)");
    }
    if (options.force) return;  // (the estimate of series runs a few runs)
    const auto bytes = estimate_output_bytes(model, plan, study.want_series);
    if (bytes > study.max_output_bytes) {
        throw InputError("/axes", "the results would take about " + std::to_string(bytes) + " bytes, more than the limit of " +
                                      std::to_string(study.max_output_bytes) + " bytes (raise \"limits\": {\"max_output_bytes\": N} or pass --force)");
    }
}

// Every value the study writes (its base, each case, each axis value) against the declarations.
void check_declared(const Declarations& decls, const Study& study, UsualRangeNotes& notes, Mistakes& mistakes) {
    walk(decls, study.base, "", "", "/base", &notes, mistakes);
    for (const auto& axis : study.axes) {
        if (axis.kind == Axis::Kind::cases) {
            for (std::size_t k = 0; k < axis.cases.size(); ++k) {
                walk(decls, axis.cases[k], "", "", axis.pointer + "/cases/" + std::to_string(k), &notes, mistakes);
            }
            continue;
        }
        for (const auto& param : axis.params) {
            const auto pattern = param.path.pattern();
            const bool known = decls.exact(pattern) || decls.has_children(pattern) || decls.open_ancestor(pattern);
            const std::string where = axis.kind == Axis::Kind::zip
                                          ? axis.pointer + "/zip/" + escape_pointer_token(param.path.text())
                                      : axis.sampled()
                                          ? axis.params_pointer() + "/" + escape_pointer_token(param.path.text())
                                          : axis.pointer + "/param";
            if (!known) {
                mistakes.add(InputError(where, decls.unknown_message(param.path.text(), pattern)));
                continue;
            }
            const std::string values_at = axis.kind == Axis::Kind::zip ? where : axis.pointer + "/values";
            for (std::size_t k = 0; k < param.values.size(); ++k) {
                // a sampled value has no place of its own in the file: point at its [low, high]
                walk(decls, param.values[k], pattern, param.path.text(),
                     axis.sampled() ? where : values_at + "/" + std::to_string(k), &notes, mistakes);
            }
        }
    }
}

void assign_checked(const Axis& axis, std::size_t k, json& input) {
    try {
        axis.apply(k, input);
    } catch (const std::out_of_range& e) {
        throw InputError(axis.pointer, std::string("cannot set ") + e.what());
    }
}

// How the checks see input files: anchored onto the study's folder as the runs will (file_anchor.hpp),
// and, with `exist`, each one there.
struct InputFiles {
    std::filesystem::path folder;
    std::function<void(json&)> anchor;  // empty: the model reads no file
    bool exist = false;
};

void files_exist(const Model& model, const json& input, const InputFiles& files) {
    for (const auto& f : file_anchor::named_files(model, input, files.folder)) {
        std::error_code ec;
        if (fs::exists(f.resolved, ec)) continue;
        // the path looked for, below the working directory as it names it, else absolute
        fs::path shown = f.resolved;
        const auto below = f.resolved.lexically_relative(fs::current_path(ec));
        if (!ec && !below.empty() && *below.begin() != "..") shown = below;
        const bool anchored = !fs::path(f.given).is_absolute();
        throw InputError(f.pointer, "no file \"" + f.given + "\"" +
                                        (anchored ? " (relative names are taken from the study file's folder: looked for \"" +
                                                        shown.string() + "\")"
                                                  : std::string()));
    }
}

// model.check(input), its errors rebased onto the study: onto `axis` value k, else (run 0) onto the
// axis or the base that set the value.
void model_check(const Study& study, const Model& model, const json& input, const Axis* axis, std::size_t k, const InputFiles& files) {
    try {
        if (files.anchor) {
            if (files.exist) files_exist(model, input, files);
            json anchored = input;
            files.anchor(anchored);
            model.check(anchored);
        } else {
            model.check(input);
        }
    } catch (const InputError& e) {
        if (axis) throw InputError(rebase(e.pointer(), axis, k), e.message());
        for (const auto& any_axis : study.axes) {  // run 0: every axis sits at its first value
            auto where = rebase(e.pointer(), &any_axis, 0);
            if (where.rfind("/base", 0) != 0) throw InputError(where, e.message());
        }
        throw InputError("/base" + e.pointer(), e.message());
    }
}

// The model's own rules: the first run, then each axis value in turn.
void check_with_model(const Study& study, const Model& model, const RunPlan& plan, const ValidateOptions& options) {
    json first = study.base;
    for (const auto& axis : study.axes) assign_checked(axis, 0, first);
    const auto folder = file_anchor::folder_of(study.file);
    const InputFiles files{folder, file_anchor::anchor(model, folder), options.check_input_files};
    model_check(study, model, first, nullptr, 0, files);
    const auto first_indices = plan.indices(0);
    const unsigned threads = resolve_threads(options.threads);
    for (std::size_t a = 0; a < study.axes.size(); ++a) {
        const auto& axis = study.axes[a];
        const std::size_t n = std::min(axis.size(), options.max_checked_values_per_axis);
        check_in_parallel(threads, n, [&](std::size_t begin, std::size_t end, auto&& go_on) {
            json input;
            if (plan.leaves_disjoint()) input = first;
            for (std::size_t k = begin; k < end && go_on(k); ++k) {
                if (plan.leaves_disjoint()) {
                    assign_checked(axis, k, input);  // the other axes' leaves stay at their first values
                } else {
                    input = study.base;
                    for (std::size_t b = 0; b < study.axes.size(); ++b)
                        assign_checked(study.axes[b], b == a ? k : first_indices[b], input);
                }
                model_check(study, model, input, &axis, k, files);
            }
        });
    }
}

}  // namespace

RunPlan validate_study(const Study& study, const Model& model, const ValidateOptions& options) {
    const Declarations decls(model);
    try {
        RunPlan plan(study.base, study.axes);
        plan.set_input_finish(file_anchor::anchor(model, file_anchor::folder_of(study.file)));  // as check_with_model
        check_limits(study, model, plan, options);
        UsualRangeNotes notes;
        Mistakes mistakes;
        check_declared(decls, study, notes, mistakes);
        if (!mistakes.empty()) mistakes.raise(study);  // the model's rules assume declared types
        check_with_model(study, model, plan, options);
        if (options.warnings) {
            for (const auto& [pointer, text] : notes.messages()) {
                auto [where, at] = study.locate(pointer);
                options.warnings->push_back({where.string(), at, text});
            }
        }
        return plan;
    } catch (const InputError& e) {
        auto [where, pointer] = study.locate(e.pointer());
        throw FileInputError(where.string(), pointer, e.message());
    }
}

}  // namespace sweep
