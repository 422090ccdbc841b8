// The train model as the engine sees it: declarations, check(), run() and the train-deck importer.
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "models/train/declarations.hpp"
#include "models/train/importer.hpp"
#include "models/train/input.hpp"
#include "models/train/plugin.hpp"
#include "models/train/simulation.hpp"

namespace sweep::models {
namespace {

using namespace sweep::models::train;

std::string format(double v) {
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str();
}

void put_series(RunResult& result, const Simulation& sim, const Problem& problem) {
    const int nc = static_cast<int>(problem.cars.size());
    const SeriesOutputs& ser = declared_series();
    const auto add = [&](std::uint32_t which, auto&& value_of) {
        SeriesValue s{which, {}};
        s.values.reserve(sim.prints.size() * static_cast<std::size_t>(nc));
        for (const auto& rec : sim.prints) {
            for (int i = 1; i <= nc; ++i) s.values.push_back(value_of(rec, i));
        }
        result.series.push_back(std::move(s));
    };
    SeriesValue times{ser.print_time, {}};
    SeriesValue ihlf{ser.print_ihlf, {}};
    for (const auto& rec : sim.prints) {
        times.values.push_back(rec.t_s);
        ihlf.values.push_back(rec.ihlf);
    }
    result.series.push_back(std::move(times));
    result.series.push_back(std::move(ihlf));
    const auto state = [&](std::uint32_t which, const char* name) {
        add(which, [&](const PrintRecord& rec, int i) { return printed_value(rec, problem.dof, nc, name, i); });
    };
    state(ser.car_x, "X");
    state(ser.car_velocity, "DX");
    state(ser.car_y, "Y");
    state(ser.car_vertical_velocity, "DY");
    state(ser.car_pitch, "TH");
    state(ser.car_pitch_rate, "DTH");
    if (has_lading(problem.dof)) {
        state(ser.lading_x, "XL");
        state(ser.lading_velocity, "DXL");
    }
    if (has_trucks(problem.dof)) {
        state(ser.front_truck_x, "XF");
        state(ser.front_truck_velocity, "DXF");
        state(ser.rear_truck_x, "XR");
        state(ser.rear_truck_velocity, "DXR");
    }
    add(ser.coupler_force, [](const PrintRecord& rec, int i) { return rec.forces.p[i + 1]; });
    add(ser.coupler_x1, [](const PrintRecord& rec, int i) { return rec.forces.x1[i]; });
    add(ser.coupler_x2, [](const PrintRecord& rec, int i) { return rec.forces.x2[i]; });
    add(ser.coupler_xc, [](const PrintRecord& rec, int i) { return rec.forces.xc[i]; });
    add(ser.vertical_coupler_force, [](const PrintRecord& rec, int i) { return rec.forces.v[i + 1]; });
    add(ser.lading_force, [](const PrintRecord& rec, int i) { return rec.forces.fl[i]; });
    add(ser.front_truck_horizontal_force, [](const PrintRecord& rec, int i) { return rec.forces.fh[i]; });
    add(ser.rear_truck_horizontal_force, [](const PrintRecord& rec, int i) { return rec.forces.rh[i]; });
    add(ser.front_truck_vertical_force, [](const PrintRecord& rec, int i) { return rec.forces.ft[i]; });
    add(ser.rear_truck_vertical_force, [](const PrintRecord& rec, int i) { return rec.forces.rt[i]; });
    add(ser.front_center_plate_displacement, [](const PrintRecord& rec, int i) { return rec.forces.fd[i]; });
    add(ser.rear_center_plate_displacement, [](const PrintRecord& rec, int i) { return rec.forces.rd[i]; });
    add(ser.coupler_offset, [](const PrintRecord& rec, int i) { return rec.forces.sp[i]; });
    add(ser.front_truck_separated, [](const PrintRecord& rec, int i) { return double(rec.forces.ift[i]); });
    add(ser.rear_truck_separated, [](const PrintRecord& rec, int i) { return double(rec.forces.irt[i]); });
    add(ser.coupler_disengaged_flag, [](const PrintRecord& rec, int i) { return double(rec.forces.icd[i]); });
}

void put_scalars(RunResult& result, const Simulation& sim, const Problem& problem) {
    const Outputs& o = declared_outputs();
    const auto impacted = static_cast<std::size_t>(problem.impacted_car - 2);
    const CouplerSummary& ic = sim.couplers[impacted];
    result.set(o.impacted_buff_force, ic.buff.value);
    result.set(o.impacted_buff_time, ic.buff.time_s);
    result.set(o.impacted_draft_force, ic.draft.value);
    result.set(o.impacted_draft_time, ic.draft.time_s);
    for (std::size_t k = 0; k < sim.couplers.size(); ++k) {
        const auto i = static_cast<std::int32_t>(k + 1);
        const CouplerSummary& c = sim.couplers[k];
        result.set(o.coupler_buff_force, i, c.buff.value);
        result.set(o.coupler_buff_time, i, c.buff.time_s);
        result.set(o.coupler_draft_force, i, c.draft.value);
        result.set(o.coupler_draft_time, i, c.draft.time_s);
        result.set(o.coupler_disengaged, i, c.disengaged ? 1.0 : 0.0);
        result.set(o.coupler_disengagement_time, i, c.disengagement_time_s);
    }
    for (std::size_t k = 0; k < sim.cars.size(); ++k) {
        const auto i = static_cast<std::int32_t>(k + 1);
        const CarSummary& c = sim.cars[k];
        result.set(o.car_peak_front_truck, i, c.peak_front_truck_kips);
        result.set(o.car_peak_rear_truck, i, c.peak_rear_truck_kips);
        result.set(o.car_front_liftoff_time, i, c.front_liftoff_time_s);
        result.set(o.car_rear_liftoff_time, i, c.rear_liftoff_time_s);
        result.set(o.car_front_separation_time, i, c.front_separation_time_s);
        result.set(o.car_rear_separation_time, i, c.rear_separation_time_s);
        result.set(o.car_max_lading_displacement, i,
                   has_lading(problem.dof) ? c.max_lading_displacement_in : std::nan(""));
        result.set(o.car_final_velocity, i, c.final_velocity_in_per_s);
    }
    result.set(o.derivative_calls, static_cast<double>(sim.rkgs.stats.derivative_calls));
    result.set(o.step_halvings, static_cast<double>(sim.rkgs.stats.error_halvings));
    result.set(o.max_ihlf, sim.rkgs.stats.max_ihlf);
    result.set(o.accepted_steps, static_cast<double>(sim.rkgs.stats.accepted_steps));
}

// A coupler or truck force beyond 1000 times the whole consist's weight is no impact force but an
// integration that went astray (e.g. an increment far above the report's 0.002 s with an error bound
// that accepts every step): sweep's own bound, as DYMOL's blow-up test, not the report's.
std::optional<std::string> implausible_force(const Simulation& sim, const Problem& problem) {
    double consist_kips = 0.0;
    for (const Car& c : problem.cars) consist_kips += c.weight_kips + c.lading_weight_kips + 2.0 * c.truck_weight_kips;
    const double bound = 1000.0 * consist_kips;
    auto message = [&](const std::string& what, double force) {
        return what + " reached " + format(force) + " kips, more than 1000 times the consist's weight (" + format(consist_kips) +
               " kips): the integration went astray; use a smaller integration.step_s or accuracy (the report's example: " +
               "0.002 s and 0.1)";
    };
    for (std::size_t k = 0; k < sim.couplers.size(); ++k) {
        const auto& c = sim.couplers[k];
        const double peak = std::max(std::fabs(c.buff.value), std::fabs(c.draft.value));
        if (!(peak <= bound)) return message("coupler " + std::to_string(k + 1) + " force", peak);
    }
    for (std::size_t k = 0; k < sim.cars.size(); ++k) {
        const auto& c = sim.cars[k];
        const double peak = std::max(std::fabs(c.peak_front_truck_kips), std::fabs(c.peak_rear_truck_kips));
        if (!(peak <= bound)) return message("car " + std::to_string(k + 1) + " truck force", peak);
    }
    return std::nullopt;
}

class TrainModel final : public Model {
public:
    std::string_view name() const override { return "train"; }
    std::string_view version() const override { return "1.0.0"; }
    std::string_view description() const override {
        return "Yin (1980) longitudinal-vertical train action model, FRA/ORD-76/278: railcar impact with draft "
               "gear hysteresis, truck lift-off and coupler override";
    }
    const std::vector<ParameterDecl>& parameters() const override { return declared_parameters(); }
    const std::vector<OutputDecl>& outputs() const override { return declared_outputs().decls; }
    const std::vector<SeriesDecl>& series() const override { return declared_series().decls; }
    const std::vector<OutcomeDecl>& outcomes() const override {
        static const std::vector<OutcomeDecl> decls = {
            {"step_underflow", "failed", "RKGS IHLF = 11: the step-doubling error stayed above PRMT(4) after 10 bisections",
             "FRA/ORD-76/278 Sec. 5 (RKGS): \"If IHLF becomes greater than 10, Subroutine RKGSM returns with error message IHLF = 11\""},
            {"error", "failed", "RKGS IHLF = 12 or 13: a zero increment, or one of the wrong sign",
             "FRA/ORD-76/278 Sec. 5 (RKGS): IHLF = 12 (PRMT(3) = 0), 13 (SIGN(PRMT(3)) != SIGN(PRMT(2) - PRMT(1)))"},
            {"diverged", "failed",
             "a non-finite state, or a coupler or truck force above 1000 times the consist's weight (an integration gone astray)",
             "sweep (the report has no test)"},
            {"timeout", "failed", "the run's time budget ran out", "sweep"},
        };
        return decls;
    }
    std::vector<Importer> importers() const override {
        return {Importer{"train-deck", "Yin's card-image input deck (6I5 card, 8F10.0 cards) into a train study",
                         [](const std::filesystem::path& file) { return import_deck(file); }}};
    }
    void check(const json& input) const override { static_cast<void>(parse_problem(input)); }
    RunResult run(const json& input, const RunContext& context) const override {
        const Problem problem = parse_problem(input);
        SimulationOptions options;
        options.record_prints = context.want_series;
        options.context = &context;
        const Simulation sim = simulate(problem, options);
        RunResult result;
        if (sim.timed_out) {
            result.fail(Outcome::timeout, "time budget exceeded at t = " + format(sim.rkgs.x) + " s of " +
                                              format(problem.integration.t_end_s) + " s");
            return result;
        }
        if (sim.diverged) {
            result.fail(Outcome::diverged, "state became NaN or infinite near t = " + format(sim.diverged_at_s) + " s");
            return result;
        }
        switch (sim.rkgs.status) {
        case RkgsStatus::ok: break;
        case RkgsStatus::step_underflow:
            result.fail(Outcome::step_underflow,
                        "RKGS IHLF = 11: error " + format(sim.rkgs.delt) + " still above the bound " +
                            format(problem.integration.accuracy) + " after 10 halvings (increment " +
                            format(sim.rkgs.h) + " s) at t = " + format(sim.rkgs.x) + " s");
            return result;
        case RkgsStatus::zero_step:
        case RkgsStatus::wrong_sign:
        case RkgsStatus::stopped:
            result.fail(Outcome::error, "RKGS stopped with IHLF = " + std::to_string(int(sim.rkgs.status)) +
                                            " at t = " + format(sim.rkgs.x) + " s");
            return result;
        }
        if (const auto why = implausible_force(sim, problem)) {
            result.fail(Outcome::diverged, *why);
            return result;
        }
        put_scalars(result, sim, problem);
        if (context.want_series) put_series(result, sim, problem);
        return result;
    }
};

}  // namespace

std::shared_ptr<const sweep::Model> make_train_model() { return std::make_shared<TrainModel>(); }

}  // namespace sweep::models
