// Study file parsing: JSON syntax (with line and column), $ref inlining, the study's structure.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "axis_json.hpp"
#include "json_limits.hpp"
#include "sweep/error.hpp"
#include "sweep/hash.hpp"
#include "sweep/input.hpp"
#include "sweep/study.hpp"

namespace sweep {
namespace fs = std::filesystem;

std::string canonical_dump(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::strict); }

namespace {

constexpr std::size_t max_ref_depth = 16;

// `as_written` is the $ref text when the file is referenced (errors quote what the user wrote).
std::string read_text(const fs::path& file, const fs::path& cited_by, const std::string& pointer,
                      const std::string& as_written = "") {
    std::string text;
    if (!json_limits::read_bounded(file, text)) {
        if (cited_by.empty()) throw FileInputError(file.string(), "", "cannot open the file (does it exist?)");
        throw FileInputError(cited_by.string(), pointer,
                             "cannot open $ref file \"" + as_written + "\" (paths are relative to the citing file)");
    }
    return text;
}

json parse_text(const std::string& text, const fs::path& file) {
    try {
        return json_limits::parse_bounded(text, file);
    } catch (const json::parse_error& e) {
        // nlohmann reports a byte offset; users want line and column.
        std::size_t line = 1, column = 1;
        const std::size_t end = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
        for (std::size_t i = 0; i < end; ++i) {
            if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
        }
        std::string what = e.what();
        // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while parsing ..."
        const auto colon = what.find(": ", what.find("parse error"));
        std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
        throw FileInputError(file.string(), "line " + std::to_string(line) + ", column " + std::to_string(column),
                             "invalid JSON: " + detail);
    }
}

// Replaces every {"$ref": "file.json", ...overrides} by the referenced document (overrides merged on top).
// `pointer` is local to `file` (for its errors); `absolute` is where the node sits in the study.
struct RefContext {
    std::vector<fs::path> chain;  // files being inlined, outermost first (canonical)
    std::vector<RefOrigin>& origins;
    fs::path root;                // the study's folder (canonical)
    bool allow_outside;
    std::size_t inlines = 0;      // $refs inlined so far (a file cited twice counts twice)
    std::uintmax_t bytes = 0;     // their files' bytes together
};

// Reads the $ref's file within the study's budget: a few kB of files citing each other twice
// would otherwise expand to millions of nodes (2^16 copies at the depth limit).
std::string read_ref(const fs::path& target, const fs::path& file, const std::string& pointer, const std::string& as_written,
                     RefContext& ctx) {
    using namespace json_limits;
    if (++ctx.inlines > max_ref_inlines) {
        throw FileInputError(file.string(), pointer, "more than " + std::to_string(max_ref_inlines) +
                                                         " $ref files inlined (the limit for one study; a file cited twice counts twice)");
    }
    std::string text = read_text(target, file, pointer, as_written);
    ctx.bytes += text.size();
    if (ctx.bytes > max_ref_bytes) {
        throw FileInputError(file.string(), pointer, "the $ref files inlined add up to more than " +
                                                         std::to_string(max_ref_bytes >> 20) + " MiB (" + std::to_string(max_ref_bytes) +
                                                         " bytes, the limit for one study)");
    }
    return text;
}

bool inside(const fs::path& path, const fs::path& root) {
    const auto rel = path.lexically_relative(root);
    return !rel.empty() && *rel.begin() != "..";
}

void inline_refs(json& node, const fs::path& file, const std::string& pointer, const std::string& absolute, RefContext& ctx) {
    if (node.is_object()) {
        auto ref = node.find("$ref");
        if (ref != node.end()) {
            if (!ref->is_string()) {
                throw FileInputError(file.string(), pointer + "/$ref", "expected a string (a path relative to this file)");
            }
            const fs::path target = file.parent_path() / ref->get<std::string>();  // as the user would name it
            const fs::path identity = fs::weakly_canonical(target);
            if (!ctx.allow_outside && !inside(identity, ctx.root)) {
                throw FileInputError(file.string(), pointer + "/$ref", "\"" + ref->get<std::string>() +
                                                                           "\" is outside the study's folder (pass --allow-ref-outside to allow it)");
            }
            for (const auto& seen : ctx.chain) {
                if (seen == identity) {
                    throw FileInputError(file.string(), pointer + "/$ref", "$ref cycle: \"" + ref->get<std::string>() + "\" is already being inlined");
                }
            }
            if (ctx.chain.size() >= max_ref_depth) {
                throw FileInputError(file.string(), pointer + "/$ref", "$ref nested deeper than " + std::to_string(max_ref_depth));
            }
            json patch = node;
            patch.erase("$ref");
            json content = parse_text(read_ref(target, file, pointer + "/$ref", ref->get<std::string>(), ctx), target);
            ctx.chain.push_back(identity);
            ctx.origins.push_back({absolute, target, patch});
            inline_refs(content, target, "", absolute, ctx);
            ctx.chain.pop_back();
            deep_merge(content, patch);
            node = std::move(content);
            // overrides may themselves hold $refs relative to the citing file
            if (node.is_object() || node.is_array()) {
                for (auto& [key, value] : node.items()) {
                    const std::string token = "/" + escape_pointer_token(key);
                    if (patch.contains(key)) inline_refs(value, file, pointer + token, absolute + token, ctx);
                }
            }
            return;
        }
        for (auto& [key, value] : node.items()) {
            json_limits::check_string(key, file, pointer, "a key");
            const std::string token = "/" + escape_pointer_token(key);
            inline_refs(value, file, pointer + token, absolute + token, ctx);
        }
    } else if (node.is_string()) {
        json_limits::check_string(node.get_ref<const std::string&>(), file, pointer, "a string");
    } else if (node.is_array()) {
        for (std::size_t i = 0; i < node.size(); ++i) {
            const std::string token = "/" + std::to_string(i);
            inline_refs(node[i], file, pointer + token, absolute + token, ctx);
        }
    }
}

}  // namespace

