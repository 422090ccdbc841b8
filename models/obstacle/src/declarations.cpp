// What the obstacle model declares to the engine: every input path with its type, range and units,
// every output and series (through the builders, which hand back each index) and every outcome.
#include "models/obstacle/declarations.hpp"

#include <string>

#include "sweep/output_builder.hpp"
#include "sweep/parameter_builder.hpp"

namespace sweep::models::obstacle {
namespace {

std::vector<ParameterDecl> support_decls(const std::string& base) {
    using namespace sweep::declare;
    return {
        string(base + ".name").by_default("").doc("label of the support"),
        number(base + ".x_in", "in").doc("ELL: support point forward of the hitch"),
        number(base + ".radius_in", "in").above(0).doc("EFFRAD: loaded wheel radius (> 0; tracked: incl. track)"),
        number(base + ".load_lb", "lb").at_least(0).doc("EQUILF: empty static load on the support (both wheels of a bogie)"),
        any(base + ".powered").by_default(false).doc("IP: powered wheel(s): a boolean, or [front, rear] for a bogie"),
        any(base + ".braked").by_default(false).doc("IB: braked wheel(s): a boolean, or [front, rear] for a bogie"),
        object(base + ".bogie").doc("present for a bogie (SFLAG = 1): two wheels on a pivoting beam; absent: one wheel"),
        number(base + ".bogie.width_in", "in").above(0).doc("BWIDTH: bogie wheel spacing"),
        number(base + ".bogie.limit_up_deg", "deg").between(-90, 90).doc("BALMU: CCW (front wheel up) beam limit, relative to the frame"),
        number(base + ".bogie.limit_down_deg", "deg").between(-90, 90).doc("BALMD: CW beam limit (below limit_up_deg)"),
    };
}

std::vector<ParameterDecl> payload_decls(const std::string& base) {
    using namespace sweep::declare;
    return {
        object(base).doc("payload (DELTW, DEE, ZEE); absent: none (all three 0)"),
        number(base + ".weight_lb", "lb").at_least(0).doc("DELTW: payload weight"),
        number(base + ".x_in", "in").doc("DEE: payload CG forward of the hitch"),
        number(base + ".z_in", "in").at_least(0).doc("ZEE: payload CG above ground"),
    };
}

std::vector<ParameterDecl> build_parameters() {
    using namespace sweep::declare;
    std::vector<ParameterDecl> p = {
        object("vehicle").doc("the vehicle (configs/vehicles/*.json)"),
        string("vehicle.title").by_default("").doc("vehicle identification"),
        string("vehicle.label").by_default("").doc("provenance label (e.g. RECONSTRUCTED)"),
        string("vehicle.source").by_default("").doc("where the data comes from"),
        any("vehicle.notes").doc("free-form notes (ignored); absent: none"),
        object("vehicle.units").doc("unit system: {length: in, force: lb, angle: deg}"),
        string("vehicle.units.length").by_default("in").one_of({"in"}).doc("length unit"),
        string("vehicle.units.force").by_default("lb").one_of({"lb"}).doc("force unit"),
        string("vehicle.units.angle").by_default("deg").one_of({"deg"}).doc("angle unit"),
        string("vehicle.type").one_of({"wheeled", "tracked"}).doc("NVEH: wheeled or tracked"),
        string("vehicle.track").one_of({"girderized", "flexible"}).doc("NFL (tracked only): girderized (rigid) or flexible; absent: a wheeled vehicle"),
        integer("vehicle.unit_count", "").by_default(1).between(1, 2).doc("NUNITS: 1, or 2 with a trailer"),
        number("vehicle.hitch_height_in", "in").at_least(0).doc("REFHT1: hitch height above ground, empty, at rest"),
        number("vehicle.cg_height_in", "in").at_least(0).doc("CGZ1: empty prime-mover CG above ground"),
        array("vehicle.supports").doc("the 2 prime-mover supports, front first"),
        array("vehicle.bottom_profile").doc("XCLC1/YCLC1: bottom-profile points front to rear, at or ahead of the hitch"),
        number("vehicle.bottom_profile[].x_in", "in").at_least(0).doc("point forward of the hitch"),
        number("vehicle.bottom_profile[].z_in", "in").doc("point height above ground"),
        array("vehicle.spridlers").doc("tracked only: front and rear sprocket/idler (supports 4, 5); absent: a wheeled vehicle"),
        string("vehicle.spridlers[].name").by_default("").doc("label"),
        number("vehicle.spridlers[].x_in", "in").doc("ELL(4|5): centre forward of the hitch"),
        number("vehicle.spridlers[].z_in", "in").at_least(0).doc("ZS(4|5): centre height above ground"),
        number("vehicle.spridlers[].radius_in", "in").above(0).doc("EFFRAD(4|5): radius (> 0)"),
        boolean("vehicle.spridlers[].powered").by_default(false).doc("IP(4|5,1): read, not used by OBS78B"),
        boolean("vehicle.spridlers[].braked").by_default(false).doc("IB(4|5,1): read, not used by OBS78B"),
        object("vehicle.trailer").doc("unit_count = 2 only: the trailer (unit 2); absent: no trailer"),
        number("vehicle.trailer.tongue_weight_lb", "lb").at_least(0).doc("HTCHF2: vertical hitch force at rest"),
        number("vehicle.trailer.cg_height_in", "in").at_least(0).doc("CGZ2: empty trailer CG above ground"),
        object("vehicle.trailer.support").doc("support 3 (x_in < 0: behind the hitch)"),
        array("vehicle.trailer.bottom_profile").doc("XCLC2/YCLC2: trailer bottom profile front to rear, behind the hitch"),
        number("vehicle.trailer.bottom_profile[].x_in", "in").at_most(0).doc("point forward of the hitch (<= 0)"),
        number("vehicle.trailer.bottom_profile[].z_in", "in").doc("point height above ground"),
        object("terrain").by_default(json::object()).doc("terrain-vehicle data (the control file)"),
        string("terrain.description").by_default("").doc("free text"),
        object("terrain.rolling_resistance").by_default(json::object()).doc("RTOW per assembly: front, rear, trailer"),
        object("terrain.friction").by_default(json::object()).doc("FMU per assembly (unused by OBS78B)"),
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
        object("options").by_default(json::object()).doc("switches for the uncertain readings (README.md)"),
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

Outputs build_outputs() {
    OutputBuilder b;
    Outputs o;
    o.clrmin =
        b.add({"clrmin_in", "in", "CLRMIN: minimum vertical clearance over the crossing (< 0: interference), capped at clrmin_start_in",
               false, "clrmin"});
    o.foomax = b.add({"foomax_lb", "lb", "FOOMAX: largest summed tractive force FSUM over the positions", false, "foomax"});
    o.foo = b.add({"foo_lb", "lb", "FOO: mean FSUM, negative (braking) values weighted by RAF", false, "foo"});
    o.flag = b.add_integer(
        {"flag", "1", "0 normal, 1 flat ground (180 deg), 2 angle + grade beyond vertical (no physics), 3 solver failure", false, ""});
    o.hovals = b.add({"hovals_in", "in", "HOVALS: obstacle height or depth (positive)", false, ""});
    o.avals = b.add({"avals_rad", "rad", "AVALS: approach angle OBAA in radians", false, ""});
    o.wvals = b.add({"wvals_in", "in", "WVALS: obstacle width", false, ""});
    o.clrmin_location = b.add_integer(
        {"clrmin_location", "1",
         "IDXCLR: where CLRMIN occurs: N obstacle point N, 10000N unit-1 bottom point N, 100N unit-2 point N, 1111 hitch", false, ""});
    o.clrmin_position = b.add_integer({"clrmin_position", "1", "LOCATC: position number (1-based) of CLRMIN", false, ""});
    o.foomax_position = b.add_integer({"foomax_position", "1", "LOCATF: position number (1-based) of FOOMAX", false, ""});
    o.positions = b.add_integer({"positions", "1", "ILOC: number of evaluated positions", false, ""});
    o.step = b.add({"step_in", "in", "STEP: CG advance per position", false, ""});
    o.max_forces_ssq =
        b.add({"max_forces_ssq", "lb^2",
               "largest FORCES residual sum of squares over the positions (lb^2 and (lb in)^2 mixed, as in OBS78B)", false, ""});
    o.last_forces_ssq = b.add({"last_forces_ssq", "lb^2",
                               "FORCES residual sum of squares at the last position (the listing's EQSOL CANNOT SOLVE test)", false, ""});
    o.forces_failed =
        b.add_integer({"forces_failed_positions", "1", "positions whose FORCES residual sum of squares exceeds 100", false, ""});
    o.max_moveb_ssq = b.add({"max_moveb_ssq_in2", "in^2", "largest MOVEB residual sum of squares (SSQM) over the positions", false, ""});
    o.weight = b.add({"vehicle_weight_lb", "lb", "loaded weight of all units", false, ""});
    o.decls = b.take();
    return o;
}

// What the report calls a normal row, and what it would not have printed as one.
std::vector<OutcomeDecl> build_outcomes() {
    return {
        {"flat", "ok", "flag 1: flat ground (180 deg or zero height); CLRMIN, FOOMAX and FOO of level ground",
         "OBS78B listing: OBGEOM divides by zero at 180 deg (E1); models/obstacle/README.md E9"},
        {"beyond_vertical", "flagged", "flag 2: |grade| + |180 - approach angle| >= 90 deg; no physics run, CLRMIN, FOOMAX and FOO are NaN",
         "User's Guide Vol. II Sec. 4.3: \"OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL\" printed instead of a row (U20)"},
        {"solver_failure", "flagged",
         "flag 3: FORCES ended with a residual sum of squares above 100 at some position, or MOVEB's bogie/spridler "
         "re-solves did not settle; the numbers are those gathered",
         "OBS78B listing: \"EQSOL CANNOT SOLVE FORCE & MOMENT EQS.\" (D18)"},
        {"moveb_aborted", "flagged",
         "flag 3: MOVEB ended with SSQM above 100: the listing abandoned the obstacle and wrote no row; the numbers "
         "are those gathered up to that position",
         "OBS78B listing, MOVEB return test (U14)"},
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
         "positions without reaching the exit",
         "sweep (the listing has no cap)"},
        {"diverged", "failed", "a non-finite vehicle state", "sweep"},
    };
}

SeriesOutputs build_series() {
    SeriesBuilder b;
    SeriesOutputs s;
    s.x_cg = b.add({"cg_x_in", "in", "prime-mover CG x' per position (ground-fixed frame)"});
    s.z_cg = b.add({"cg_z_in", "in", "prime-mover CG z' per position"});
    s.pitch = b.add({"pitch_rad", "rad", "prime-mover pitch per position (CCW, nose up)"});
    s.clearance = b.add({"clearance_in", "in", "minimum vertical clearance per position (the report's level-4 MAINC history)"});
    s.fsum = b.add({"fsum_lb", "lb", "summed tractive force FSUM per position"});
    s.ctf = b.add({"traction_coefficient", "1", "XN(1): common traction coefficient per position"});
    s.fn_front = b.add({"normal_force_front_lb", "lb", "normal force on the front support (both wheels of a bogie)"});
    s.fn_rear = b.add({"normal_force_rear_lb", "lb", "normal force on the rear support"});
    s.fn_trailer = b.add({"normal_force_trailer_lb", "lb", "normal force on the trailer support (0 without trailer)"});
    s.decls = b.take();
    return s;
}

}  // namespace

const std::vector<ParameterDecl>& declared_parameters() { return built_once<build_parameters>(); }
const Outputs& declared_outputs() { return built_once<build_outputs>(); }
const SeriesOutputs& declared_series() { return built_once<build_series>(); }
const std::vector<OutcomeDecl>& declared_outcomes() { return built_once<build_outcomes>(); }

}  // namespace sweep::models::obstacle
