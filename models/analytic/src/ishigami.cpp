// The `ishigami` model: y = sin x1 + a sin^2 x2 + b x3^4 sin x1 (Ishigami & Homma 1990), the usual
// check of a variance-based sensitivity method: strongly non-linear, with an input (x3) that acts
// only through an interaction.
#include <numbers>
#include <string>

#include "models/analytic/indices.hpp"
#include "models/analytic/plugin.hpp"
#include "sweep/input_declarations.hpp"
#include "sweep/parameter_builder.hpp"

namespace sweep::models {
namespace {

using analytic::ishigami;
using analytic::ishigami_indices;

struct Params {
    double x1, x2, x3, a, b;
};

ParameterDecl input_decl(const char* name, const char* role) {
    constexpr double pi = std::numbers::pi;
    return {.path = name, .type = ValueType::number, .unit = "1", .default_value = 0.0, .description = role,
            .usual_minimum = -pi, .usual_maximum = pi,
            .usual_hint = "the analytic indices are for x_i uniform on [-pi, pi]"};
}

const std::vector<ParameterDecl>& declared_parameters() {
    static const std::vector<ParameterDecl> decls = {
        input_decl("x1", "first input (sin x1 and its interaction with x3)"),
        input_decl("x2", "second input (a sin^2 x2: additive)"),
        input_decl("x3", "third input (acts only through b x3^4 sin x1)"),
        {.path = "a", .type = ValueType::number, .unit = "1", .default_value = 7.0, .description = "weight of sin^2 x2"},
        {.path = "b", .type = ValueType::number, .unit = "1", .default_value = 0.1, .description = "weight of x3^4 sin x1"},
    };
    return decls;
}

// The defaults are the declarations'.
Params parse(const json& input) {
    const InputView in = declarations_of<declared_parameters>().view(input);
    in.only();
    return {in.number("x1"), in.number("x2"), in.number("x3"), in.number("a"), in.number("b")};
}

std::string indices_text() {
    const double a = declare::declaration(declared_parameters(), "a").default_value.get<double>();
    const double b = declare::declaration(declared_parameters(), "b").default_value.get<double>();
    const auto s = ishigami_indices(a, b);
    return "for a = " + format_number(a) + ", b = " + format_number(b) + " and x_i uniform on [-pi, pi]: S1 = (" +
           format_number(s.first[0]) + ", " + format_number(s.first[1]) + ", 0), ST = (" + format_number(s.total[0]) + ", " +
           format_number(s.total[1]) + ", " + format_number(s.total[2]) + "), Var y = " + format_number(s.variance);
}

class Ishigami final : public Model {
public:
    std::string_view name() const override { return "ishigami"; }
    std::string_view version() const override { return "1.0.0"; }
    std::string_view description() const override {
        return "Ishigami & Homma (1990) test function y = sin x1 + a sin^2 x2 + b x3^4 sin x1 (analytic Sobol' indices)";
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
        result.set(0, ishigami(p.x1, p.x2, p.x3, p.a, p.b));
        return result;
    }

    double default_time_budget_s() const override { return 10.0; }
};

}  // namespace

std::shared_ptr<const Model> make_ishigami_model() { return std::make_shared<Ishigami>(); }

}  // namespace sweep::models
