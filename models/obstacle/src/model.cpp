// The obstacle model as the engine sees it: check() and run() around cross(); the declarations are
// in declarations.cpp.
#include <cmath>
#include <cstdio>
#include <string>

#include "models/obstacle/crossing.hpp"
#include "models/obstacle/declarations.hpp"
#include "models/obstacle/importer.hpp"
#include "models/obstacle/input.hpp"
#include "models/obstacle/plugin.hpp"
#include "sweep/units.hpp"

#if SWEEP_HAVE_OBSTACLE_TABLE
#include "models/obstacle/table_commands.hpp"
#endif

namespace sweep::models::obstacle {
namespace {

// A solve that ended above its tolerance: where, which solve, how far.
std::string residual_message(const char* solve, const char* sum, const char* unit, const CrossingResult::Residual& r) {
    char buffer[320];
    std::snprintf(buffer, sizeof buffer,
                  "%s ended above its tolerance at %d position(s): worst %s = %.4g %s > ACC = %.4g %s at position %d "
                  "(CG x' = %.2f in)",
                  solve, r.positions, sum, r.worst_ssq, unit, r.acc, unit, r.worst_position, r.worst_x_cg);
    return buffer;
}

class ObstacleModel final : public Model {
public:
    std::string_view name() const override { return "obstacle"; }
    std::string_view version() const override { return "1.0.0"; }
    std::string_view description() const override {
        return "NRMM OBS78B obstacle crossing (NRMM User's Guide Vol. II): clearance and tractive force over a mound or ditch";
    }
    const std::vector<ParameterDecl>& parameters() const override { return declared_parameters(); }
    const std::vector<OutputDecl>& outputs() const override { return declared_outputs().decls; }
    const std::vector<SeriesDecl>& series() const override { return declared_series().decls; }
    const std::vector<OutcomeDecl>& outcomes() const override { return declared_outcomes(); }
    std::vector<Importer> importers() const override {
        std::vector<Importer> out{obs78b_vehicle_importer()};
#if SWEEP_HAVE_OBSTACLE_TABLE
        for (auto& i : sweep::models::obstacle::table::importers()) out.push_back(std::move(i));
#endif
        return out;
    }
    std::vector<Command> commands() const override {
        std::vector<Command> out;
#if SWEEP_HAVE_OBSTACLE_TABLE
        for (auto& c : sweep::models::obstacle::table::commands()) out.push_back(std::move(c));
#endif
        return out;
    }
    void check(const json& input) const override { (void)parse_input(input); }
    RunResult run(const json& input, const RunContext& context) const override;
    double default_time_budget_s() const override { return 60.0; }
};

RunResult ObstacleModel::run(const json& input, const RunContext& context) const {
    const RunInput in = parse_input(input);
    const Vehicle vehicle = preprocess(in.vehicle, {in.options.angle_snap});
    const CrossingResult r = cross(vehicle, in.terrain, in.obstacle, in.grade_percent, in.options, context.want_series,
                                   [&context] { return context.expired(); });
    RunResult out;
    using F = CrossingResult::Failure;
    if (r.failure != F::none) {
        out.fail(r.failure == F::timeout ? Outcome::timeout
                 : r.failure == F::diverged ? Outcome::diverged
                                            : Outcome::not_converged,
                 r.message);
        return out;
    }
    // Flags 2 and 3 are rows the listing did not print as numbers (Sec. 4.3 U20; D18, U14): kept as
    // computed, but flagged. Flag 1 (flat ground) is a clean row.
    if (r.flag == RowFlag::beyond_vertical) out.flag("beyond_vertical", r.message);
    else if (r.flag == RowFlag::solver_failure) out.flag(r.moveb_aborted ? "moveb_aborted" : "solver_failure", r.message);
    else if (r.flag != RowFlag::normal) out.message = r.message;
    if (r.moveb_residual.positions > 0) out.flag("moveb_residual", residual_message("MOVEB", "sum ELEV^2", "in^2", r.moveb_residual));
    if (r.forces_residual.positions > 0) out.flag("forces_residual", residual_message("FORCES (EQSOL)", "sum f^2", "lb^2", r.forces_residual));
    const Outputs& o = declared_outputs();
    out.set(o.clrmin, r.clrmin_in);
    out.set(o.foomax, r.foomax_lb);
    out.set(o.foo, r.foo_lb);
    out.set(o.flag, static_cast<double>(static_cast<int>(r.flag)));
    out.set(o.hovals, std::fabs(in.obstacle.height_in));
    out.set(o.avals, in.obstacle.approach_angle_deg * units::deg_to_rad);
    out.set(o.wvals, in.obstacle.width_in);
    const double nan = std::nan("");
    const bool ran = r.flag != RowFlag::beyond_vertical;
    out.set(o.clrmin_location, ran ? r.clrmin_where : nan);
    out.set(o.clrmin_position, ran ? r.clrmin_position : nan);
    out.set(o.foomax_position, ran ? r.foomax_position : nan);
    out.set(o.positions, r.positions);
    out.set(o.step, ran ? r.step_in : nan);
    out.set(o.max_forces_ssq, ran ? r.max_forces_ssq : nan);
    out.set(o.last_forces_ssq, ran ? r.last_forces_ssq : nan);
    out.set(o.forces_failed, r.forces_failures);
    out.set(o.max_moveb_ssq, ran ? r.max_moveb_ssq : nan);
    out.set(o.weight, -(vehicle.cg_force_z_lb[0] + (vehicle.unit_count == 2 ? vehicle.cg_force_z_lb[1] : 0.0)));
    if (context.want_series && r.history) {
        const History& h = *r.history;
        const SeriesOutputs& s = declared_series();
        out.series = {{s.x_cg, h.x_cg_in}, {s.z_cg, h.z_cg_in}, {s.pitch, h.pitch_rad},
                      {s.clearance, h.clearance_in}, {s.fsum, h.fsum_lb}, {s.ctf, h.traction_coefficient},
                      {s.fn_front, h.support_normal_force_lb[0]}, {s.fn_rear, h.support_normal_force_lb[1]},
                      {s.fn_trailer, h.support_normal_force_lb[2]}};
    }
    return out;
}

}  // namespace
}  // namespace sweep::models::obstacle

namespace sweep::models {

std::shared_ptr<const sweep::Model> make_obstacle_model() {
    return std::make_shared<const sweep::models::obstacle::ObstacleModel>();
}

}  // namespace sweep::models
