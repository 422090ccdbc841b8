#include "models/dymol/declarations.hpp"

#include <string>

#include "sweep/output_builder.hpp"
#include "sweep/parameter_builder.hpp"

namespace sweep::models::dymol {
namespace {

// The vehicle: cards 8-20.
void vehicle_parameters(std::vector<ParameterDecl>& p) {
    using namespace sweep::declare;
    p.push_back(object("vehicle").doc("two-axle vehicle (cards 8-20)"));
    p.push_back(string("vehicle.name").by_default("").doc("vehicle classification (ICLASS, card 28)"));
    p.push_back(number("vehicle.wheelbase_in", "in").above(0).doc("distance the rear axle trails the front (|X1(2)|, card 8); > 0"));
    p.push_back(number("vehicle.pitch_inertia_factor", "1").by_default(1.0).above(0)
                    .doc("multiplies the pitch inertia BIZ = BM0*X12^2/12 (XFAKE(9)); > 0"));
    p.push_back(number("vehicle.roll_inertia_factor", "1").by_default(1.0).above(0)
                    .doc("multiplies the roll inertia BIX = BM0*(W1^2+W2^2)/24 (XFAKE(10)); > 0"));
    for (const std::string axle : {"front", "rear"}) {
        const std::string j = axle == "front" ? "1" : "2";
        const std::string a = "vehicle." + axle;
        p.push_back(object(a).doc(axle + " axle (axle " + j + ")"));
        p.push_back(number(a + ".track_width_in", "in").above(0).doc("track width W(" + j + ") (card 9); > 0"));
        p.push_back(number(a + ".assembly_weight_lb", "lb").above(0)
                        .doc("weight of axle, differential, brakes and tires AXAWT(" + j + ") (card 10); > 0 and below the axle's static load"));
        for (const std::string side : {"right", "left"}) {
            const std::string s = a + "." + side;
            const std::string f = side == "right" ? "R" : "L";
            p.push_back(object(s).doc(axle + " " + side + " wheel"));
            p.push_back(number(s + ".static_load_lb", "lb").above(0).doc("static wheel load AXWT" + f + "(" + j + ") (cards 19-20); > 0"));
            p.push_back(number(s + ".suspension_stiffness_lb_per_in", "lb/in").at_least(0).doc("suspension spring rate SK" + f + "(" + j + ") (cards 11-12)"));
            p.push_back(number(s + ".suspension_damping_lb_s_per_in", "lb*s/in").at_least(0).doc("suspension damping CS" + f + "(" + j + ") (cards 13-14)"));
            p.push_back(number(s + ".tire_stiffness_lb_per_in", "lb/in").at_least(0).doc("tire spring rate TK" + f + "(" + j + ") (cards 15-16)"));
            p.push_back(number(s + ".tire_damping_lb_s_per_in", "lb*s/in").at_least(0).doc("tire damping CT" + f + "(" + j + ") (cards 17-18)"));
        }
    }
}

// The pavement or soil under each wheel: cards 21-26.
void pavement_parameters(std::vector<ParameterDecl>& p) {
    using namespace sweep::declare;
    p.push_back(object("pavement").doc("pavement or soil under each wheel (cards 21-26)"));
    for (const std::string axle : {"front", "rear"}) {
        const std::string j = axle == "front" ? "1" : "2";
        p.push_back(object("pavement." + axle).doc("pavement under the " + axle + " axle"));
        for (const std::string side : {"right", "left"}) {
            const std::string s = "pavement." + axle + "." + side;
            const std::string f = side == "right" ? "R" : "L";
            p.push_back(object(s).doc("pavement under the " + axle + " " + side + " wheel"));
            p.push_back(number(s + ".stiffness_lb_per_in", "lb/in").at_least(0).doc("pavement or subgrade stiffness PK" + f + "(" + j + ")"));
            p.push_back(number(s + ".damping_lb_s_per_in", "lb*s/in").at_least(0).doc("pavement damping CP" + f + "(" + j + ")"));
            p.push_back(number(s + ".vibrating_weight_lb", "lb").above(0).doc("weight of soil vibrating with the wheel PVWT" + f + "(" + j + "); > 0"));
        }
    }
}

// The grade crossing profile: FUNCTION XBUMP, cards 2-3.
void crossing_parameters(std::vector<ParameterDecl>& p) {
    using namespace sweep::declare;
    p.push_back(object("crossing").doc("grade crossing profile (FUNCTION XBUMP, cards 2-3); absent: none"));
    struct Len { const char* key; const char* name; const char* doc; };
    const Len lengths[] = {
        {"approach_length_in", "A1", "level pavement before the crossing"},
        {"departure_length_in", "A2", "level pavement after the crossing (sets the profile length)"},
        {"middle_length_in", "EE", "level middle portion between the rails"},
    };
    for (const auto& l : lengths) {
        p.push_back(number(std::string("crossing.") + l.key, "in").at_least(0).doc(std::string(l.doc) + " (" + l.name + "); >= 0"));
    }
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
        const std::string range = q.length ? "; >= 0" : "";
        auto approach = number(std::string("crossing.") + q.key, "in").by_default(0.0)
                            .doc(std::string(q.doc) + ", approach side (" + q.names + ")" + range);
        auto exit = number(std::string("crossing.exit_") + q.key, "in")
                        .doc(std::string(q.doc) + ", exit side (" + exit_name + "); default: the approach-side value" + range);
        if (q.length) {  // 0 is legitimate: no ramp, no gap (a step)
            approach.at_least(0);
            exit.at_least(0);
        }
        p.push_back(approach);
        p.push_back(exit);
    }
}

// The bumps (FUNCTION FBUMP) and the profile points (PRFAVG).
void profile_parameters(std::vector<ParameterDecl>& p) {
    using namespace sweep::declare;
    p.push_back(object("bumps").doc("full-sine bumps on both wheel paths (FUNCTION FBUMP, card 29); absent: none"));
    p.push_back(number("bumps.start_in", "in").above(0).doc("start of the first bump (STRBMP); > 0"));
    p.push_back(number("bumps.height_in", "in").doc("amplitude of the sine (BMPHT)"));
    p.push_back(number("bumps.width_in", "in").above(0).doc("length of one full sine (BMPWDT); > 0"));
    p.push_back(number("bumps.spacing_in", "in").at_least(0).doc("start-to-start spacing (BMPSPA); default: width_in"));
    p.push_back(integer("bumps.count").by_default(4).between(0, 100000).doc("number of bumps (NMBMPS; the listing forces 4)"));
    p.push_back(object("profile").doc("profile points and tire contact averaging (PRFAVG)"));
    p.push_back(number("profile.spacing_in", "in").above(0)
                    .doc("spacing of profile points (DSPACE); > 0; the time step is spacing/speed"));
    p.push_back(number("profile.length_in", "in").above(0)
                    .doc("profile length (points = length/spacing); default: the measured file's length, else the listing's "
                         "rule for a crossing (whole 750-point records covering A1..A2); required otherwise"));
    p.push_back(number("profile.contact_length_in", "in").by_default(8.0).at_least(0)
                    .doc("tire contact length averaged over (NTA = INT(L/DSPACE+1), made odd)"));
    p.push_back(object("profile.measured").doc("measured profile from a file, added to the generated ones; absent: none"));
    p.push_back(string("profile.measured.file")
                    .input_file("base_dir")
                    .doc("CSV (distance_in,right_in,left_in) or HDF5 (/right_in, /left_in, attribute spacing_in); relative "
                         "paths are taken from the study file's folder (profile.measured.base_dir, relative to it, when given)"));
    p.push_back(string("profile.measured.format").by_default("auto").one_of({"auto", "csv", "hdf5"}).doc("file format"));
    p.push_back(number("profile.measured.scale", "1").by_default(1.0).doc("multiplies the measured heights (XFAKE(8))"));
    p.push_back(string("profile.measured.base_dir").doc("directory a relative file name is taken from (relative: to the study's folder); absent: the study's folder"));
}

// Speed, time limit, output rate and the Newmark iteration controls.
void run_parameters(std::vector<ParameterDecl>& p) {
    using namespace sweep::declare;
    // Listing comment before the first READ: "THE SPEED SHOULD BE LIMITED BETWEEN 6.0 AND 6E.0 M.P.H." (6E.0: OCR of 65.0).
    p.push_back(number("speed_mph", "mph").above(0)
                    .usually(6, 65, "the DYMOL listing limits SPEED to 6-65 mph; a speed in km/h is 1.6 times the mph value")
                    .doc("vehicle speed (SPEED, card 29); > 0 (the listing advises 6-65 mph)"));
    p.push_back(number("time_limit_s", "s").by_default(10.0).above(0).doc("time limit of the run (TLIM, card 7); > 0"));
    p.push_back(integer("output_every_steps").by_default(2).at_least(1)
                    .doc("output (and Maysmeter sample) every N steps (IFREQ, set to 2 by DRIVER)"));
    p.push_back(object("solver").by_default(json::object()).doc("Newmark iteration controls"));
    p.push_back(number("solver.tolerance", "in/s^2").by_default(0.01).above(0)
                    .doc("closure tolerance on every acceleration, absolute (CLOTOL, card 7); > 0"));
    p.push_back(integer("solver.max_passes").by_default(31).between(1, 10000)
                    .doc("passes per step before a step is cut off (the listing: 31)"));
    p.push_back(integer("solver.max_unconverged_steps").by_default(1).at_least(0)
                    .doc("steps allowed to hit the pass cap unconverged; one more fails the run (not_converged)"));
}

std::vector<ParameterDecl> build_parameters() {
    using namespace sweep::declare;
    std::vector<ParameterDecl> p;
    p.push_back(string("title").by_default("").doc("problem title (ITITLE, card 27)"));
    vehicle_parameters(p);
    pavement_parameters(p);
    crossing_parameters(p);
    profile_parameters(p);
    run_parameters(p);
    return p;
}

Outputs build_outputs() {
    OutputBuilder b;
    Outputs o;
    for (std::size_t w = 0; w < wheel_count; ++w) {
        const std::string l = wheel_labels[w];
        std::string up = l;
        for (auto& ch : up) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        o.peak_load[w] = b.add({"peak_load_" + l + "_lb", "lb", "largest total load on wheel " + up + " (output steps)"});
        o.min_load[w] = b.add({"min_load_" + l + "_lb", "lb", "smallest total load on wheel " + up + " (output steps; 0 = lift-off)"});
        o.peak_time[w] = b.add({"peak_time_" + l + "_s", "s", "time of the peak load on wheel " + up});
        o.load_coefficient[w] = b.add({"load_coefficient_" + l, "1", "dynamic load coefficient of wheel " + up + ": peak / static load"});
        o.liftoff_steps[w] =
            b.add_integer({"liftoff_steps_" + l, "1", "steps on which wheel " + up + " left the pavement (total load clipped to 0)"});
    }
    o.maysmeter = b.add({"maysmeter_in", "in", "final Maysmeter reading XMAYSA"});
    o.steps = b.add_integer({"steps", "1", "time steps computed"});
    o.output_steps = b.add_integer({"output_steps", "1", "output steps (every output_every_steps)"});
    o.max_passes = b.add_integer({"max_passes", "1", "most Newmark passes in a step"});
    o.mean_passes = b.add({"mean_passes", "1", "mean Newmark passes per step"});
    o.convergence_failures = b.add_integer({"convergence_failures", "1", "steps that hit the pass cap without meeting CLOTOL"});
    o.time_step = b.add({"time_step_s", "s", "time step H = spacing / speed"});
    o.decls = b.take();
    return o;
}

SeriesOutputs build_series() {
    SeriesBuilder b;
    SeriesOutputs s;
    s.time = b.add({"time_s", "s", "time of each output step"});
    s.distance = b.add({"distance_in", "in", "distance travelled by the front axle"});
    for (std::size_t w = 0; w < wheel_count; ++w)
        s.excitation[w] =
            b.add({std::string("excitation_") + wheel_labels[w] + "_in", "in", "averaged wheel-path excitation under the wheel"});
    for (std::size_t w = 0; w < wheel_count; ++w)
        s.load[w] = b.add({std::string("load_") + wheel_labels[w] + "_lb", "lb", "total wheel load"});
    s.maysmeter = b.add({"maysmeter_in", "in", "accumulated Maysmeter reading"});
    s.decls = b.take();
    return s;
}

}  // namespace

const std::vector<ParameterDecl>& declared_parameters() { return built_once<build_parameters>(); }
const Outputs& declared_outputs() { return built_once<build_outputs>(); }
const SeriesOutputs& declared_series() { return built_once<build_series>(); }

}  // namespace sweep::models::dymol
