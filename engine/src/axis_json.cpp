#include "axis_json.hpp"

#include <array>
#include <cmath>

#include "decimal_grid.hpp"
#include "design_json.hpp"
#include "sweep/distribution.hpp"
#include "sweep/error.hpp"
#include "sweep/sampling.hpp"

namespace sweep {

void AxisSizeLimit::check(const InputView& view, std::string_view key, double count) const {
    if (count <= static_cast<double>(max_values)) return;
    const std::string counted = count >= 1e15 ? format_number(count) : std::to_string(static_cast<std::uint64_t>(count));
    if (forced) view.fail(key, "the axis has " + counted + " values, more than the cap of " + std::to_string(max_values));
    view.fail(key, "the axis has " + counted + " values, more than the study's limit of " + std::to_string(max_values) +
                       " runs (raise \"limits\": {\"max_runs\": N} or pass --force)");
}

namespace {

std::vector<json> range_values(const InputView& range, const AxisSizeLimit& limit) {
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
    limit.check(range, "step", count);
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

std::vector<json> linspace_values(const InputView& spec, const AxisSizeLimit& limit) {
    spec.only({"start", "stop", "num"});
    const double start = spec.number("start");
    const double stop = spec.number("stop");
    const auto num = spec.integer("num", Range{.min = 1, .max = static_cast<double>(max_axis_values)});
    limit.check(spec, "num", static_cast<double>(num));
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
std::vector<AxisParam> sample_params(const InputView& spec, const AxisSizeLimit& limit) {
    spec.only({"method", "n", "seed", "params"});
    const auto method_name = spec.choice("method", {"uniform", "lhs", "sobol"});
    const auto method = method_name == "uniform" ? SampleMethod::uniform : method_name == "lhs" ? SampleMethod::lhs : SampleMethod::sobol;
    const auto n = static_cast<std::size_t>(spec.integer("n", Range{.min = 1, .max = static_cast<double>(max_axis_values)}));
    limit.check(spec, "n", static_cast<double>(n));
    const auto seed = static_cast<std::uint64_t>(spec.integer_or("seed", 0, Range{.min = 0, .max = 9007199254740992.0}));
    const auto params = spec.object("params");
    if (params.json().empty()) spec.fail("params", "expected at least one \"param\": [low, high] pair");
    if (method == SampleMethod::sobol && params.json().size() > sobol_max_dimensions) {
        spec.fail("params", "sobol samples at most " + std::to_string(sobol_max_dimensions) + " parameters (got " +
                                std::to_string(params.json().size()) + "; use lhs for more)");
    }
    std::vector<std::pair<std::string, Distribution>> bounds;
    for (const auto& [name, unused] : params.json().items()) bounds.push_back({name, read_distribution(params, name)});
    const auto unit = unit_samples(method, n, bounds.size(), seed);
    std::vector<AxisParam> out;
    for (std::size_t d = 0; d < bounds.size(); ++d) {
        const auto& dist = bounds[d].second;
        std::vector<json> values;
        values.reserve(n);
        for (double u : unit[d]) values.emplace_back(dist.quantile(u));
        out.push_back({ParamPath::parse(bounds[d].first, params.pointer_to(bounds[d].first)), std::move(values)});
    }
    return out;
}

}  // namespace

Axis parse_axis(const InputView& view, std::size_t index, const AxisSizeLimit& limit) {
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
            axis.params.push_back({path, range_values(view.object("range"), limit)});
        } else {
            axis.kind = Axis::Kind::linspace;
            axis.params.push_back({path, linspace_values(view.object("linspace"), limit)});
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
        axis.params = sample_params(view.object("sample"), limit);
    } else if (j.contains("saltelli") || j.contains("morris")) {
        const bool saltelli = j.contains("saltelli");
        view.only({saltelli ? "saltelli" : "morris"});
        return parse_design_axis(view.object(saltelli ? "saltelli" : "morris"),
                                 saltelli ? AxisDesign::Method::saltelli : AxisDesign::Method::morris, view.pointer(), limit);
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


}  // namespace sweep
