// The oscillator as a model plug-in: the same model as sweep's test model
// (tests/support/oscillator_model.cpp), built out of tree. A plug-in is any sweep::Model with a
// factory named in SWEEP_MODEL_PLUGIN (sweep/plugin.hpp); it sees only the model API headers, and
// reads its input through its own declarations (sweep/input_declarations.hpp), so each bound and
// default is stated once.
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "sweep/input_declarations.hpp"
#include "sweep/plugin.hpp"
#include "sweep/units.hpp"

namespace my_models {
using namespace sweep;

namespace oscillator {
namespace {

struct Params {
    double mass_kg, stiffness_n_per_m, damping_ratio, x0_m, t_end_s, dt_s;
    long long modes;
    double fail_above_stiffness;
    double sleep_s;
    std::string label;
};

// Every input path with its type, unit, default and range: the one place a bound is stated.
const std::vector<ParameterDecl>& declared_parameters() {
    static const std::vector<ParameterDecl> decls = {
        {"mass_kg", ValueType::number, "kg", 1.0, 0.0, std::nullopt, "mass", {}, true},
        {"stiffness_n_per_m", ValueType::number, "N/m", 100.0, 0.0, std::nullopt, "spring stiffness", {}, true},
        {"damping_ratio", ValueType::number, "1", 0.05, 0.0, 0.99, "fraction of critical damping"},
        {"x0_m", ValueType::number, "m", 0.01, std::nullopt, std::nullopt, "initial displacement"},
        {"t_end_s", ValueType::number, "s", 1.0, 0.0, std::nullopt, "end time", {}, true},
        {"dt_s", ValueType::number, "s", 1e-3, 0.0, std::nullopt, "time step", {}, true},
        {"modes", ValueType::integer, "1", 1, 1.0, 8.0, "how many harmonic frequencies to report"},
        {"fail_above_stiffness", ValueType::number, "N/m", nullptr, std::nullopt, std::nullopt,
         "the run throws when stiffness exceeds this (failure-capture tests); absent: never"},
        {"sleep_s", ValueType::number, "s", 0.0, 0.0, std::nullopt, "busy time before the run (timeout tests)"},
        {"label", ValueType::string, "", "a", std::nullopt, std::nullopt, "a free label", {"a", "b", "c"}},
        {"options", ValueType::object, "", nullptr, std::nullopt, std::nullopt, "free-form options (ignored); absent: none"},
    };
    return decls;
}

// JSON -> Params through the declarations: each read takes its range and default from there, so
// this function states only what the declarations cannot (dt_s below t_end_s).
Params parse(const json& input) {
    const InputView in = declarations_of<declared_parameters>().view(input);
    in.only();
    Params p;
    p.mass_kg = in.number("mass_kg");
    p.stiffness_n_per_m = in.number("stiffness_n_per_m");
    p.damping_ratio = in.number("damping_ratio");
    p.x0_m = in.number("x0_m");
    p.t_end_s = in.number("t_end_s");
    p.dt_s = in.number("dt_s");
    if (p.dt_s >= p.t_end_s) in.fail("dt_s", "time step must be smaller than t_end_s (" + format_number(p.t_end_s) + " s)");
    p.modes = in.integer("modes");
    p.fail_above_stiffness = in.number_or("fail_above_stiffness", INFINITY);  // declared without a default: no limit
    p.sleep_s = in.number("sleep_s");
    p.label = in.choice("label");
    return p;
}

double analytic(const Params& p, double t) {
    const double wn = std::sqrt(p.stiffness_n_per_m / p.mass_kg);
    const double z = p.damping_ratio;
    const double wd = wn * std::sqrt(1.0 - z * z);
    return p.x0_m * std::exp(-z * wn * t) * (std::cos(wd * t) + z * wn / wd * std::sin(wd * t));
}

enum Out : std::uint32_t { peak, final_x, analytic_final, max_error, natural_frequency, mode_frequency, steps };

class Oscillator final : public Model {
public:
    std::string_view name() const override { return "oscillator"; }
    std::string_view version() const override { return "1.0.0"; }
    std::string_view description() const override { return "damped linear oscillator with a closed form (a model plug-in)"; }

    const std::vector<ParameterDecl>& parameters() const override { return declared_parameters(); }
    const std::vector<OutputDecl>& outputs() const override {
        static const std::vector<OutputDecl> decls = {
            {"peak_displacement_m", "m", "largest |x| after t = 0", false, "peak"},
            {"final_displacement_m", "m", "x at t_end (numerical)", false, ""},
            {"analytic_final_displacement_m", "m", "x at t_end (closed form)", false, ""},
            {"max_error_m", "m", "largest |numerical - closed form|", false, ""},
            {"natural_frequency_hz", "Hz", "undamped natural frequency", false, "frequency"},
            {"mode_{i}_frequency_hz", "Hz", "i times the natural frequency", true, ""},
            {"steps", "1", "time steps taken", false, ""},
        };
        return decls;
    }
    const std::vector<SeriesDecl>& series() const override {
        static const std::vector<SeriesDecl> decls = {{"time_s", "s", "time of each step"},
                                                      {"displacement_m", "m", "x at each step"}};
        return decls;
    }

    void check(const json& input) const override { parse(input); }

    RunResult run(const json& input, const RunContext& context) const override {
        const Params p = parse(input);
        if (p.stiffness_n_per_m > p.fail_above_stiffness) {
            throw std::runtime_error("stiffness " + format_number(p.stiffness_n_per_m) + " N/m is above fail_above_stiffness");
        }
        RunResult result;
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(p.sleep_s);
        while (std::chrono::steady_clock::now() < until) {
            if (context.expired()) {
                result.fail(Outcome::timeout, "run exceeded its time budget");
                return result;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        // RK4 on (x, v)
        const double k = p.stiffness_n_per_m, m = p.mass_kg;
        const double c = 2.0 * p.damping_ratio * std::sqrt(k * m);
        auto accel = [&](double x, double v) { return -(c * v + k * x) / m; };
        double x = p.x0_m, v = 0.0, t = 0.0, peak_x = 0.0, err = 0.0;
        const auto n = static_cast<long long>(std::llround(p.t_end_s / p.dt_s));
        const double h = p.t_end_s / static_cast<double>(n);
        std::vector<double> ts, xs;
        if (context.want_series) {
            ts.push_back(0.0);
            xs.push_back(x);
        }
        for (long long i = 0; i < n; ++i) {
            const double k1x = v, k1v = accel(x, v);
            const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
            const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
            const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
            x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
            v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
            t = static_cast<double>(i + 1) * h;
            peak_x = std::max(peak_x, std::abs(x));
            err = std::max(err, std::abs(x - analytic(p, t)));
            if (context.want_series) {
                ts.push_back(t);
                xs.push_back(x);
            }
        }
        const double fn = std::sqrt(k / m) / (2.0 * units::pi);
        result.set(peak, peak_x);
        result.set(final_x, x);
        result.set(analytic_final, analytic(p, t));
        result.set(max_error, err);
        result.set(natural_frequency, fn);
        for (int i = 1; i <= p.modes; ++i) result.set(mode_frequency, i, static_cast<double>(i) * fn);
        result.set(steps, static_cast<double>(n));
        if (context.want_series) {
            result.series.push_back({0, std::move(ts)});
            result.series.push_back({1, std::move(xs)});
        }
        return result;
    }
};

}  // namespace
}  // namespace oscillator

std::shared_ptr<const Model> make_oscillator_model() { return std::make_shared<oscillator::Oscillator>(); }

}  // namespace my_models

SWEEP_MODEL_PLUGIN(my_models::make_oscillator_model)
