// Study file parsing: JSON syntax (with line and column), $ref inlining, the study's structure.
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "decimal_grid.hpp"
#include "design_json.hpp"
#include "json_limits.hpp"
#include "sweep/error.hpp"
#include "sweep/hash.hpp"
#include "sweep/input.hpp"
#include "sweep/sampling.hpp"
#include "sweep/study.hpp"

namespace sweep {
namespace fs = std::filesystem;

std::string canonical_dump(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::strict); }

namespace {

constexpr std::size_t max_ref_depth = 16;
constexpr std::uint64_t max_axis_values = 100'000'000;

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

std::vector<json> range_values(const InputView& range) {
    range.only({"start", "stop", "step"});
    const double start = range.number("start");
    const double stop = range.number("stop");
    const double step = range.number("step", Range{.min = std::nullopt, .max = std::nullopt});
    if (step == 0.0 || (stop - start) * step < 0.0) {
        range.fail("step", "step " + format_number(step) + " never reaches stop from start (expected a non-zero step with the sign of stop - start)");
    }
    // Inclusive of stop when it lands on the grid (to 1e-9 of a step): 2..14 step 1 gives 13 values.
    const double span = (stop - start) / step;
    const double count = std::floor(span + 1e-9) + 1.0;
    if (count > static_cast<double>(max_axis_values)) range.fail("step", "the range has more than 1e8 values");
    std::vector<json> values;
    values.reserve(static_cast<std::size_t>(count));
    // On the decimal grid as typed (decimal_grid.hpp); the binary formula only where it cannot apply.
    const auto grid = decimal_grid::Grid::range(start, step);
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
        const auto exact = grid ? grid->value(k) : std::nullopt;
        values.emplace_back(exact ? *exact : start + static_cast<double>(k) * step);
    }
    return values;
}

std::vector<json> linspace_values(const InputView& spec) {
    spec.only({"start", "stop", "num"});
    const double start = spec.number("start");
    const double stop = spec.number("stop");
    const auto num = spec.integer("num", Range{.min = 1, .max = static_cast<double>(max_axis_values)});
    std::vector<json> values;
    values.reserve(static_cast<std::size_t>(num));
    const auto grid = num > 1 ? decimal_grid::Grid::linspace(start, stop, static_cast<std::uint64_t>(num - 1)) : std::nullopt;
    for (long long k = 0; k < num; ++k) {
        const double t = num == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(num - 1);
        const auto exact = grid ? grid->value(static_cast<std::uint64_t>(k)) : std::nullopt;
        values.emplace_back(exact ? *exact : k == num - 1 ? stop : start + t * (stop - start));
    }
    return values;
}

std::vector<json> nonempty_array(const InputView& view, std::string_view key) {
    const auto& v = view.json()[std::string(key)];
    if (!v.is_array() || v.empty()) {
        view.fail(key, "expected a non-empty array" + (v.is_array() ? std::string() : ", got " + json_type_name(v)));
    }
    return std::vector<json>(v.begin(), v.end());
}

// {"method": "lhs"|"uniform"|"sobol", "n": N, "seed": S, "params": {"p": [lo, hi], ...}}
std::vector<AxisParam> sample_params(const InputView& spec) {
    spec.only({"method", "n", "seed", "params"});
    const auto method_name = spec.choice("method", {"uniform", "lhs", "sobol"});
    const auto method = method_name == "uniform" ? SampleMethod::uniform : method_name == "lhs" ? SampleMethod::lhs : SampleMethod::sobol;
    const auto n = static_cast<std::size_t>(spec.integer("n", Range{.min = 1, .max = static_cast<double>(max_axis_values)}));
    const auto seed = static_cast<std::uint64_t>(spec.integer_or("seed", 0, Range{.min = 0, .max = 9007199254740992.0}));
    const auto params = spec.object("params");
    if (params.json().empty()) spec.fail("params", "expected at least one \"param\": [low, high] pair");
    if (method == SampleMethod::sobol && params.json().size() > sobol_max_dimensions) {
        spec.fail("params", "sobol samples at most " + std::to_string(sobol_max_dimensions) + " parameters (got " +
                                std::to_string(params.json().size()) + "; use lhs for more)");
    }
    std::vector<std::pair<std::string, std::array<double, 2>>> bounds;
    for (const auto& [name, unused] : params.json().items()) {
        const auto lo_hi = params.numbers(name);
        if (lo_hi.size() != 2 || !(lo_hi[0] < lo_hi[1])) {
            params.fail(name, "expected [low, high] with low < high");
        }
        bounds.push_back({name, {lo_hi[0], lo_hi[1]}});
    }
    const auto unit = unit_samples(method, n, bounds.size(), seed);
    std::vector<AxisParam> out;
    for (std::size_t d = 0; d < bounds.size(); ++d) {
        const auto [lo, hi] = bounds[d].second;
        std::vector<json> values;
        values.reserve(n);
        for (double u : unit[d]) values.emplace_back(lo + u * (hi - lo));
        out.push_back({ParamPath::parse(bounds[d].first, params.pointer_to(bounds[d].first)), std::move(values)});
    }
    return out;
}

