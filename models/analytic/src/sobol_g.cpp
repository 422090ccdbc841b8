// The `sobol_g` model: y = prod_i (|4 x_i - 2| + a_i) / (1 + a_i) (Saltelli & Sobol' 1995), x_i on
// [0, 1]: the smaller a_i, the more x_i matters (a_i = 0 important, a_i = 99 negligible). The
// number of inputs k is the length of `a`, at most `max_inputs`.
#include <string>

#include "models/analytic/indices.hpp"
#include "models/analytic/plugin.hpp"
#include "sweep/input_declarations.hpp"

namespace sweep::models {
namespace {

using analytic::sobol_g;
using analytic::sobol_g_indices;

constexpr std::size_t max_inputs = 20;
const std::vector<double> default_a = {0.0, 1.0, 4.5, 9.0, 99.0, 99.0};

std::string input_name(std::size_t i) { return "x" + std::to_string(i + 1); }

struct Params {
    std::vector<double> x, a;
};

const std::vector<ParameterDecl>& declared_parameters() {
    static const std::vector<ParameterDecl> decls = [] {
        std::vector<ParameterDecl> d = {{.path = "a",
                                         .type = ValueType::array,
                                         .unit = "1",
                                         .default_value = default_a,
                                         .description = "coefficients a_i >= 0, one per input (k = length, at most 20)"}};
        d.push_back({.path = "a[]", .type = ValueType::number, .unit = "1", .minimum = 0.0, .description = "coefficient a_i"});
        for (std::size_t i = 0; i < max_inputs; ++i) {
            d.push_back(
                {.path = input_name(i),
                 .type = ValueType::number,
                 .unit = "1",
                 .default_value = 0.5,
                 .minimum = 0.0,
                 .maximum = 1.0,
                 .description = "input " + std::to_string(i + 1) + " (only with at least " + std::to_string(i + 1) + " coefficients)"});
        }
        return d;
    }();
    return decls;
}

// The bounds and defaults are the declarations'.
Params parse(const json& input) {
    const InputView in = declarations_of<declared_parameters>().view(input);
    in.only();
    Params p;
    p.a = in.numbers("a", {}, 1);
    if (p.a.size() > max_inputs) in.fail("a", "expected at most " + std::to_string(max_inputs) + " coefficients, got " + std::to_string(p.a.size()));
    for (std::size_t i = 0; i < max_inputs; ++i) {
        if (i >= p.a.size()) {
            if (in.has(input_name(i))) {
                in.fail(input_name(i), "the function has " + std::to_string(p.a.size()) + " inputs (one per coefficient in a)");
            }
            continue;
        }
        p.x.push_back(in.number(input_name(i)));
    }
    return p;
}

std::string indices_text() {
    const auto s = sobol_g_indices(default_a);
    std::string first, total;
    for (std::size_t i = 0; i < default_a.size(); ++i) {
        first += (i ? ", " : "") + format_number(s.first[i]);
        total += (i ? ", " : "") + format_number(s.total[i]);
    }
    return "V_i = 1/(3 (1 + a_i)^2), V = prod (1 + V_i) - 1, S1_i = V_i / V, ST_i = V_i prod_{j!=i} (1 + V_j) / V; for the default a: S1 = (" +
           first + "), ST = (" + total + ")";
}

class SobolG final : public Model {
public:
    std::string_view name() const override { return "sobol_g"; }
    std::string_view version() const override { return "1.0.0"; }
    std::string_view description() const override {
        return "Saltelli & Sobol' (1995) G function y = prod (|4 x_i - 2| + a_i) / (1 + a_i) (analytic Sobol' indices)";
    }

    const std::vector<ParameterDecl>& parameters() const override { return declared_parameters(); }
    const std::vector<OutputDecl>& outputs() const override {
        static const std::vector<OutputDecl> decls = {{"y", "1", "the function's value; " + indices_text(), false, ""}};
        return decls;
    }

    void check(const json& input) const override { parse(input); }

    RunResult run(const json& input, const RunContext&) const override {
        const Params p = parse(input);
        RunResult result;
        result.set(0, sobol_g(p.x, p.a));
        return result;
    }

    double default_time_budget_s() const override { return 10.0; }
};

}  // namespace

std::shared_ptr<const Model> make_sobol_g_model() { return std::make_shared<SobolG>(); }

}  // namespace sweep::models
