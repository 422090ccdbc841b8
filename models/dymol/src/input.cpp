#include "models/dymol/input.hpp"

#include <cmath>
#include <sstream>

#include "models/dymol/profile_pipeline.hpp"
#include "sweep/error.hpp"
#include "sweep/input.hpp"

namespace sweep::models::dymol {
namespace {

Range between(std::optional<double> min, std::optional<double> max, bool min_exclusive = false) {
    Range r;
    r.min = min;
    r.max = max;
    r.min_exclusive = min_exclusive;
    return r;
}
const Range positive = between(0.0, std::nullopt, true);
const Range non_negative = between(0.0, std::nullopt);
const Range any{};

WheelSide parse_side(const InputView& in) {
    in.only({"static_load_lb", "suspension_stiffness_lb_per_in", "suspension_damping_lb_s_per_in",
             "tire_stiffness_lb_per_in", "tire_damping_lb_s_per_in"});
    WheelSide s;
    s.static_load_lb = in.number("static_load_lb", positive);
    s.suspension_stiffness_lb_per_in = in.number("suspension_stiffness_lb_per_in", non_negative);
    s.suspension_damping_lb_s_per_in = in.number("suspension_damping_lb_s_per_in", non_negative);
    s.tire_stiffness_lb_per_in = in.number("tire_stiffness_lb_per_in", non_negative);
    s.tire_damping_lb_s_per_in = in.number("tire_damping_lb_s_per_in", non_negative);
    return s;
}

Axle parse_axle(const InputView& in) {
    in.only({"track_width_in", "assembly_weight_lb", "right", "left"});
    Axle a;
    a.track_width_in = in.number("track_width_in", positive);
    a.assembly_weight_lb = in.number("assembly_weight_lb", positive);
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
    in.only({"name", "wheelbase_in", "pitch_inertia_factor", "roll_inertia_factor", "front", "rear"});
    Vehicle v;
    v.name = in.string_or("name", "");
    v.wheelbase_in = in.number("wheelbase_in", positive);
    v.pitch_inertia_factor = in.number_or("pitch_inertia_factor", 1.0, positive);
    v.roll_inertia_factor = in.number_or("roll_inertia_factor", 1.0, positive);
    v.front = parse_axle(in.object("front"));
    v.rear = parse_axle(in.object("rear"));
    return v;
}

PavementUnderWheel parse_pavement_wheel(const InputView& in) {
    in.only({"stiffness_lb_per_in", "damping_lb_s_per_in", "vibrating_weight_lb"});
    PavementUnderWheel p;
    p.stiffness_lb_per_in = in.number("stiffness_lb_per_in", non_negative);
    p.damping_lb_s_per_in = in.number("damping_lb_s_per_in", non_negative);
    p.vibrating_weight_lb = in.number("vibrating_weight_lb", positive);
    return p;
}

Crossing parse_crossing(const InputView& in) {
    in.only({"approach_length_in", "departure_length_in", "ramp_length_in", "exit_ramp_length_in", "gap_width_in",
             "exit_gap_width_in", "flangeway_width_in", "exit_flangeway_width_in", "rail_top_width_in",
             "exit_rail_top_width_in", "middle_length_in", "ramp_toe_step_in", "exit_ramp_toe_step_in", "ramp_rise_in",
             "exit_ramp_rise_in", "gap_depth_in", "exit_gap_depth_in", "rail_height_in", "exit_rail_height_in",
             "flangeway_depth_in", "exit_flangeway_depth_in"});
    Crossing c;
    c.approach_length_in = in.number("approach_length_in", non_negative);
    c.departure_length_in = in.number("departure_length_in", non_negative);
    c.middle_length_in = in.number("middle_length_in", non_negative);
    // Each exit-side value defaults to its approach-side value (a symmetric crossing).
    auto pair = [&](const char* key, const char* exit_key, double& value, double& exit_value, const Range& range) {
        value = in.number_or(key, 0.0, range);
        exit_value = in.number_or(exit_key, value, range);
    };
    pair("ramp_length_in", "exit_ramp_length_in", c.ramp_length_in, c.exit_ramp_length_in, non_negative);
    pair("gap_width_in", "exit_gap_width_in", c.gap_width_in, c.exit_gap_width_in, non_negative);
    pair("flangeway_width_in", "exit_flangeway_width_in", c.flangeway_width_in, c.exit_flangeway_width_in, non_negative);
    pair("rail_top_width_in", "exit_rail_top_width_in", c.rail_top_width_in, c.exit_rail_top_width_in, non_negative);
    pair("ramp_toe_step_in", "exit_ramp_toe_step_in", c.ramp_toe_step_in, c.exit_ramp_toe_step_in, any);
    pair("ramp_rise_in", "exit_ramp_rise_in", c.ramp_rise_in, c.exit_ramp_rise_in, any);
    pair("gap_depth_in", "exit_gap_depth_in", c.gap_depth_in, c.exit_gap_depth_in, any);
    pair("rail_height_in", "exit_rail_height_in", c.rail_height_in, c.exit_rail_height_in, any);
    pair("flangeway_depth_in", "exit_flangeway_depth_in", c.flangeway_depth_in, c.exit_flangeway_depth_in, any);
    return c;
}

Bumps parse_bumps(const InputView& in) {
    in.only({"start_in", "height_in", "width_in", "spacing_in", "count"});
    Bumps b;
    b.start_in = in.number("start_in", positive);
    b.height_in = in.number("height_in", any);
    b.width_in = in.number("width_in", positive);
    b.spacing_in = in.number_or("spacing_in", b.width_in, non_negative);
    b.count = in.integer_or("count", 4, between(0.0, 100000.0));
    return b;
}

MeasuredProfile parse_measured(const InputView& in) {
    in.only({"file", "format", "scale", "base_dir"});
    MeasuredProfile m;
    const std::string file = in.string("file");
    if (file.empty()) in.fail("file", "expected a non-empty file name");
    std::filesystem::path path(file);
    if (path.is_relative() && in.has("base_dir")) path = std::filesystem::path(in.string("base_dir")) / path;
    m.file = path;
    std::string format = "auto";
    if (in.has("format")) format = in.choice("format", {"auto", "csv", "hdf5"});
    if (format == "auto") {
        const auto ext = path.extension().string();
        if (ext == ".h5" || ext == ".hdf5" || ext == ".he5") format = "hdf5";
        else if (ext == ".csv" || ext == ".txt") format = "csv";
        else in.fail("format", "cannot tell the format from the extension \"" + ext + "\" (expected \"csv\" or \"hdf5\")");
    }
    m.format = format == "hdf5" ? ProfileFormat::hdf5 : ProfileFormat::csv;
    m.scale = in.number_or("scale", 1.0, any);
    return m;
}

ProfileSpec parse_profile(const InputView& in) {
    in.only({"spacing_in", "length_in", "contact_length_in", "measured"});
    ProfileSpec p;
    p.spacing_in = in.number("spacing_in", positive);
    if (in.has("length_in")) p.length_in = in.number("length_in", positive);
    p.contact_length_in = in.number_or("contact_length_in", 8.0, non_negative);
    if (auto m = in.optional_object("measured")) p.measured = parse_measured(*m);
    return p;
}

Solver parse_solver(const InputView& in) {
    in.only({"tolerance", "max_passes", "max_unconverged_steps"});
    Solver s;
    s.tolerance = in.number_or("tolerance", 0.01, positive);
    s.max_passes = in.integer_or("max_passes", 31, between(1.0, 10000.0));
    s.max_unconverged_steps = in.integer_or("max_unconverged_steps", 1, non_negative);
    return s;
}

}  // namespace

Params parse_params(const nlohmann::json& input) {
    const InputView in(input, "");
    in.only({"title", "vehicle", "pavement", "crossing", "bumps", "profile", "speed_mph", "time_limit_s",
             "output_every_steps", "solver"});
    Params p;
    p.title = in.string_or("title", "");
    p.vehicle = parse_vehicle(in.object("vehicle"));
    const InputView pavement = in.object("pavement");
    pavement.only({"front", "rear"});
    for (const char* axle : {"front", "rear"}) {
        const InputView a = pavement.object(axle);
        a.only({"right", "left"});
        const std::size_t base = std::string(axle) == "front" ? 0 : 2;
        p.pavement[base] = parse_pavement_wheel(a.object("right"));
        p.pavement[base + 1] = parse_pavement_wheel(a.object("left"));
    }
    if (auto c = in.optional_object("crossing")) p.crossing = parse_crossing(*c);
    if (auto b = in.optional_object("bumps")) p.bumps = parse_bumps(*b);
    p.profile = parse_profile(in.object("profile"));
    p.speed_mph = in.number("speed_mph", positive);
    p.time_limit_s = in.number_or("time_limit_s", 10.0, positive);
    p.output_every_steps = in.integer_or("output_every_steps", 2, between(1.0, std::nullopt));
    if (auto s = in.optional_object("solver")) p.solver = parse_solver(*s);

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
