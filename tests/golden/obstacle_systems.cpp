// crossing_systems(): the crossing loop of cross() walked again, the EQSOL systems rebuilt.
#include "obstacle_systems.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "models/obstacle/crossing.hpp"
#include "models/obstacle/forces.hpp"
#include "models/obstacle/moveb.hpp"
#include "models/obstacle/input.hpp"

namespace golden {
namespace {

namespace so = sweep::models::obstacle;
using so::SmallVector;

// The EQSOL settings crossing.cpp gives FORCES and MOVEB (a mismatch shows in the capture check).
so::EqsolSettings forces_settings(so::ToleranceMode mode) {
    so::EqsolSettings s;
    s.cauchy_first_step = true;
    if (mode == so::ToleranceMode::tight) s = {1e-6, 100.0, 1e-8, 2000, false};
    return s;
}
so::EqsolSettings moveb_settings(so::ToleranceMode mode, double step, double dmax) {
    if (mode == so::ToleranceMode::tight) return {1e-7, dmax, 1e-14, 2000, false};
    return {0.001, dmax, 0.1 * step, 500, true};
}

struct Crossing {
    so::RunInput input;
    so::Vehicle vehicle;
    so::Geometry geometry;
};

std::shared_ptr<const Crossing> set_up(const std::string& vehicle, const so::Obstacle& obstacle, so::ToleranceMode mode) {
    std::ifstream in(std::string(SWEEP_SOURCE_DIR) + "/configs/vehicles/" + vehicle + ".json");
    const nlohmann::json input = {
        {"vehicle", nlohmann::json::parse(in)},
        {"obstacle", {{"height_in", obstacle.height_in}, {"approach_angle_deg", obstacle.approach_angle_deg}, {"width_in", obstacle.width_in}}},
        {"options", {{"tolerance", mode == so::ToleranceMode::tight ? "tight" : "legacy"}}}};
    auto c = std::make_shared<Crossing>();
    c->input = so::parse_input(input);
    const so::Options& o = c->input.options;
    c->vehicle = so::preprocess(c->input.vehicle, {o.angle_snap});
    so::Obstacle ob = c->input.obstacle;
    if (180.0 - ob.approach_angle_deg < 0.0) ob.height_in = -std::fabs(ob.height_in);  // a ditch, as cross()
    c->geometry = so::obgeom(c->vehicle, ob, 0.0, {o.ditch_bottom_check, o.angle_snap});
    return c;
}

// FORCES' system at this state: its starting values and scaling (FORCES before EQSOL).
ObstacleSystem forces_system(const std::shared_ptr<const Crossing>& c, const so::State& s, so::ForceUnknowns xn,
                             const std::array<double, so::support_slots>& crr, const so::EqsolSettings& settings) {
    const so::Vehicle& v = c->vehicle;
    const auto setup = std::make_shared<const so::ForceSetup>(so::force_setup(v, s, crr));
    for (int i = 0; i < v.support_count; ++i)
        if (s.nw_previous[i] != so::BogieState::both && s.nw[i] == so::BogieState::both) xn[i + 1] *= 0.5;
    const int neq = v.unit_count == 1 ? 3 : 6;
    if (neq == 3) xn[3] = xn[4] = xn[5] = 0.0;
    int n = 0;
    double salpha = 0.0;
    for (int i = 0; i < v.support_count; ++i) {
        if (s.nw[i] != so::BogieState::rear_only) { ++n; salpha += setup->sin_slope[i][0] - crr[i]; }
        if (v.bogie[i] && s.nw[i] != so::BogieState::front_only) { ++n; salpha += setup->sin_slope[i][1] - crr[i]; }
    }
    xn[0] = salpha / n;
    std::array<double, 6> scale{1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    ObstacleSystem sys;
    sys.x0.resize(neq);
    sys.x0[0] = xn[0];
    for (int l = 1; l < neq; ++l) {  // IFIX(LOG10|XN|) and 10 to that power, as the listing
        if (xn[l] > -0.01 && xn[l] < 0.01) xn[l] = 0.01;
        scale[l] = std::pow(10.0, std::trunc(std::log10(std::fabs(xn[l]))));
        sys.x0[l] = xn[l] / scale[l];
    }
    sys.residual = [setup, scale, neq, keep = c](const SmallVector& x, SmallVector& f) {
        so::ForceUnknowns u{};
        for (int l = 0; l < neq; ++l) u[l] = x[l] * scale[l];
        const auto r = so::force_residuals(*setup, u);
        for (int l = 0; l < neq; ++l) f[l] = r[l];
    };
    sys.settings = settings;
    return sys;
}

// ELEVAT of MOVEB's first pass (every bogie on both wheels): unknowns CG x', z', pitch, then the
// relative beam angle of each bogie; equations the step constraint and each wheel's elevation.
ObstacleSystem moveb_system(const std::shared_ptr<const Crossing>& c, const so::State& s, const so::EqsolSettings& settings) {
    const so::Vehicle& v = c->vehicle;
    const double step = c->geometry.step_in;
    int neql = 3;
    SmallVector xl = SmallVector::Zero(5);
    if (v.bogie[0]) { neql = 4; xl[3] = s.beam[0]; }
    if (v.bogie[1]) { neql += 1; xl[neql - 1] = s.beam[1]; }
    ObstacleSystem sys;
    sys.x0 = xl.head(neql);
    sys.x0[0] = s.x_cg[0] + step * std::cos(0.0);
    sys.x0[1] = s.z_cg[0] + step * std::sin(0.0);
    sys.x0[2] = s.pitch[0];
    const bool euclidean = c->input.options.tolerance == so::ToleranceMode::tight;
    sys.residual = [c, step, neql, euclidean, x_prev = s.x_cg[0], z_prev = s.z_cg[0]](const SmallVector& x, SmallVector& elev) {
        const so::Vehicle& veh = c->vehicle;
        const double dx = x[0] - x_prev, dz = x[1] - z_prev;
        elev[0] = euclidean ? std::hypot(dx, dz) - step : dx - std::sqrt(std::fabs(step * step - dz * dz));
        int slot = 3;
        for (int i = 0; i < 2; ++i) {
            const double to_support = veh.to_support[i].angle + x[2];
            const double xb = x[0] + veh.to_support[i].r * std::cos(to_support);
            const double zb = x[1] + veh.to_support[i].r * std::sin(to_support);
            const int first_eq = i == 0 ? 1 : (veh.bogie[1] ? neql - 2 : neql - 1);
            if (!veh.bogie[i]) {
                elev[first_eq] = so::wheel3(c->geometry.hub[i], xb, zb).elevation_in;
                continue;
            }
            const double beam = x[slot++] + x[2], half = 0.5 * veh.bogie_width_in[i];
            const double ux = std::cos(beam), uz = std::sin(beam);
            elev[first_eq] = so::wheel3(c->geometry.hub[i], xb + half * ux, zb + half * uz).elevation_in;
            elev[first_eq + 1] = so::wheel3(c->geometry.hub[i], xb - half * ux, zb - half * uz).elevation_in;
        }
    };
    sys.settings = settings;
    return sys;
}

std::string label(const std::string& vehicle, const so::Obstacle& o, so::ToleranceMode mode) {
    char text[128];
    std::snprintf(text, sizeof text, "%s %g/%g/%g %s", vehicle.c_str(), o.height_in, o.approach_angle_deg, o.width_in,
                  mode == so::ToleranceMode::tight ? "tight" : "legacy");
    return text;
}

}  // namespace

std::vector<ObstacleSystem> crossing_systems(const std::string& vehicle, const so::Obstacle& obstacle,
                                             so::ToleranceMode mode, const std::vector<int>& positions) {
    const auto c = set_up(vehicle, obstacle, mode);
    const so::Vehicle& v = c->vehicle;
    const so::Geometry& g = c->geometry;
    const so::Options& o = c->input.options;
    std::array<double, so::support_slots> crr{};
    for (int i = 0; i < 3; ++i) crr[i] = c->input.terrain.rolling_resistance[i];
    so::State s = so::initial_position(v, g, o);
    so::ForceUnknowns xn{};  // cross()'s starting values (D3)
    xn[0] = crr[0];
    for (int i = 0; i < v.support_count; ++i) xn[i + 1] = v.load_lb[i] + (v.payload1_lb + v.payload2_lb) / v.support_count;
    xn[5] = v.tongue_weight_lb;
    const so::EqsolSettings fset = forces_settings(mode);
    const so::EqsolSettings mset = moveb_settings(mode, g.step_in, o.moveb_dmax);
    std::vector<ObstacleSystem> out;
    const so::CrossingResult model_run = so::cross(v, c->input.terrain, c->input.obstacle, 0.0, o, true);
    const so::History& h = *model_run.history;
    auto on_path = [&](int position) {
        const auto k = static_cast<std::size_t>(position - 1);
        return k < h.x_cg_in.size() && std::bit_cast<std::uint64_t>(h.x_cg_in[k]) == std::bit_cast<std::uint64_t>(s.x_cg[0]) &&
               std::bit_cast<std::uint64_t>(h.z_cg_in[k]) == std::bit_cast<std::uint64_t>(s.z_cg[0]) &&
               std::bit_cast<std::uint64_t>(h.pitch_rad[k]) == std::bit_cast<std::uint64_t>(s.pitch[0]);
    };
    for (int position = 1; s.x_wheel[0][0] <= g.hub[so::front].hx[so::breakpoints - 1]; ++position) {
        const bool wanted = std::find(positions.begin(), positions.end(), position) != positions.end();
        const std::string where = label(vehicle, obstacle, mode) + ": ";
        if (wanted) {
            out.push_back(forces_system(c, s, xn, crr, fset));
            out.back().on_the_models_path = on_path(position);
        }
        const so::ForcesResult f = so::forces(v, s, crr, xn, fset);
        if (wanted) {
            out.back().name = where + "FORCES at position " + std::to_string(position);
            out.back().model_x = f.solver.x;
            out.back().model_calls = f.solver.calls;
            out.push_back(moveb_system(c, s, mset));
            out.back().on_the_models_path = on_path(position);
        }
        xn = f.xn;
        const so::MovebResult m = so::moveb(v, g, s, 0.0, o, mset);
        if (wanted) {
            ObstacleSystem& sys = out.back();
            sys.name = where + "MOVEB at position " + std::to_string(position);
            sys.model_x_known = m.passes == 1;
            sys.model_x = sys.x0;
            sys.model_x[0] = s.x_cg[0];
            sys.model_x[1] = s.z_cg[0];
            sys.model_x[2] = s.pitch[0];
            for (int i = 0, slot = 3; i < 2; ++i)
                if (v.bogie[i]) sys.model_x[slot++] = s.beam[i];
            sys.model_calls = m.calls;
        }
        if (!(m.ssq <= o.moveb_abort_ssq)) break;
    }
    return out;
}

}  // namespace golden
