#include "models/dymol/input.hpp"

#include <cmath>
#include <sstream>

#include "models/dymol/declarations.hpp"
#include "models/dymol/profile_pipeline.hpp"
#include "sweep/error.hpp"
#include "sweep/input_declarations.hpp"

// Every range, default and choice list is the declaration's (declarations.cpp): this file states
// only the defaults one field takes from another and the rules between fields.
namespace sweep::models::dymol {
namespace {

WheelSide parse_side(const InputView& in) {
    in.only();
    WheelSide s;
    s.static_load_lb = in.number("static_load_lb");
    s.suspension_stiffness_lb_per_in = in.number("suspension_stiffness_lb_per_in");
    s.suspension_damping_lb_s_per_in = in.number("suspension_damping_lb_s_per_in");
    s.tire_stiffness_lb_per_in = in.number("tire_stiffness_lb_per_in");
    s.tire_damping_lb_s_per_in = in.number("tire_damping_lb_s_per_in");
    return s;
}

Axle parse_axle(const InputView& in) {
    in.only();
    Axle a;
    a.track_width_in = in.number("track_width_in");
    a.assembly_weight_lb = in.number("assembly_weight_lb");
    a.right = parse_side(in.object("right"));
    a.left = parse_side(in.object("left"));
    const double body = a.right.static_load_lb + a.left.static_load_lb - a.assembly_weight_lb;
    if (!(body > 0.0)) {
        std::ostringstream msg;
        msg.precision(12);
        msg << "value " << a.assembly_weight_lb << " out of range (expected a number < " <<
            a.right.static_load_lb + a.left.static_load_lb << ", the axle's static load: the body weight over it must be > 0)";
        in.fail("assembly_weight_lb", msg.str());
    }
    return a;
}

Vehicle parse_vehicle(const InputView& in) {
    in.only();
    Vehicle v;
    v.name = in.string("name");
    v.wheelbase_in = in.number("wheelbase_in");
    v.pitch_inertia_factor = in.number("pitch_inertia_factor");
    v.roll_inertia_factor = in.number("roll_inertia_factor");
    v.front = parse_axle(in.object("front"));
    v.rear = parse_axle(in.object("rear"));
    return v;
}

PavementUnderWheel parse_pavement_wheel(const InputView& in) {
    in.only();
    PavementUnderWheel p;
    p.stiffness_lb_per_in = in.number("stiffness_lb_per_in");
    p.damping_lb_s_per_in = in.number("damping_lb_s_per_in");
    p.vibrating_weight_lb = in.number("vibrating_weight_lb");
    return p;
}

Crossing parse_crossing(const InputView& in) {
    in.only();
    Crossing c;
    c.approach_length_in = in.number("approach_length_in");
    c.departure_length_in = in.number("departure_length_in");
    c.middle_length_in = in.number("middle_length_in");
    // Each exit-side value defaults to its approach-side value (a symmetric crossing).
    auto pair = [&](const char* key, const char* exit_key, double& value, double& exit_value) {
        value = in.number(key);
        exit_value = in.number_or(exit_key, value);
    };
    pair("ramp_length_in", "exit_ramp_length_in", c.ramp_length_in, c.exit_ramp_length_in);
    pair("gap_width_in", "exit_gap_width_in", c.gap_width_in, c.exit_gap_width_in);
    pair("flangeway_width_in", "exit_flangeway_width_in", c.flangeway_width_in, c.exit_flangeway_width_in);
    pair("rail_top_width_in", "exit_rail_top_width_in", c.rail_top_width_in, c.exit_rail_top_width_in);
    pair("ramp_toe_step_in", "exit_ramp_toe_step_in", c.ramp_toe_step_in, c.exit_ramp_toe_step_in);
    pair("ramp_rise_in", "exit_ramp_rise_in", c.ramp_rise_in, c.exit_ramp_rise_in);
    pair("gap_depth_in", "exit_gap_depth_in", c.gap_depth_in, c.exit_gap_depth_in);
    pair("rail_height_in", "exit_rail_height_in", c.rail_height_in, c.exit_rail_height_in);
    pair("flangeway_depth_in", "exit_flangeway_depth_in", c.flangeway_depth_in, c.exit_flangeway_depth_in);
    return c;
}

Bumps parse_bumps(const InputView& in) {
    in.only();
    Bumps b;
    b.start_in = in.number("start_in");
    b.height_in = in.number("height_in");
    b.width_in = in.number("width_in");
    b.spacing_in = in.number_or("spacing_in", b.width_in);
    b.count = in.integer("count");
    return b;
}

MeasuredProfile parse_measured(const InputView& in) {
    in.only();
    MeasuredProfile m;
    const std::string file = in.string("file");
    if (file.empty()) in.fail("file", "expected a non-empty file name");
    std::filesystem::path path(file);
    if (path.is_relative() && in.has("base_dir")) path = std::filesystem::path(in.string("base_dir")) / path;
    m.file = path;
    std::string format = in.choice("format");
    if (format == "auto") {
        const auto ext = path.extension().string();
        if (ext == ".h5" || ext == ".hdf5" || ext == ".he5") format = "hdf5";
        else if (ext == ".csv" || ext == ".txt") format = "csv";
        else in.fail("format", "cannot tell the format from the extension \"" + ext + "\" (expected \"csv\" or \"hdf5\")");
    }
    m.format = format == "hdf5" ? ProfileFormat::hdf5 : ProfileFormat::csv;
    m.scale = in.number("scale");
    return m;
}

ProfileSpec parse_profile(const InputView& in) {
    in.only();
    ProfileSpec p;
    p.spacing_in = in.number("spacing_in");
    if (in.has("length_in")) p.length_in = in.number("length_in");
    p.contact_length_in = in.number("contact_length_in");
    if (auto m = in.optional_object("measured")) p.measured = parse_measured(*m);
    return p;
}

Solver parse_solver(const InputView& in) {
    in.only();
    Solver s;
    s.tolerance = in.number("tolerance");
    s.max_passes = in.integer("max_passes");
    s.max_unconverged_steps = in.integer("max_unconverged_steps");
    return s;
}

}  // namespace

Params parse_params(const nlohmann::json& input) { return parse_params(declarations_of<declared_parameters>().view(input)); }

Params parse_params(const InputView& in) {
    in.only();
    Params p;
    p.title = in.string("title");
    p.vehicle = parse_vehicle(in.object("vehicle"));
    const InputView pavement = in.object("pavement");
    pavement.only();
    for (const char* axle : {"front", "rear"}) {
        const InputView a = pavement.object(axle);
        a.only();
        const std::size_t base = std::string(axle) == "front" ? 0 : 2;
        p.pavement[base] = parse_pavement_wheel(a.object("right"));
        p.pavement[base + 1] = parse_pavement_wheel(a.object("left"));
    }
    if (auto c = in.optional_object("crossing")) p.crossing = parse_crossing(*c);
    if (auto b = in.optional_object("bumps")) p.bumps = parse_bumps(*b);
    p.profile = parse_profile(in.object("profile"));
    p.speed_mph = in.number("speed_mph");
    p.time_limit_s = in.number("time_limit_s");
    p.output_every_steps = in.integer("output_every_steps");
    p.solver = parse_solver(in.object("solver"));  // declared {} by default

    // Cross-field rules.
    if (!p.profile.length_in && !p.crossing && !p.profile.measured) {
        throw InputError("/profile/length_in",
                         "missing required field (expected a number > 0: the profile length is needed when there is "
                         "no crossing and no measured profile)");
    }
    if (p.profile.length_in) {
        const double points = *p.profile.length_in / p.profile.spacing_in;
        if (points < 3.0) {
            throw InputError("/profile/length_in", "profile too short: " + std::to_string(points) +
                                                       " points (expected at least 3 points of spacing_in)");
        }
    }
    return p;
}

std::optional<ProfileData> load_measured_profile(const Params& p) {
    if (!p.profile.measured) return std::nullopt;
    const MeasuredProfile& m = *p.profile.measured;
    ProfileData data;
    try {
        data = read_profile_file(m.file, m.format);
    } catch (const FileInputError& e) {
        throw InputError("/profile/measured/file", e.what());
    }
    const double spacing = p.profile.spacing_in;
    // The file's spacing must be the input's: profilometer spacings are given to 1e-6 relative.
    if (std::abs(data.spacing_in - spacing) > 1e-6 * spacing) {
        std::ostringstream msg;
        msg.precision(12);
        msg << m.file.string() << ": profile spacing " << data.spacing_in << " in differs from profile.spacing_in = "
            << spacing << " in";
        throw InputError("/profile/measured/file", msg.str());
    }
    if (p.profile.length_in) {
        const std::size_t wanted = profile_points(p, &data);
        if (wanted > data.right_in.size()) {
            std::ostringstream msg;
            msg.precision(12);
            msg << "value " << *p.profile.length_in << " out of range (expected a number <= "
                << static_cast<double>(data.right_in.size()) * spacing << ", the length of " << m.file.string() << ")";
            throw InputError("/profile/length_in", msg.str());
        }
    }
    if (data.right_in.size() < 3) {
        throw InputError("/profile/measured/file", m.file.string() + ": expected at least 3 profile points");
    }
    return data;
}

}  // namespace sweep::models::dymol
