#include <cmath>

#include "models/dymol/declarations.hpp"
#include "models/dymol/importer.hpp"
#include "models/dymol/input.hpp"
#include "models/dymol/plugin.hpp"
#include "models/dymol/profile_pipeline.hpp"
#include "models/dymol/simulation.hpp"

namespace sweep::models {
namespace {

using namespace sweep::models::dymol;

class DymolModel final : public Model {
public:
    std::string_view name() const override { return "dymol"; }
    std::string_view version() const override { return "1.0.0"; }
    std::string_view description() const override {
        return "DYMOL (Ahmad & Lytton, TTI Research Report 164-2): dynamic wheel loads of a two-axle vehicle "
               "crossing a grade crossing or bumps, 11 DOF with a flexible pavement";
    }
    const std::vector<ParameterDecl>& parameters() const override { return declared_parameters(); }
    const std::vector<OutputDecl>& outputs() const override { return declared_outputs().decls; }
    const std::vector<SeriesDecl>& series() const override { return declared_series().decls; }
    const std::vector<OutcomeDecl>& outcomes() const override {
        static const std::vector<OutcomeDecl> decls = {
            {"not_converged", "failed",
             "the Newmark iteration of a step still changed an acceleration by more than CLOTOL after the pass cap, on more "
             "steps than solver.max_unconverged_steps allows; the message suggests a smaller profile.spacing_in",
             "DYMOL listing, CLASS1: \"CHECK FOR CONVERGENCE\" of every acceleration against CLOTOL"},
            {"diverged", "failed", "a non-finite state, or a tire force above 1000 times the vehicle weight",
             "sweep (the listing has no test)"},
            {"timeout", "failed", "the run's time budget ran out", "sweep"},
        };
        return decls;
    }
    double default_time_budget_s() const override { return 120.0; }

    std::vector<Importer> importers() const override {
        return {{"dymol-deck", "DYMOL card deck (cards 1-29 of Report 164-2) -> study, one run per case",
                 [](const std::filesystem::path& file) { return deck_study(file); }}};
    }

    void check(const json& input) const override {
        const Params params = parse_params(input);
        (void)load_measured_profile(params);
    }

    RunResult run(const json& input, const RunContext& context) const override {
        const Params params = parse_params(input);
        const auto measured = load_measured_profile(params);
        const WheelPaths excitation = wheel_path_excitation(params, measured ? &*measured : nullptr);
        SimulationOptions options;
        options.want_series = context.want_series;
        const SimulationResult sim = simulate(params, excitation, context, options);

        RunResult result;
        if (sim.outcome != Outcome::ok) {
            result.fail(sim.outcome, sim.message);
            return result;
        }
        const Outputs& o = declared_outputs();
        for (std::size_t w = 0; w < wheel_count; ++w) {
            const WheelStats& s = sim.wheels[w];
            result.set(o.peak_load[w], s.peak_lb);
            result.set(o.min_load[w], s.min_lb);
            result.set(o.peak_time[w], s.peak_time_s);
            result.set(o.load_coefficient[w], s.peak_lb / params.static_load_lb(static_cast<Wheel>(w)));
            result.set(o.liftoff_steps[w], static_cast<double>(s.liftoff_steps));
        }
        result.set(o.maysmeter, sim.maysmeter_in);
        result.set(o.steps, static_cast<double>(sim.steps));
        result.set(o.output_steps, static_cast<double>(sim.output_steps));
        result.set(o.max_passes, static_cast<double>(sim.max_passes));
        result.set(o.mean_passes, sim.mean_passes);
        result.set(o.convergence_failures, static_cast<double>(sim.unconverged_steps));
        result.set(o.time_step, sim.time_step_s);
        if (context.want_series) {
            const Series& s = sim.series;
            const SeriesOutputs& i = declared_series();
            result.series.push_back({i.time, s.time_s});
            result.series.push_back({i.distance, s.distance_in});
            for (std::size_t w = 0; w < wheel_count; ++w) result.series.push_back({i.excitation[w], s.excitation_in[w]});
            for (std::size_t w = 0; w < wheel_count; ++w) result.series.push_back({i.load[w], s.load_lb[w]});
            result.series.push_back({i.maysmeter, s.maysmeter_in});
        }
        return result;
    }
};

}  // namespace

std::shared_ptr<const Model> make_dymol_model() { return std::make_shared<const DymolModel>(); }

}  // namespace sweep::models
