// The obstacle model: declarations, check() and run() around cross().
#include <cmath>
#include <cstdio>
#include <string>

#include "models/obstacle/crossing.hpp"
#include "models/obstacle/importer.hpp"
#include "models/obstacle/params.hpp"
#include "models/obstacle/plugin.hpp"
#include "sweep/parameter_builder.hpp"
#include "sweep/units.hpp"

#if SWEEP_HAVE_OBSTACLE_TABLE
#include "models/obstacle/table_commands.hpp"
#endif

namespace sweep::obstacle {
namespace {

enum Out : std::uint32_t {
    out_clrmin, out_foomax, out_foo, out_flag, out_hovals, out_avals, out_wvals, out_clrmin_location,
    out_clrmin_position, out_foomax_position, out_positions, out_step, out_max_forces_ssq, out_last_forces_ssq,
    out_forces_failed, out_max_moveb_ssq, out_weight,
};
enum Ser : std::uint32_t {
    ser_x_cg, ser_z_cg, ser_pitch, ser_clearance, ser_fsum, ser_ctf, ser_fn_front, ser_fn_rear, ser_fn_trailer,
};

std::vector<ParameterDecl> support_decls(const std::string& base) {
    using namespace sweep::declare;
    return {
        string(base + ".name").by_default("").doc("label of the support"),
        number(base + ".x_in", "in").doc("ELL: support point forward of the hitch"),
        number(base + ".radius_in", "in").above(0).doc("EFFRAD: loaded wheel radius (> 0; tracked: incl. track)"),
        number(base + ".load_lb", "lb").at_least(0).doc("EQUILF: empty static load on the support (both wheels of a bogie)"),
        any(base + ".powered").by_default(false).doc("IP: powered wheel(s): a boolean, or [front, rear] for a bogie"),
        any(base + ".braked").by_default(false).doc("IB: braked wheel(s): a boolean, or [front, rear] for a bogie"),
        object(base + ".bogie").doc("present for a bogie (SFLAG = 1): two wheels on a pivoting beam"),
        number(base + ".bogie.width_in", "in").above(0).doc("BWIDTH: bogie wheel spacing"),
        number(base + ".bogie.limit_up_deg", "deg").between(-90, 90).doc("BALMU: CCW (front wheel up) beam limit, relative to the frame"),
        number(base + ".bogie.limit_down_deg", "deg").between(-90, 90).doc("BALMD: CW beam limit (below limit_up_deg)"),
    };
}

std::vector<ParameterDecl> payload_decls(const std::string& base) {
    using namespace sweep::declare;
    return {
        object(base).doc("payload (DELTW, DEE, ZEE)"),
        number(base + ".weight_lb", "lb").by_default(0.0).at_least(0).doc("DELTW: payload weight"),
        number(base + ".x_in", "in").by_default(0.0).doc("DEE: payload CG forward of the hitch"),
        number(base + ".z_in", "in").by_default(0.0).at_least(0).doc("ZEE: payload CG above ground"),
    };
}

std::vector<ParameterDecl> make_parameters() {
    using namespace sweep::declare;
    std::vector<ParameterDecl> p = {
        object("vehicle").doc("the vehicle (configs/vehicles/*.json)"),
        string("vehicle.title").by_default("").doc("vehicle identification"),
        string("vehicle.label").by_default("").doc("provenance label (e.g. RECONSTRUCTED)"),
        string("vehicle.source").by_default("").doc("where the data comes from"),
        any("vehicle.notes").doc("free-form notes (ignored)"),
        object("vehicle.units").doc("unit system: {length: in, force: lb, angle: deg}"),
        string("vehicle.units.length").by_default("in").one_of({"in"}).doc("length unit"),
        string("vehicle.units.force").by_default("lb").one_of({"lb"}).doc("force unit"),
        string("vehicle.units.angle").by_default("deg").one_of({"deg"}).doc("angle unit"),
        string("vehicle.type").one_of({"wheeled", "tracked"}).doc("NVEH: wheeled or tracked"),
        string("vehicle.track").one_of({"girderized", "flexible"}).doc("NFL (tracked only): girderized (rigid) or flexible"),
        integer("vehicle.unit_count", "").by_default(1).between(1, 2).doc("NUNITS: 1, or 2 with a trailer"),
        number("vehicle.hitch_height_in", "in").at_least(0).doc("REFHT1: hitch height above ground, empty, at rest"),
        number("vehicle.cg_height_in", "in").at_least(0).doc("CGZ1: empty prime-mover CG above ground"),
        array("vehicle.supports").doc("the 2 prime-mover supports, front first"),
        array("vehicle.bottom_profile").doc("XCLC1/YCLC1: bottom-profile points front to rear, at or ahead of the hitch"),
        number("vehicle.bottom_profile[].x_in", "in").at_least(0).doc("point forward of the hitch"),
        number("vehicle.bottom_profile[].z_in", "in").doc("point height above ground"),
        array("vehicle.spridlers").doc("tracked only: front and rear sprocket/idler (supports 4, 5)"),
        string("vehicle.spridlers[].name").by_default("").doc("label"),
        number("vehicle.spridlers[].x_in", "in").doc("ELL(4|5): centre forward of the hitch"),
        number("vehicle.spridlers[].z_in", "in").at_least(0).doc("ZS(4|5): centre height above ground"),
        number("vehicle.spridlers[].radius_in", "in").above(0).doc("EFFRAD(4|5): radius (> 0)"),
        boolean("vehicle.spridlers[].powered").by_default(false).doc("IP(4|5,1): read, not used by OBS78B"),
        boolean("vehicle.spridlers[].braked").by_default(false).doc("IB(4|5,1): read, not used by OBS78B"),
        object("vehicle.trailer").doc("unit_count = 2 only: the trailer (unit 2)"),
        number("vehicle.trailer.tongue_weight_lb", "lb").at_least(0).doc("HTCHF2: vertical hitch force at rest"),
        number("vehicle.trailer.cg_height_in", "in").at_least(0).doc("CGZ2: empty trailer CG above ground"),
        object("vehicle.trailer.support").doc("support 3 (x_in < 0: behind the hitch)"),
        array("vehicle.trailer.bottom_profile").doc("XCLC2/YCLC2: trailer bottom profile front to rear, behind the hitch"),
        number("vehicle.trailer.bottom_profile[].x_in", "in").at_most(0).doc("point forward of the hitch (<= 0)"),
        number("vehicle.trailer.bottom_profile[].z_in", "in").doc("point height above ground"),
        object("terrain").doc("terrain-vehicle data (the control file)"),
        string("terrain.description").by_default("").doc("free text"),
        object("terrain.rolling_resistance").doc("RTOW per assembly: front, rear, trailer"),
        object("terrain.friction").doc("FMU per assembly (unused by OBS78B)"),
        number("terrain.rolling_resistance.front", "1").by_default(0.0).between(0, 1).doc("RTOW(1): rolling-resistance coefficient, front support"),
        number("terrain.rolling_resistance.rear", "1").by_default(0.0).between(0, 1).doc("RTOW(2): rolling-resistance coefficient, rear support"),
        number("terrain.rolling_resistance.trailer", "1").by_default(0.0).between(0, 1).doc("RTOW(3): rolling-resistance coefficient, trailer"),
        number("terrain.friction.front", "1").by_default(0.0).at_least(0).doc("FMU(1): read, never used by OBS78B"),
        number("terrain.friction.rear", "1").by_default(0.0).at_least(0).doc("FMU(2): read, never used by OBS78B"),
        number("terrain.friction.trailer", "1").by_default(0.0).at_least(0).doc("FMU(3): read, never used by OBS78B"),
        number("obstacle.height_in", "in").at_least(0).doc("OBH: obstacle height (mound) or depth (ditch), >= 0"),
        number("obstacle.approach_angle_deg", "deg").above(0).below(360)
            .usually(90, 270, "angles are in degrees (90-270 for OBS78B obstacles: a face steeper than vertical is not an obstacle); "
                              "a value below 6.3 looks like radians").doc("OBAA: angle between approach ground and face; < 180 mound, 180 flat, > 180 ditch"),
        number("obstacle.width_in", "in").at_least(0).doc("OBW: top width of a mound, bottom width of a ditch"),
        number("grade_percent", "%").by_default(0.0).between(-1000, 1000).doc("GRADE: predominant slope"),
        object("options").doc("switches for the uncertain readings (README.md)"),
        string("options.tolerance").by_default("legacy").one_of({"legacy", "tight"}).doc("solver tolerances: legacy (OBS78B's) or tight (converged reference)"),
        number("options.raf", "1").by_default(0.5).between(0, 2).doc("RAF (U1): weight of negative FSUM in FOO"),
        number("options.clrmin_start_in", "in").by_default(100.0).above(0).doc("CLRMIN start value (U2): caps the reported clearance"),
        number("options.moveb_dmax", "in").by_default(100.0).above(0).doc("MOVEB solver step bound DMAX (U13)"),
        boolean("options.ditch_bottom_check").by_default(false).doc("E2: let case D1 fall through to D2 when the wheel would sink below the ditch bottom"),
        boolean("options.angle_snap").by_default(true).doc("U4: the listing's angle snaps (1e-3, 1e-2 rad)"),
        string("options.sampling").by_default("legacy").one_of({"legacy", "refined"})
            .doc("legacy: OBS78B's STEP (49 % of the shortest hub element, >= 1 in); refined: STEP <= refined_step_in "
                 "with |dCG| = STEP, fine enough for CLRMIN and FOOMAX to converge"),
        number("options.refined_step_in", "in").by_default(0.03125).above(0).doc("largest STEP of sampling \"refined\""),
        string("options.spridler_profile").by_default("support").one_of({"support", "own"}).doc("U17: hub profile of a substituted spridler: support (listing) or own"),
    };
    for (const std::string base : {"vehicle.supports[]", "vehicle.trailer.support"})
        for (auto& d : support_decls(base)) p.push_back(std::move(d));
    for (const std::string base : {"vehicle.payload", "vehicle.trailer.payload"})
        for (auto& d : payload_decls(base)) p.push_back(std::move(d));
    return p;
}

std::vector<OutputDecl> make_outputs() {
    return {
        {"clrmin_in", "in", "CLRMIN: minimum vertical clearance over the crossing (< 0: interference), capped at clrmin_start_in", false, "clrmin"},
        {"foomax_lb", "lb", "FOOMAX: largest summed tractive force FSUM over the positions", false, "foomax"},
        {"foo_lb", "lb", "FOO: mean FSUM, negative (braking) values weighted by RAF", false, "foo"},
        {"flag", "1", "0 normal, 1 flat ground (180 deg), 2 angle + grade beyond vertical (no physics), 3 solver failure", false, ""},
        {"hovals_in", "in", "HOVALS: obstacle height or depth (positive)", false, ""},
        {"avals_rad", "rad", "AVALS: approach angle OBAA in radians", false, ""},
        {"wvals_in", "in", "WVALS: obstacle width", false, ""},
        {"clrmin_location", "1", "IDXCLR: where CLRMIN occurs: N obstacle point N, 10000N unit-1 bottom point N, 100N unit-2 point N, 1111 hitch", false, ""},
        {"clrmin_position", "1", "LOCATC: position number (1-based) of CLRMIN", false, ""},
        {"foomax_position", "1", "LOCATF: position number (1-based) of FOOMAX", false, ""},
        {"positions", "1", "ILOC: number of evaluated positions", false, ""},
        {"step_in", "in", "STEP: CG advance per position", false, ""},
        {"max_forces_ssq", "lb^2", "largest FORCES residual sum of squares over the positions (lb^2 and (lb in)^2 mixed, as in OBS78B)", false, ""},
        {"last_forces_ssq", "lb^2", "FORCES residual sum of squares at the last position (the listing's EQSOL CANNOT SOLVE test)", false, ""},
        {"forces_failed_positions", "1", "positions whose FORCES residual sum of squares exceeds 100", false, ""},
        {"max_moveb_ssq_in2", "in^2", "largest MOVEB residual sum of squares (SSQM) over the positions", false, ""},
        {"vehicle_weight_lb", "lb", "loaded weight of all units", false, ""},
    };
}

// What the report calls a normal row, and what it would not have printed as one.
std::vector<OutcomeDecl> make_outcomes() {
    return {
        {"flat", "ok", "flag 1: flat ground (180 deg or zero height); CLRMIN, FOOMAX and FOO of level ground",
         "OBS78B listing: OBGEOM divides by zero at 180 deg (E1); models/obstacle/README.md E9"},
        {"beyond_vertical", "flagged",
         "flag 2: |grade| + |180 - approach angle| >= 90 deg; no physics run, CLRMIN, FOOMAX and FOO are NaN",
         "User's Guide Vol. II Sec. 4.3: \"OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL\" printed instead of a row (U20)"},
        {"solver_failure", "flagged",
         "flag 3: FORCES ended with a residual sum of squares above 100 at some position, or MOVEB's bogie/spridler "
         "re-solves did not settle; the numbers are those gathered",
         "OBS78B listing: \"EQSOL CANNOT SOLVE FORCE & MOMENT EQS.\" (D18)"},
        {"moveb_aborted", "flagged",
         "flag 3: MOVEB ended with SSQM above 100: the listing abandoned the obstacle and wrote no row; the numbers "
         "are those gathered up to that position", "OBS78B listing, MOVEB return test (U14)"},
        {"moveb_residual", "flagged",
         "MOVEB ended above its tolerance ACC = 0.1 STEP in^2 (tight: 1e-14) but not above 100 at some position: the "
         "vehicle was placed off its hub profiles or off the STEP constraint; the numbers are the listing's",
         "OBS78B listing: MOVEB's EQSOL call (ACC = .1*STEP, U13) and the SSQM > 100 abort test (U14), between which "
         "the listing printed a normal row"},
        {"forces_residual", "flagged",
         "FORCES ended above its tolerance ACC = 1 (tight: 1e-8) but not above 100 at some position: the force and "
         "moment equations were not met; the numbers are the listing's",
         "OBS78B listing: FORCES' EQSOL call (ACC = 1., U21) and the SSQ > 100 test of FORMAT 962 (D18)"},
        {"not_converged", "failed",
         "no forward progress of the CG over 50 positions (\"no progress at x = ... in\"), or more than 200 000 "
         "positions without reaching the exit", "sweep (the listing has no cap)"},
        {"diverged", "failed", "a non-finite vehicle state", "sweep"},
    };
}

std::vector<SeriesDecl> make_series() {
    return {
        {"cg_x_in", "in", "prime-mover CG x' per position (ground-fixed frame)"},
        {"cg_z_in", "in", "prime-mover CG z' per position"},
        {"pitch_rad", "rad", "prime-mover pitch per position (CCW, nose up)"},
        {"clearance_in", "in", "minimum vertical clearance per position (the report's level-4 MAINC history)"},
        {"fsum_lb", "lb", "summed tractive force FSUM per position"},
        {"traction_coefficient", "1", "XN(1): common traction coefficient per position"},
        {"normal_force_front_lb", "lb", "normal force on the front support (both wheels of a bogie)"},
        {"normal_force_rear_lb", "lb", "normal force on the rear support"},
        {"normal_force_trailer_lb", "lb", "normal force on the trailer support (0 without trailer)"},
    };
}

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
    const std::vector<ParameterDecl>& parameters() const override { return parameters_; }
    const std::vector<OutputDecl>& outputs() const override { return outputs_; }
    const std::vector<SeriesDecl>& series() const override { return series_; }
    const std::vector<OutcomeDecl>& outcomes() const override { return outcomes_; }
    std::vector<Importer> importers() const override {
        std::vector<Importer> out{obs78b_vehicle_importer()};
#if SWEEP_HAVE_OBSTACLE_TABLE
        for (auto& i : sweep::obstacle_table::importers()) out.push_back(std::move(i));
#endif
        return out;
    }
    std::vector<Command> commands() const override {
        std::vector<Command> out;
#if SWEEP_HAVE_OBSTACLE_TABLE
        for (auto& c : sweep::obstacle_table::commands()) out.push_back(std::move(c));
#endif
        return out;
    }
    void check(const json& input) const override { (void)parse_input(input); }
    RunResult run(const json& input, const RunContext& context) const override;
    double default_time_budget_s() const override { return 60.0; }

private:
    std::vector<ParameterDecl> parameters_ = make_parameters();
    std::vector<OutputDecl> outputs_ = make_outputs();
    std::vector<SeriesDecl> series_ = make_series();
    std::vector<OutcomeDecl> outcomes_ = make_outcomes();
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
    out.set(out_clrmin, r.clrmin_in);
    out.set(out_foomax, r.foomax_lb);
    out.set(out_foo, r.foo_lb);
    out.set(out_flag, static_cast<double>(static_cast<int>(r.flag)));
    out.set(out_hovals, std::fabs(in.obstacle.height_in));
    out.set(out_avals, in.obstacle.approach_angle_deg * units::deg_to_rad);
    out.set(out_wvals, in.obstacle.width_in);
    const double nan = std::nan("");
    const bool ran = r.flag != RowFlag::beyond_vertical;
    out.set(out_clrmin_location, ran ? r.clrmin_where : nan);
    out.set(out_clrmin_position, ran ? r.clrmin_position : nan);
    out.set(out_foomax_position, ran ? r.foomax_position : nan);
    out.set(out_positions, r.positions);
    out.set(out_step, ran ? r.step_in : nan);
    out.set(out_max_forces_ssq, ran ? r.max_forces_ssq : nan);
    out.set(out_last_forces_ssq, ran ? r.last_forces_ssq : nan);
    out.set(out_forces_failed, r.forces_failures);
    out.set(out_max_moveb_ssq, ran ? r.max_moveb_ssq : nan);
    out.set(out_weight, -(vehicle.cg_force_z_lb[0] + (vehicle.unit_count == 2 ? vehicle.cg_force_z_lb[1] : 0.0)));
    if (context.want_series && r.history) {
        const History& h = *r.history;
        out.series = {{ser_x_cg, h.x_cg_in}, {ser_z_cg, h.z_cg_in}, {ser_pitch, h.pitch_rad},
                      {ser_clearance, h.clearance_in}, {ser_fsum, h.fsum_lb}, {ser_ctf, h.traction_coefficient},
                      {ser_fn_front, h.support_normal_force_lb[0]}, {ser_fn_rear, h.support_normal_force_lb[1]},
                      {ser_fn_trailer, h.support_normal_force_lb[2]}};
    }
    return out;
}

}  // namespace
}  // namespace sweep::obstacle

namespace sweep::models {

std::shared_ptr<const sweep::Model> make_obstacle_model() {
    return std::make_shared<const sweep::obstacle::ObstacleModel>();
}

}  // namespace sweep::models
