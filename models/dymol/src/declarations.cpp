#include "models/dymol/declarations.hpp"

#include <string>

namespace sweep::models::dymol {
namespace {

ParameterDecl num(std::string path, std::string unit, json def, std::optional<double> min, std::string doc,
                  std::optional<double> max = std::nullopt) {
    ParameterDecl d;
    d.path = std::move(path);
    d.type = ValueType::number;
    d.unit = std::move(unit);
    d.default_value = std::move(def);
    d.minimum = min;
    d.maximum = max;
    d.description = std::move(doc);
    return d;
}

ParameterDecl integer(std::string path, json def, std::optional<double> min, std::optional<double> max, std::string doc) {
    ParameterDecl d = num(std::move(path), "1", std::move(def), min, std::move(doc), max);
    d.type = ValueType::integer;
    return d;
}

ParameterDecl other(std::string path, ValueType type, std::string doc, json def = nullptr,
                    std::vector<std::string> choices = {}) {
    ParameterDecl d;
    d.path = std::move(path);
    d.type = type;
    d.unit = "";
    d.default_value = std::move(def);
    d.description = std::move(doc);
    d.choices = std::move(choices);
    return d;
}

std::vector<ParameterDecl> build_parameters() {
    std::vector<ParameterDecl> p;
    const json required = nullptr;
    p.push_back(other("title", ValueType::string, "problem title (ITITLE, card 27)", ""));
    p.push_back(other("vehicle", ValueType::object, "two-axle vehicle (cards 8-20)"));
    p.push_back(other("vehicle.name", ValueType::string, "vehicle classification (ICLASS, card 28)", ""));
    p.push_back(num("vehicle.wheelbase_in", "in", required, 0.0, "distance the rear axle trails the front (|X1(2)|, card 8); > 0"));
    p.push_back(num("vehicle.pitch_inertia_factor", "1", 1.0, 0.0, "multiplies the pitch inertia BIZ = BM0*X12^2/12 (XFAKE(9)); > 0"));
    p.push_back(num("vehicle.roll_inertia_factor", "1", 1.0, 0.0, "multiplies the roll inertia BIX = BM0*(W1^2+W2^2)/24 (XFAKE(10)); > 0"));
    for (const std::string axle : {"front", "rear"}) {
        const std::string j = axle == "front" ? "1" : "2";
        const std::string a = "vehicle." + axle;
        p.push_back(other(a, ValueType::object, axle + " axle (axle " + j + ")"));
        p.push_back(num(a + ".track_width_in", "in", required, 0.0, "track width W(" + j + ") (card 9); > 0"));
        p.push_back(num(a + ".assembly_weight_lb", "lb", required, 0.0,
                        "weight of axle, differential, brakes and tires AXAWT(" + j + ") (card 10); > 0 and below the axle's static load"));
        for (const std::string side : {"right", "left"}) {
            const std::string s = a + "." + side;
            const std::string f = side == "right" ? "R" : "L";
            p.push_back(other(s, ValueType::object, axle + " " + side + " wheel"));
            p.push_back(num(s + ".static_load_lb", "lb", required, 0.0, "static wheel load AXWT" + f + "(" + j + ") (cards 19-20); > 0"));
            p.push_back(num(s + ".suspension_stiffness_lb_per_in", "lb/in", required, 0.0, "suspension spring rate SK" + f + "(" + j + ") (cards 11-12)"));
            p.push_back(num(s + ".suspension_damping_lb_s_per_in", "lb*s/in", required, 0.0, "suspension damping CS" + f + "(" + j + ") (cards 13-14)"));
            p.push_back(num(s + ".tire_stiffness_lb_per_in", "lb/in", required, 0.0, "tire spring rate TK" + f + "(" + j + ") (cards 15-16)"));
            p.push_back(num(s + ".tire_damping_lb_s_per_in", "lb*s/in", required, 0.0, "tire damping CT" + f + "(" + j + ") (cards 17-18)"));
        }
    }
    p.push_back(other("pavement", ValueType::object, "pavement or soil under each wheel (cards 21-26)"));
    for (const std::string axle : {"front", "rear"}) {
        const std::string j = axle == "front" ? "1" : "2";
        p.push_back(other("pavement." + axle, ValueType::object, "pavement under the " + axle + " axle"));
        for (const std::string side : {"right", "left"}) {
            const std::string s = "pavement." + axle + "." + side;
            const std::string f = side == "right" ? "R" : "L";
            p.push_back(other(s, ValueType::object, "pavement under the " + axle + " " + side + " wheel"));
            p.push_back(num(s + ".stiffness_lb_per_in", "lb/in", required, 0.0, "pavement or subgrade stiffness PK" + f + "(" + j + ")"));
            p.push_back(num(s + ".damping_lb_s_per_in", "lb*s/in", required, 0.0, "pavement damping CP" + f + "(" + j + ")"));
            p.push_back(num(s + ".vibrating_weight_lb", "lb", required, 0.0, "weight of soil vibrating with the wheel PVWT" + f + "(" + j + "); > 0"));
        }
    }
    p.push_back(other("crossing", ValueType::object, "grade crossing profile (FUNCTION XBUMP, cards 2-3); absent: none"));
    struct Len { const char* key; const char* name; const char* doc; };
    const Len lengths[] = {
        {"approach_length_in", "A1", "level pavement before the crossing"},
        {"departure_length_in", "A2", "level pavement after the crossing (sets the profile length)"},
        {"middle_length_in", "EE", "level middle portion between the rails"},
    };
    for (const auto& l : lengths) p.push_back(num(std::string("crossing.") + l.key, "in", required, 0.0, std::string(l.doc) + " (" + l.name + "); >= 0"));
    struct Pair { const char* key; const char* names; const char* doc; bool length; };
    const Pair pairs[] = {
        {"ramp_length_in", "B1", "horizontal length of the approach ramp", true},
        {"gap_width_in", "C1", "gap between the ramp and the rail", true},
        {"rail_top_width_in", "T1", "width of the rail top", true},
        {"flangeway_width_in", "D1", "flangeway between the rail and the middle portion", true},
        {"ramp_toe_step_in", "SM1", "step up at the toe of the ramp", false},
        {"ramp_rise_in", "BH1", "rise of the ramp", false},
        {"gap_depth_in", "CH1", "depth of the gap below the crossing surface", false},
        {"rail_height_in", "TH1", "rail top above the crossing surface (the middle portion)", false},
        {"flangeway_depth_in", "DH1", "depth of the flangeway below the crossing surface", false},
    };
    for (const auto& q : pairs) {
        const std::string exit_name = std::string(q.names).substr(0, std::string(q.names).size() - 1) + "2";
        const std::optional<double> min = q.length ? std::optional<double>(0.0) : std::nullopt;
        const std::string range = q.length ? "; >= 0" : "";
        p.push_back(num(std::string("crossing.") + q.key, "in", 0.0, min, std::string(q.doc) + ", approach side (" + q.names + ")" + range));
        p.push_back(num(std::string("crossing.exit_") + q.key, "in", nullptr, min,
                        std::string(q.doc) + ", exit side (" + exit_name + "); default: the approach-side value" + range));
    }
    p.push_back(other("bumps", ValueType::object, "full-sine bumps on both wheel paths (FUNCTION FBUMP, card 29); absent: none"));
    p.push_back(num("bumps.start_in", "in", required, 0.0, "start of the first bump (STRBMP); > 0"));
    p.push_back(num("bumps.height_in", "in", required, std::nullopt, "amplitude of the sine (BMPHT)"));
    p.push_back(num("bumps.width_in", "in", required, 0.0, "length of one full sine (BMPWDT); > 0"));
    p.push_back(num("bumps.spacing_in", "in", nullptr, 0.0, "start-to-start spacing (BMPSPA); default: width_in"));
    p.push_back(integer("bumps.count", 4, 0.0, 100000.0, "number of bumps (NMBMPS; the listing forces 4)"));
    p.push_back(other("profile", ValueType::object, "profile points and tire contact averaging (PRFAVG)"));
    p.push_back(num("profile.spacing_in", "in", required, 0.0, "spacing of profile points (DSPACE); > 0; the time step is spacing/speed"));
    p.push_back(num("profile.length_in", "in", nullptr, 0.0,
                    "profile length (points = length/spacing); default: the measured file's length, else the listing's "
                    "rule for a crossing (whole 750-point records covering A1..A2); required otherwise"));
    p.push_back(num("profile.contact_length_in", "in", 8.0, 0.0, "tire contact length averaged over (NTA = INT(L/DSPACE+1), made odd)"));
    p.push_back(other("profile.measured", ValueType::object, "measured profile from a file, added to the generated ones; absent: none"));
    p.push_back(other("profile.measured.file", ValueType::string,
                      "CSV (distance_in,right_in,left_in) or HDF5 (/right_in, /left_in, attribute spacing_in); relative "
                      "paths are taken from profile.measured.base_dir, else from the working directory"));
    p.push_back(other("profile.measured.format", ValueType::string, "file format", "auto", {"auto", "csv", "hdf5"}));
    p.push_back(num("profile.measured.scale", "1", 1.0, std::nullopt, "multiplies the measured heights (XFAKE(8))"));
    p.push_back(other("profile.measured.base_dir", ValueType::string, "directory a relative file name is taken from", nullptr));
    p.push_back(num("speed_mph", "mph", required, 0.0, "vehicle speed (SPEED, card 29); > 0 (the listing advises 6-65 mph)"));
    p.push_back(num("time_limit_s", "s", 10.0, 0.0, "time limit of the run (TLIM, card 7); > 0"));
    p.push_back(integer("output_every_steps", 2, 1.0, std::nullopt, "output (and Maysmeter sample) every N steps (IFREQ, set to 2 by DRIVER)"));
    p.push_back(other("solver", ValueType::object, "Newmark iteration controls"));
    p.push_back(num("solver.tolerance", "in/s^2", 0.01, 0.0, "closure tolerance on every acceleration, absolute (CLOTOL, card 7); > 0"));
    p.push_back(integer("solver.max_passes", 31, 1.0, 10000.0, "passes per step before a step is cut off (the listing: 31)"));
    p.push_back(integer("solver.max_unconverged_steps", 1, 0.0, std::nullopt,
                        "steps allowed to hit the pass cap unconverged; one more fails the run (not_converged)"));
    return p;
}

std::vector<OutputDecl> build_outputs() {
    std::vector<OutputDecl> o;
    for (std::size_t w = 0; w < wheel_count; ++w) {
        const std::string l = wheel_labels[w];
        std::string up = l;
        for (auto& ch : up) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        o.push_back({"peak_load_" + l + "_lb", "lb", "largest total load on wheel " + up + " (output steps)", false, ""});
        o.push_back({"min_load_" + l + "_lb", "lb", "smallest total load on wheel " + up + " (output steps; 0 = lift-off)", false, ""});
        o.push_back({"peak_time_" + l + "_s", "s", "time of the peak load on wheel " + up, false, ""});
        o.push_back({"load_coefficient_" + l, "1", "dynamic load coefficient of wheel " + up + ": peak / static load", false, ""});
        o.push_back({"liftoff_steps_" + l, "1", "steps on which wheel " + up + " left the pavement (total load clipped to 0)", false, ""});
    }
    o.push_back({"maysmeter_in", "in", "final Maysmeter reading XMAYSA", false, ""});
    o.push_back({"steps", "1", "time steps computed", false, ""});
    o.push_back({"output_steps", "1", "output steps (every output_every_steps)", false, ""});
    o.push_back({"max_passes", "1", "most Newmark passes in a step", false, ""});
    o.push_back({"mean_passes", "1", "mean Newmark passes per step", false, ""});
    o.push_back({"convergence_failures", "1", "steps that hit the pass cap without meeting CLOTOL", false, ""});
    o.push_back({"time_step_s", "s", "time step H = spacing / speed", false, ""});
    return o;
}

std::vector<SeriesDecl> build_series() {
    std::vector<SeriesDecl> s;
    s.push_back({"time_s", "s", "time of each output step"});
    s.push_back({"distance_in", "in", "distance travelled by the front axle"});
    for (std::size_t w = 0; w < wheel_count; ++w) s.push_back({std::string("excitation_") + wheel_labels[w] + "_in", "in", "averaged wheel-path excitation under the wheel"});
    for (std::size_t w = 0; w < wheel_count; ++w) s.push_back({std::string("load_") + wheel_labels[w] + "_lb", "lb", "total wheel load"});
    s.push_back({"maysmeter_in", "in", "accumulated Maysmeter reading"});
    return s;
}

}  // namespace

const std::vector<ParameterDecl>& parameter_declarations() {
    static const std::vector<ParameterDecl> decls = build_parameters();
    return decls;
}
const std::vector<OutputDecl>& output_declarations() {
    static const std::vector<OutputDecl> decls = build_outputs();
    return decls;
}
const std::vector<SeriesDecl>& series_declarations() {
    static const std::vector<SeriesDecl> decls = build_series();
    return decls;
}

}  // namespace sweep::models::dymol
