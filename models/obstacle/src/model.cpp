// The obstacle model: declarations, check() and run() around cross().
#include <cmath>
#include <string>

#include "models/obstacle/crossing.hpp"
#include "models/obstacle/importer.hpp"
#include "models/obstacle/params.hpp"
#include "models/obstacle/plugin.hpp"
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

ParameterDecl num(std::string path, std::string unit, json def, std::optional<double> lo, std::optional<double> hi,
                  std::string doc) {
    ParameterDecl p;
    p.path = std::move(path);
    p.type = ValueType::number;
    p.unit = std::move(unit);
    p.default_value = std::move(def);
    p.minimum = lo;
    p.maximum = hi;
    p.description = std::move(doc);
    return p;
}
ParameterDecl typed(std::string path, ValueType type, json def, std::string doc, std::vector<std::string> choices = {}) {
    ParameterDecl p;
    p.path = std::move(path);
    p.type = type;
    p.default_value = std::move(def);
    p.description = std::move(doc);
    p.choices = std::move(choices);
    return p;
}

std::vector<ParameterDecl> support_decls(const std::string& base) {
    return {
        typed(base + ".name", ValueType::string, "", "label of the support"),
        num(base + ".x_in", "in", nullptr, std::nullopt, std::nullopt, "ELL: support point forward of the hitch"),
        num(base + ".radius_in", "in", nullptr, 0.0, std::nullopt, "EFFRAD: loaded wheel radius (> 0; tracked: incl. track)"),
        num(base + ".load_lb", "lb", nullptr, 0.0, std::nullopt, "EQUILF: empty static load on the support (both wheels of a bogie)"),
        typed(base + ".powered", ValueType::any, false, "IP: powered wheel(s): a boolean, or [front, rear] for a bogie"),
        typed(base + ".braked", ValueType::any, false, "IB: braked wheel(s): a boolean, or [front, rear] for a bogie"),
        typed(base + ".bogie", ValueType::object, nullptr, "present for a bogie (SFLAG = 1): two wheels on a pivoting beam"),
        num(base + ".bogie.width_in", "in", nullptr, 0.0, std::nullopt, "BWIDTH: bogie wheel spacing"),
        num(base + ".bogie.limit_up_deg", "deg", nullptr, -90.0, 90.0, "BALMU: CCW (front wheel up) beam limit, relative to the frame"),
        num(base + ".bogie.limit_down_deg", "deg", nullptr, -90.0, 90.0, "BALMD: CW beam limit (below limit_up_deg)"),
    };
}

std::vector<ParameterDecl> payload_decls(const std::string& base) {
    return {
        typed(base, ValueType::object, nullptr, "payload (DELTW, DEE, ZEE)"),
        num(base + ".weight_lb", "lb", 0.0, 0.0, std::nullopt, "DELTW: payload weight"),
        num(base + ".x_in", "in", 0.0, std::nullopt, std::nullopt, "DEE: payload CG forward of the hitch"),
        num(base + ".z_in", "in", 0.0, 0.0, std::nullopt, "ZEE: payload CG above ground"),
    };
}