Axis parse_axis(const InputView& view, std::size_t index) {
    Axis axis;
    axis.pointer = view.pointer();
    if (!view.json().is_object()) view.fail("expected an axis object ({\"param\", \"values\"|\"range\"|\"linspace\"}, {\"zip\"}, {\"cases\"}, {\"sample\"}, {\"saltelli\"} or {\"morris\"})");
    const auto& j = view.json();
    if (j.contains("param")) {
        view.only({"param", "values", "range", "linspace"});
        const auto path = ParamPath::parse(view.string("param"), view.pointer_to("param"));
        const int kinds = int(j.contains("values")) + int(j.contains("range")) + int(j.contains("linspace"));
        if (kinds != 1) view.fail("expected exactly one of \"values\", \"range\", \"linspace\" with \"param\"");
        if (j.contains("values")) {
            axis.kind = Axis::Kind::values;
            axis.params.push_back({path, nonempty_array(view, "values")});
        } else if (j.contains("range")) {
            axis.kind = Axis::Kind::range;
            axis.params.push_back({path, range_values(view.object("range"))});
        } else {
            axis.kind = Axis::Kind::linspace;
            axis.params.push_back({path, linspace_values(view.object("linspace"))});
        }
    } else if (j.contains("zip")) {
        view.only({"zip"});
        axis.kind = Axis::Kind::zip;
        const auto zip = view.object("zip");
        if (zip.json().empty()) view.fail("zip", "expected an object of at least one \"param\": [values] pair");
        std::string first_name;
        for (const auto& [name, unused] : zip.json().items()) {
            auto values = nonempty_array(zip, name);
            if (!axis.params.empty() && values.size() != axis.params.front().values.size()) {
                zip.fail(name, "zip arrays differ in length (\"" + first_name + "\" has " +
                                   std::to_string(axis.params.front().values.size()) + " values, \"" + name + "\" has " +
                                   std::to_string(values.size()) + "; expected equal lengths)");
            }
            if (axis.params.empty()) first_name = name;
            axis.params.push_back({ParamPath::parse(name, zip.pointer_to(name)), std::move(values)});
        }
    } else if (j.contains("cases")) {
        view.only({"cases", "name", "labels"});
        axis.kind = Axis::Kind::cases;
        axis.cases = nonempty_array(view, "cases");
        for (std::size_t i = 0; i < axis.cases.size(); ++i) {
            if (!axis.cases[i].is_object()) {
                throw InputError(view.pointer_to("cases") + "/" + std::to_string(i),
                                 "expected an object (a partial model input), got " + json_type_name(axis.cases[i]));
            }
        }
        axis.case_column = view.string_or("name", index == 0 ? "case" : "case_" + std::to_string(index));
        if (view.has("labels")) {
            const auto labels = view.array("labels");
            if (labels.size() != axis.cases.size()) {
                view.fail("labels", "expected one label per case (" + std::to_string(axis.cases.size()) + "), got " +
                                        std::to_string(labels.size()));
            }
            for (const auto& label : labels) {
                if (!label.json().is_string()) label.fail("expected a string, got " + json_type_name(label.json()));
                axis.case_labels.push_back(label.json().get<std::string>());
            }
        }
    } else if (j.contains("sample")) {
        view.only({"sample"});
        axis.kind = Axis::Kind::sample;
        axis.params = sample_params(view.object("sample"));
    } else if (j.contains("saltelli") || j.contains("morris")) {
        const bool saltelli = j.contains("saltelli");
        view.only({saltelli ? "saltelli" : "morris"});
        return parse_design_axis(view.object(saltelli ? "saltelli" : "morris"),
                                 saltelli ? AxisDesign::Method::saltelli : AxisDesign::Method::morris, view.pointer());
    } else {
        std::vector<std::string> keys;
        for (const auto& [key, unused] : j.items()) keys.push_back(key);
        std::string hint;
        for (const auto& key : keys) {
            if (auto guess = did_you_mean(key, {"param", "zip", "cases", "sample", "saltelli", "morris"})) hint = " (did you mean \"" + *guess + "\"?)";
        }
        view.fail("expected \"param\", \"zip\", \"cases\", \"sample\", \"saltelli\" or \"morris\"" + hint);
    }
    return axis;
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
            std::map<std::string, std::string> swept;  // param -> pointer of the axis sweeping it
            for (std::size_t i = 0; i < axes.size(); ++i) {
                Axis axis = parse_axis(axes[i], i);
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
