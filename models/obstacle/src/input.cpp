// JSON -> RunInput, with all validation that does not need the physics.
#include <algorithm>
#include <cmath>
#include <string>

#include "models/obstacle/declarations.hpp"
#include "models/obstacle/input.hpp"
#include "sweep/input_declarations.hpp"
#include "sweep/parameter_builder.hpp"

// Every range, default and choice list is the declaration's (declarations.cpp): this file states
// only the rules between fields.
namespace sweep::models::obstacle {
namespace {

std::string num(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

// "powered"/"braked": a boolean for every wheel of the support, or [front wheel, rear wheel].
std::array<bool, 2> wheel_flags(const InputView& in, std::string_view key, bool bogie) {
    const auto& v = *in.value(key);  // declared false by default
    if (v.is_boolean()) return {v.get<bool>(), bogie && v.get<bool>()};
    if (v.is_array() && v.size() == (bogie ? 2u : 1u) && std::all_of(v.begin(), v.end(), [](const auto& e) { return e.is_boolean(); }))
        return {v[0].get<bool>(), bogie && v[v.size() - 1].get<bool>()};
    in.fail(key, std::string("expected a boolean or an array of ") + (bogie ? "2 booleans (front, rear wheel)" : "1 boolean") +
                     ", got " + json_type_name(v));
}

Payload parse_payload(const InputView& in) {
    in.only();
    return {in.number("weight_lb"), in.number("x_in"), in.number("z_in")};
}

SupportInput parse_support(const InputView& in) {
    in.only();
    SupportInput s;
    s.name = in.string("name");
    s.x_in = in.number("x_in");
    s.radius_in = in.number("radius_in");
    s.load_lb = in.number("load_lb");
    if (auto b = in.optional_object("bogie")) {
        b->only();
        BogieInput bogie;
        bogie.width_in = b->number("width_in");
        bogie.limit_up_deg = b->number("limit_up_deg");
        bogie.limit_down_deg = b->number("limit_down_deg");
        if (!(bogie.limit_down_deg < bogie.limit_up_deg))
            b->fail("limit_down_deg", "bogie limits reversed: limit_down_deg " + num(bogie.limit_down_deg) +
                                           " must be below limit_up_deg " + num(bogie.limit_up_deg));
        s.bogie = bogie;
    }
    s.powered = wheel_flags(in, "powered", s.bogie.has_value());
    s.braked = wheel_flags(in, "braked", s.bogie.has_value());
    return s;
}

// x_in of a bottom-profile point. Outside its declared range (>= 0 for the prime mover, <= 0 for the
// trailer) the point is on the wrong side of the hitch, and the message says so.
double profile_x(const InputView& point) {
    const Range range = declare::range_of(point.declaration("x_in"));
    const auto it = point.json().find("x_in");
    if (it != point.json().end() && it->is_number() && !range.contains(it->get<double>())) {
        const bool trailer = range.max.has_value();
        point.fail("x_in", std::string("bottom-profile point ") + (trailer ? "ahead of" : "behind") + " the hitch (expected x_in " +
                               range.describe() + ")");
    }
    return point.number("x_in");
}

std::vector<ProfilePoint> parse_profile(const InputView& parent, std::string_view key) {
    const auto items = parent.array(key);
    if (items.empty()) parent.fail(key, "empty bottom profile (expected at least 1 point {x_in, z_in}, front to rear)");
    std::vector<ProfilePoint> out;
    for (std::size_t i = 0; i < items.size(); ++i) {
        items[i].only();
        ProfilePoint p{profile_x(items[i]), items[i].number("z_in")};
        if (i > 0 && !(p.x_in < out.back().x_in))  // E20: CLEAR needs strictly decreasing x
            items[i].fail("x_in", "bottom profile not ordered front to rear (expected x_in < " + num(out.back().x_in) + ")");
        out.push_back(p);
    }
    return out;
}

void inside_body(const InputView& support, const std::vector<ProfilePoint>& profile) {
    const double x = support.number("x_in");
    const double hi = profile.front().x_in, lo = std::min(profile.back().x_in, 0.0);
    if (x < lo || x > hi)
        support.fail("x_in", "support lies outside the body (expected x_in in [" + num(lo) + ", " + num(hi) +
                                 "], the bottom profile and hitch)");
}

Terrain parse_terrain(const InputView& root) {
    Terrain t;
    const InputView in = root.object("terrain");  // declared {} by default, as are its two objects
    in.only();
    const char* keys[3] = {"front", "rear", "trailer"};
    const InputView rr = in.object("rolling_resistance");
    rr.only();
    for (int i = 0; i < 3; ++i) t.rolling_resistance[i] = rr.number(keys[i]);
    const InputView fmu = in.object("friction");
    fmu.only();
    for (int i = 0; i < 3; ++i) t.friction[i] = fmu.number(keys[i]);
    return t;
}

Options parse_options(const InputView& root) {
    Options o;
    const InputView in = root.object("options");  // declared {} by default
    in.only();
    o.tolerance = in.choice("tolerance") == "tight" ? ToleranceMode::tight : ToleranceMode::legacy;
    o.raf = in.number("raf");
    o.clrmin_start_in = in.number("clrmin_start_in");
    o.moveb_dmax = in.number("moveb_dmax");
    o.ditch_bottom_check = in.boolean("ditch_bottom_check");
    o.angle_snap = in.boolean("angle_snap");
    o.spridler_on_support_profile = in.choice("spridler_profile") == "support";
    if (o.tolerance == ToleranceMode::tight) o.wheel2_halvings = 50;
    const double refined_step = in.number("refined_step_in");
    if (in.choice("sampling") == "refined") o.refined_step_in = refined_step;
    return o;
}

VehicleInput parse_vehicle(const InputView& in) {
    in.only();
    VehicleInput v;
    v.title = in.string("title");
    if (auto u = in.optional_object("units")) {
        u->only();
        for (const char* unit : {"length", "force", "angle"}) u->choice(unit);  // one choice each: in, lb, deg
    }
    v.tracked = in.choice("type") == "tracked";
    const long long units = in.integer("unit_count");
    v.hitch_height_in = in.number("hitch_height_in");
    v.cg_height_in = in.number("cg_height_in");
    v.payload = in.has("payload") ? parse_payload(in.object("payload")) : Payload{};
    const auto supports = in.array("supports");
    if (supports.size() != 2)
        in.fail("supports", "expected exactly 2 supports (front, rear) for the prime mover, got " + std::to_string(supports.size()));
    v.supports[0] = parse_support(supports[0]);
    v.supports[1] = parse_support(supports[1]);
    if (!(v.supports[0].x_in > v.supports[1].x_in))
        supports[1].fail("x_in", "rear support not behind the front support (expected x_in < " + num(v.supports[0].x_in) + ")");
    if (v.supports[0].load_lb + v.supports[1].load_lb <= 0.0)
        supports[0].fail("load_lb", "the prime mover has no weight (expected load_lb of the supports to sum > 0)");
    v.bottom_profile = parse_profile(in, "bottom_profile");
    for (const auto& s : supports) inside_body(s, v.bottom_profile);

    if (v.tracked) {
        v.girderized = in.choice("track") == "girderized";
        const auto sp = in.array("spridlers");
        if (sp.size() != 2)
            in.fail("spridlers", "expected exactly 2 spridlers (front sprocket/idler, rear) for a tracked vehicle, got " +
                                     std::to_string(sp.size()));
        for (int k = 0; k < 2; ++k) {
            sp[k].only();
            auto& s = v.spridlers[k];
            s.name = sp[k].string("name");
            s.x_in = sp[k].number("x_in");
            s.z_in = sp[k].number("z_in");
            s.radius_in = sp[k].number("radius_in");
            s.powered = sp[k].boolean("powered");
            s.braked = sp[k].boolean("braked");
            inside_body(sp[k], v.bottom_profile);
        }
        if (!(v.spridlers[0].x_in > v.spridlers[1].x_in))
            sp[1].fail("x_in", "rear spridler not behind the front spridler (expected x_in < " + num(v.spridlers[0].x_in) + ")");
    } else {
        if (in.has("track")) in.fail("track", "track type given for a wheeled vehicle (expected no track unless type = tracked)");
        if (in.has("spridlers")) in.fail("spridlers", "spridlers given for a wheeled vehicle (expected no spridlers unless type = tracked)");
    }

    if (units == 1) {
        if (in.has("trailer"))
            in.fail("trailer", "trailer data given for a one-unit vehicle (expected no trailer when unit_count = 1)");
    } else {
        if (v.tracked) in.fail("unit_count", "tracked vehicles with a trailer are not simulated (expected unit_count = 1)");
        const InputView t = in.object("trailer");
        t.only();
        TrailerInput trailer;
        trailer.tongue_weight_lb = t.number("tongue_weight_lb");
        trailer.cg_height_in = t.number("cg_height_in");
        trailer.payload = t.has("payload") ? parse_payload(t.object("payload")) : Payload{};
        const InputView s = t.object("support");
        trailer.support = parse_support(s);
        if (!(trailer.support.x_in < 0.0)) s.fail("x_in", "trailer support not behind the hitch (expected x_in < 0)");
        trailer.bottom_profile = parse_profile(t, "bottom_profile");
        const double tail = trailer.bottom_profile.back().x_in;
        if (trailer.support.x_in < tail)
            s.fail("x_in", "support lies outside the body (expected x_in in [" + num(tail) + ", 0], the trailer bottom profile)");
        if (trailer.support.load_lb + trailer.tongue_weight_lb <= 0.0)
            s.fail("load_lb", "the trailer has no weight (expected load_lb + tongue_weight_lb > 0)");
        v.trailer = trailer;
    }
    return v;
}

}  // namespace

RunInput parse_input(const InputView& root) {
    root.only();
    RunInput r;
    r.vehicle = parse_vehicle(root.object("vehicle"));
    r.terrain = parse_terrain(root);
    const InputView ob = root.object("obstacle");
    ob.only();
    r.obstacle.height_in = ob.number("height_in");
    r.obstacle.approach_angle_deg = ob.number("approach_angle_deg");
    r.obstacle.width_in = ob.number("width_in");
    r.grade_percent = root.number("grade_percent");
    r.options = parse_options(root);
    return r;
}

RunInput parse_input(const nlohmann::json& json) { return parse_input(declarations_of<declared_parameters>().view(json)); }

}  // namespace sweep::models::obstacle
