#include "design_json.hpp"

#include <cmath>

#include "sweep/sampling.hpp"

namespace sweep {
namespace {

constexpr double max_design_runs = 100'000'000;  // as for any axis
constexpr double max_seed = 9007199254740992.0;  // 2^53: a JSON number reads back exactly

// {"p": [low, high] or {"dist": ...}, ...} in the order written (sweep/distribution.hpp).
void read_bounds(const InputView& spec, std::size_t max_params, const std::string& why, AxisDesign& design) {
    const auto params = spec.object("params");
    if (params.json().empty()) spec.fail("params", "expected at least one \"param\": [low, high] pair");
    if (params.json().size() > max_params) {
        spec.fail("params", "expected at most " + std::to_string(max_params) + " parameters " + why + " (got " +
                                std::to_string(params.json().size()) + ")");
    }
    for (const auto& [name, unused] : params.json().items()) {
        design.params.push_back(name);
        design.distributions.push_back(read_distribution(params, name));
    }
}

DesignSettings saltelli_settings(const InputView& spec, AxisDesign& design) {
    spec.only({"n", "seed", "params", "second_order"});
    read_bounds(spec, sobol_max_dimensions / 2, "(A and B take two Sobol' dimensions each)", design);
    DesignSettings s;
    s.method = AxisDesign::Method::saltelli;
    s.second_order = spec.boolean_or("second_order", false);
    const double per_block = static_cast<double>(s.second_order ? 2 * design.dimensions() + 2 : design.dimensions() + 2);
    s.blocks = static_cast<std::size_t>(spec.integer("n", Range{.min = 2, .max = std::floor(max_design_runs / per_block)}));
    s.seeded = spec.has("seed");
    s.seed = static_cast<std::uint64_t>(spec.integer_or("seed", 0, Range{.min = 0, .max = max_seed}));
    return s;
}

DesignSettings morris_settings(const InputView& spec, AxisDesign& design) {
    spec.only({"trajectories", "levels", "seed", "params"});
    read_bounds(spec, 255, "(a trajectory moves each once)", design);
    const auto params = spec.object("params");
    for (std::size_t d = 0; d < design.dimensions(); ++d) {
        if (!design.distributions[d].bounded()) {
            params.fail(design.params[d], "a morris design's levels include both ends of the unit interval, where " +
                                              design.distributions[d].describe() +
                                              " has no value (expected [low, high], uniform or truncnormal)");
        }
    }
    DesignSettings s;
    s.method = AxisDesign::Method::morris;
    s.levels = static_cast<unsigned>(spec.integer_or("levels", 4, Range{.min = 2, .max = 1000}));
    if (s.levels % 2 != 0) {
        spec.fail("levels", "expected an even number of levels (Morris' delta = levels / (2 (levels - 1)) needs it), got " +
                                std::to_string(s.levels));
    }
    const double per_block = static_cast<double>(design.dimensions() + 1);
    s.blocks = static_cast<std::size_t>(spec.integer("trajectories", Range{.min = 2, .max = std::floor(max_design_runs / per_block)}));
    s.seed = static_cast<std::uint64_t>(spec.integer_or("seed", 0, Range{.min = 0, .max = max_seed}));
    return s;
}

}  // namespace

Axis parse_design_axis(const InputView& spec, AxisDesign::Method method, const std::string& axis_pointer,
                       const AxisSizeLimit& limit) {
    auto design = std::make_shared<AxisDesign>();
    const auto settings = method == AxisDesign::Method::saltelli ? saltelli_settings(spec, *design) : morris_settings(spec, *design);
    design->method = method;
    design->second_order = settings.second_order;  // (runs_per_block reads both)
    limit.check(spec, method == AxisDesign::Method::saltelli ? "n" : "trajectories",
                static_cast<double>(settings.blocks) * static_cast<double>(design->runs_per_block()));
    const auto unit = design_unit_values(settings, *design);
    Axis axis;
    axis.kind = method == AxisDesign::Method::saltelli ? Axis::Kind::saltelli : Axis::Kind::morris;
    axis.pointer = axis_pointer;
    const auto params = spec.object("params");
    for (std::size_t d = 0; d < design->dimensions(); ++d) {
        const auto& dist = design->distributions[d];
        std::vector<json> values;
        values.reserve(unit[d].size());
        for (double u : unit[d]) values.emplace_back(dist.quantile(u));
        axis.params.push_back({ParamPath::parse(design->params[d], params.pointer_to(design->params[d])), std::move(values)});
    }
    axis.design = std::move(design);
    return axis;
}

std::optional<DesignSpec> find_design(const json& document) {
    const auto axes = document.find("axes");
    if (axes == document.end() || !axes->is_array()) return std::nullopt;
    for (std::size_t i = 0; i < axes->size(); ++i) {
        const auto& axis = (*axes)[i];
        if (!axis.is_object()) continue;
        for (const auto method : {AxisDesign::Method::saltelli, AxisDesign::Method::morris}) {
            const char* key = method == AxisDesign::Method::saltelli ? "saltelli" : "morris";
            if (!axis.contains(key)) continue;
            DesignSpec spec;
            spec.axis = i;
            const InputView view(axis.at(key), "/axes/" + std::to_string(i) + "/" + key);
            spec.settings =
                method == AxisDesign::Method::saltelli ? saltelli_settings(view, spec.design) : morris_settings(view, spec.design);
            spec.design.method = method;
            spec.design.blocks = spec.settings.blocks;
            spec.design.second_order = spec.settings.second_order;
            spec.design.levels = spec.settings.levels;
            return spec;
        }
    }
    return std::nullopt;
}

}  // namespace sweep