std::vector<ParameterDecl> make_parameters() {
    std::vector<ParameterDecl> p = {
        typed("vehicle", ValueType::object, nullptr, "the vehicle (configs/vehicles/*.json)"),
        typed("vehicle.title", ValueType::string, "", "vehicle identification"),
        typed("vehicle.label", ValueType::string, "", "provenance label (e.g. RECONSTRUCTED)"),
        typed("vehicle.source", ValueType::string, "", "where the data comes from"),
        typed("vehicle.notes", ValueType::any, nullptr, "free-form notes (ignored)"),
        typed("vehicle.units", ValueType::object, nullptr, "unit system: {length: in, force: lb, angle: deg}"),
        typed("vehicle.units.length", ValueType::string, "in", "length unit", {"in"}),
        typed("vehicle.units.force", ValueType::string, "lb", "force unit", {"lb"}),
        typed("vehicle.units.angle", ValueType::string, "deg", "angle unit", {"deg"}),
        typed("vehicle.type", ValueType::string, nullptr, "NVEH: wheeled or tracked", {"wheeled", "tracked"}),
        typed("vehicle.track", ValueType::string, nullptr, "NFL (tracked only): girderized (rigid) or flexible", {"girderized", "flexible"}),
        [] { auto d = typed("vehicle.unit_count", ValueType::integer, 1, "NUNITS: 1, or 2 with a trailer"); d.minimum = 1; d.maximum = 2; return d; }(),
        num("vehicle.hitch_height_in", "in", nullptr, 0.0, std::nullopt, "REFHT1: hitch height above ground, empty, at rest"),
        num("vehicle.cg_height_in", "in", nullptr, 0.0, std::nullopt, "CGZ1: empty prime-mover CG above ground"),
        typed("vehicle.supports", ValueType::array, nullptr, "the 2 prime-mover supports, front first"),
        typed("vehicle.bottom_profile", ValueType::array, nullptr, "XCLC1/YCLC1: bottom-profile points front to rear, at or ahead of the hitch"),
        num("vehicle.bottom_profile[].x_in", "in", nullptr, 0.0, std::nullopt, "point forward of the hitch"),
        num("vehicle.bottom_profile[].z_in", "in", nullptr, std::nullopt, std::nullopt, "point height above ground"),
        typed("vehicle.spridlers", ValueType::array, nullptr, "tracked only: front and rear sprocket/idler (supports 4, 5)"),
        typed("vehicle.spridlers[].name", ValueType::string, "", "label"),
        num("vehicle.spridlers[].x_in", "in", nullptr, std::nullopt, std::nullopt, "ELL(4|5): centre forward of the hitch"),
        num("vehicle.spridlers[].z_in", "in", nullptr, 0.0, std::nullopt, "ZS(4|5): centre height above ground"),
        num("vehicle.spridlers[].radius_in", "in", nullptr, 0.0, std::nullopt, "EFFRAD(4|5): radius (> 0)"),
        typed("vehicle.spridlers[].powered", ValueType::boolean, false, "IP(4|5,1): read, not used by OBS78B"),
        typed("vehicle.spridlers[].braked", ValueType::boolean, false, "IB(4|5,1): read, not used by OBS78B"),
        typed("vehicle.trailer", ValueType::object, nullptr, "unit_count = 2 only: the trailer (unit 2)"),
        num("vehicle.trailer.tongue_weight_lb", "lb", nullptr, 0.0, std::nullopt, "HTCHF2: vertical hitch force at rest"),
        num("vehicle.trailer.cg_height_in", "in", nullptr, 0.0, std::nullopt, "CGZ2: empty trailer CG above ground"),
        typed("vehicle.trailer.support", ValueType::object, nullptr, "support 3 (x_in < 0: behind the hitch)"),
        typed("vehicle.trailer.bottom_profile", ValueType::array, nullptr, "XCLC2/YCLC2: trailer bottom profile front to rear, behind the hitch"),
        num("vehicle.trailer.bottom_profile[].x_in", "in", nullptr, std::nullopt, 0.0, "point forward of the hitch (<= 0)"),
        num("vehicle.trailer.bottom_profile[].z_in", "in", nullptr, std::nullopt, std::nullopt, "point height above ground"),
        typed("terrain", ValueType::object, nullptr, "terrain-vehicle data (the control file)"),
        typed("terrain.description", ValueType::string, "", "free text"),
        typed("terrain.rolling_resistance", ValueType::object, nullptr, "RTOW per assembly: front, rear, trailer"),
        typed("terrain.friction", ValueType::object, nullptr, "FMU per assembly (unused by OBS78B)"),
        num("terrain.rolling_resistance.front", "1", 0.0, 0.0, 1.0, "RTOW(1): rolling-resistance coefficient, front support"),
        num("terrain.rolling_resistance.rear", "1", 0.0, 0.0, 1.0, "RTOW(2): rolling-resistance coefficient, rear support"),
        num("terrain.rolling_resistance.trailer", "1", 0.0, 0.0, 1.0, "RTOW(3): rolling-resistance coefficient, trailer"),
        num("terrain.friction.front", "1", 0.0, 0.0, std::nullopt, "FMU(1): read, never used by OBS78B"),
        num("terrain.friction.rear", "1", 0.0, 0.0, std::nullopt, "FMU(2): read, never used by OBS78B"),
        num("terrain.friction.trailer", "1", 0.0, 0.0, std::nullopt, "FMU(3): read, never used by OBS78B"),
        num("obstacle.height_in", "in", nullptr, 0.0, std::nullopt, "OBH: obstacle height (mound) or depth (ditch), >= 0"),
        num("obstacle.approach_angle_deg", "deg", nullptr, 0.0, 360.0,
            "OBAA: angle between approach ground and face; < 180 mound, 180 flat, > 180 ditch"),
        num("obstacle.width_in", "in", nullptr, 0.0, std::nullopt, "OBW: top width of a mound, bottom width of a ditch"),
        num("grade_percent", "%", 0.0, -1000.0, 1000.0, "GRADE: predominant slope"),
        typed("options", ValueType::object, nullptr, "switches for the uncertain readings (README.md)"),
        typed("options.tolerance", ValueType::string, "legacy", "solver tolerances: legacy (OBS78B's) or tight (converged reference)", {"legacy", "tight"}),
        num("options.raf", "1", 0.5, 0.0, 2.0, "RAF (U1): weight of negative FSUM in FOO"),
        num("options.clrmin_start_in", "in", 100.0, 0.0, std::nullopt, "CLRMIN start value (U2): caps the reported clearance"),
        num("options.moveb_dmax", "in", 100.0, 0.0, std::nullopt, "MOVEB solver step bound DMAX (U13)"),
        typed("options.ditch_bottom_check", ValueType::boolean, false, "E2: let case D1 fall through to D2 when the wheel would sink below the ditch bottom"),
        typed("options.angle_snap", ValueType::boolean, true, "U4: the listing's angle snaps (1e-3, 1e-2 rad)"),
        typed("options.spridler_profile", ValueType::string, "support", "U17: hub profile of a substituted spridler: support (listing) or own", {"support", "own"}),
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
    if (r.flag != RowFlag::normal) out.message = r.message;  // a flagged row: why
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