std::pair<fs::path, std::string> Study::locate(const std::string& pointer) const {
    for (auto it = override_origins.rbegin(); it != override_origins.rend(); ++it) {  // the last override of a value wins
        if (pointer.rfind(it->pointer, 0) == 0 && (pointer.size() == it->pointer.size() || pointer[it->pointer.size()] == '/')) {
            return {it->argument, pointer.substr(it->pointer.size())};
        }
    }
    // The innermost $ref holding the pointer, unless the value is one of the overrides written
    // beside that $ref: then it belongs to the file citing it (an outer $ref, or the study).
    const RefOrigin* best = nullptr;
    for (const auto& origin : refs) {
        const bool under = pointer.rfind(origin.pointer, 0) == 0 &&
                           (pointer.size() == origin.pointer.size() || pointer[origin.pointer.size()] == '/');
        if (!under || (best && origin.pointer.size() <= best->pointer.size())) continue;
        const std::string rest = pointer.substr(origin.pointer.size());
        bool overridden = false;
        try {
            overridden = !rest.empty() && origin.overrides.is_object() && origin.overrides.contains(json::json_pointer(rest));
        } catch (const json::exception&) {
            overridden = false;
        }
        if (!overridden) best = &origin;
    }
    if (!best) return {file, pointer};
    return {best->file, pointer.substr(best->pointer.size())};
}

Study parse_study(const std::string& text, const fs::path& file, const StudyOptions& options) {
    Study study;
    study.file = file;
    study.source_text = text;
    study.document = parse_text(text, file);
    if (!study.document.is_object()) {
        throw FileInputError(file.string(), "", "expected a study object at the top level, got " + json_type_name(study.document));
    }
    const fs::path canonical = fs::weakly_canonical(file);
    RefContext refs{{canonical}, study.refs, canonical.parent_path(), options.allow_ref_outside};
    inline_refs(study.document, file, "", "", refs);
    study.override_origins = apply_overrides(study.document, options.overrides);
    study.sha256 = sha256_hex(canonical_dump(study.document));

    try {
        const InputView top(study.document, "");
        top.only({"name", "model", "description", "base", "axes", "outputs", "output", "time_budget_s", "limits"});
        study.model = top.string("model");
        study.name = top.string_or("name", file.stem().string());
        study.description = top.string_or("description", "");
        if (top.has("base")) study.base = top.object("base").json();
        if (top.has("outputs")) {
            const auto outputs = top.object("outputs");
            outputs.only({"series"});
            study.want_series = outputs.boolean_or("series", false);
        }
        if (top.has("output")) study.output = top.string("output");
        if (top.has("time_budget_s")) study.time_budget_s = top.number("time_budget_s", Range{.min = 0.0, .min_exclusive = true});
        if (top.has("limits")) {
            const auto limits = top.object("limits");
            limits.only({"max_runs", "max_output_bytes"});
            study.max_runs = static_cast<std::uint64_t>(limits.integer_or("max_runs", 10'000'000, Range{.min = 1}));
            study.max_output_bytes = static_cast<std::uint64_t>(
                limits.number_or("max_output_bytes", static_cast<double>(study.max_output_bytes), Range{.min = 1}));
        }
        if (top.has("axes")) {
            const auto axes = top.array("axes");
            const AxisSizeLimit limit = options.over_run_limit ? AxisSizeLimit{max_axis_values, true}
                                                               : AxisSizeLimit{std::min<std::uint64_t>(study.max_runs, max_axis_values), false};
            std::map<std::string, std::string> swept;  // param -> pointer of the axis sweeping it
            for (std::size_t i = 0; i < axes.size(); ++i) {
                Axis axis = parse_axis(axes[i], i, limit);
                for (const auto& param : axis.params) {
                    auto [it, inserted] = swept.emplace(param.path.text(), axis.pointer);
                    if (!inserted) {
                        throw InputError(axis.pointer, "parameter \"" + param.path.text() + "\" is already swept by " + it->second +
                                                           " (expected each parameter on one axis; use zip to vary two together)");
                    }
                }
                if (axis.design && !swept.emplace("design.block", axis.pointer).second) {
                    throw InputError(axis.pointer, "a study has at most one saltelli or morris axis (the first is " + swept["design.block"] + ")");
                }
                if (axis.kind == Axis::Kind::cases && !swept.emplace(axis.case_column, axis.pointer).second) {
                    throw InputError(axis.pointer + "/name", "column name \"" + axis.case_column + "\" is already used");
                }
                study.axes.push_back(std::move(axis));
            }
        }
    } catch (const InputError& e) {
        auto [where, pointer] = study.locate(e.pointer());
        throw FileInputError(where.string(), pointer, e.message());
    }
    return study;
}

Study load_study(const fs::path& file, const StudyOptions& options) { return parse_study(read_text(file, {}, ""), file, options); }

}  // namespace sweep
