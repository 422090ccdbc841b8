// MOVEB and ELEVAT [L3568-4240].
#include <cmath>

#include "models/obstacle/atn2.hpp"
#include "models/obstacle/moveb.hpp"
#include "models/obstacle/detail/sincos_memo.hpp"

namespace sweep::models::obstacle {
namespace {

inline constexpr double spridler_interference_in = 0.1;  // MOVEB: E < -0.1 -> substitute the spridler

struct Elevat {
    const Vehicle& v;
    const Geometry& g;
    const Options& options;
    // per support: direction CG -> support point, beam direction, limit wheel -> pivot (memo
    // across the probes and positions)
    MovebMemo& memo;
    double step = 0.0;
    double x_prev = 0.0, z_prev = 0.0;  // PXPCG, PZPCG
    std::array<Polar, 2> support{};     // (RBC1, THETB1), (RBC2, THETB2)
    std::array<BogieState, 2> nw{};
    int neql = 3;
    bool euclidean_step = false;
    mutable State scratch{};  // positions of a trial point, thrown away

    bool refined = false;  // sampling "refined": start from the last advance (MovebMemo)
    bool free_bogie(int i) const { return v.bogie[i] && nw[i] == BogieState::both; }
    int states() const { return (neql * 8 + int(nw[0])) * 8 + int(nw[1]); }
    const HubProfile& single_hub(int i) const {  // U17: the substituted spridler rides profile K=1/2
        return (nw[i] == BogieState::spridler && !options.spridler_on_support_profile) ? g.hub[front_spridler + i]
                                                                                       : g.hub[i];
    }

    // ELEVAT: residuals; with `state`, also every prime-mover position.
    void operator()(const SmallVector& xl, SmallVector& elev, State* state) const {
        State& s = state ? *state : scratch;
        const double dx = xl[0] - x_prev, dz = xl[1] - z_prev;
        // D5/E10: the listing's forward root with ABS (legacy); the TEXT's |CG - CG_prev| = STEP (tight)
        elev[0] = euclidean_step ? std::hypot(dx, dz) - step : dx - std::sqrt(std::fabs(step * step - dz * dz));
        const double thet = xl[2];
        int beam_slot = 3;
        for (int i = 0; i < 2; ++i) {
            const auto to_support = memo.support_direction[i](support[i].angle + thet);
            double xb = xl[0] + support[i].r * to_support.cos;
            double zb = xl[1] + support[i].r * to_support.sin;
            const double half = 0.5 * v.bogie_width_in[i];
            // support 1 fills ELEV(2) [and (3)], support 2 the last one or two equations
            const int first_eq = i == 0 ? 1 : (free_bogie(1) ? neql - 2 : neql - 1);
            if (free_bogie(i)) {
                const double beta = xl[beam_slot++];
                const auto beam = memo.beam_direction[i](beta + thet);
                const double ux = beam.cos, uz = beam.sin;
                s.x_wheel[i][0] = xb + half * ux; s.z_wheel[i][0] = zb + half * uz;
                s.x_wheel[i][1] = xb - half * ux; s.z_wheel[i][1] = zb - half * uz;
                for (int j = 0; j < 2; ++j) {
                    const Elevation e = wheel3(g.hub[i], s.x_wheel[i][j], s.z_wheel[i][j]);
                    elev[first_eq + j] = e.elevation_in;
                    s.element[i][j] = e.element;
                }
            } else if (!v.bogie[i] || nw[i] == BogieState::spridler) {
                const Elevation e = wheel3(single_hub(i), xb, zb);
                elev[first_eq] = e.elevation_in;
                s.element[i][0] = e.element;
                s.x_wheel[i][0] = xb; s.z_wheel[i][0] = zb;
            } else {  // one wheel at its limit is the support point; back to the pivot afterwards
                const int j = nw[i] == BogieState::front_only ? 0 : 1;
                const double limit = j == 0 ? v.limit_up_rad[i] : v.limit_down_rad[i];
                s.x_wheel[i][j] = xb; s.z_wheel[i][j] = zb;
                const Elevation e = wheel3(g.hub[i], xb, zb);
                elev[first_eq] = e.elevation_in;
                s.element[i][j] = e.element;
                s.beam[i] = limit;
                const double sign = j == 0 ? -1.0 : 1.0;
                const auto to_pivot = memo.limit_direction[i](limit + thet);
                xb += sign * half * to_pivot.cos;
                zb += sign * half * to_pivot.sin;
            }
            s.x_support[i] = xb;
            s.z_support[i] = zb;
        }
    }
};

// One MOVEB solve from the previous CG moved one STEP along the grade; sets the state there.
void solve_pass(Elevat& el, const Geometry& g, State& s, SmallVector& xl, double pitch_prev, double slope,
                const EqsolSettings& settings, MovebResult& out) {
    const int n = el.neql;
    SmallVector x0 = xl.head(n);
    const auto travel = el.memo.travel(slope);
    x0[0] = el.x_prev + g.step_in * travel.cos;  // OCR-FIX: "+" (motion is to +x)
    x0[1] = el.z_prev + g.step_in * travel.sin;
    x0[2] = pitch_prev;  // XL(4..) keep the last solved bogie angles
    auto residual = [&](const SmallVector& x, SmallVector& f) { el(x, f, nullptr); };
    EqsolResult r;
    if (el.refined && el.memo.advance_states == el.states()) {  // the same equations as last time
        SmallVector secant = x0;  // the last advance once more: exact on a line, O(STEP^2) on an arc
        secant[0] = el.x_prev + el.memo.advance[0];
        secant[1] = el.z_prev + el.memo.advance[1];
        secant[2] = pitch_prev + el.memo.advance[2];
        r = eqsol(residual, secant, settings);
        out.calls += r.calls;
    }
    if (!(r.ssq <= settings.acc)) {  // (past a corner the secant start can miss: the listing's start)
        r = eqsol(residual, x0, settings);
        out.calls += r.calls;
    }
    SmallVector elev(n);
    el(r.x, elev, &s);  // re-evaluate at the returned point: sets all positions
    out.ssq = elev.squaredNorm();
    xl.head(n) = r.x;
    s.x_cg[0] = r.x[0]; s.z_cg[0] = r.x[1]; s.pitch[0] = r.x[2];
    int slot = 3;
    for (int i = 0; i < 2; ++i)
        if (el.free_bogie(i)) s.beam[i] = r.x[slot++];
}

// The bogie-limit state machine (one pass per bogie per solve); true: solve again.
bool bogie_limits(Elevat& el, const Vehicle& v, State& s, SmallVector& xl) {
    bool again = false;
    for (int i = 0; i < 2; ++i) {
        if (!el.free_bogie(i)) continue;
        if (s.beam[i] >= v.limit_up_rad[i]) el.nw[i] = BogieState::front_only;
        if (s.beam[i] <= v.limit_down_rad[i]) el.nw[i] = BogieState::rear_only;
        if (el.nw[i] == BogieState::both) continue;
        const int j = el.nw[i] == BogieState::front_only ? 0 : 1;
        el.support[i] = v.to_limit_wheel[i][j];
        s.beam[i] = j == 0 ? v.limit_up_rad[i] : v.limit_down_rad[i];
        if (i == 0 && el.neql == 5) xl[3] = xl[4];
        el.neql -= 1;
        again = true;
    }
    return again;
}

// Tracked: a spridler below its hub profile replaces its support; true: solve again.
bool substitute_spridlers(Elevat& el, const Vehicle& v, const Geometry& g, const State& s, SmallVector& xl) {
    bool again = false;
    for (int i = 0; i < 2; ++i) {
        if (el.nw[i] == BogieState::spridler) continue;  // already substituted (listing would loop)
        const int k = front_spridler + i;
        const auto to_spridler = el.memo.spridler_direction[i](v.to_support[k].angle + s.pitch[0]);
        const double xs = s.x_cg[0] + v.to_support[k].r * to_spridler.cos;
        const double zs = s.z_cg[0] + v.to_support[k].r * to_spridler.sin;
        if (wheel3(g.hub[k], xs, zs).elevation_in >= -spridler_interference_in) continue;
        el.support[i] = v.to_support[k];
        if (el.free_bogie(i)) {
            if (i == 0 && el.neql == 5) xl[3] = xl[4];
            el.neql -= 1;
        }
        el.nw[i] = BogieState::spridler;
        again = true;
    }
    return again;
}

// After the last solve: the surface angles under the loaded wheels (WHEEL1 with the IH left by
// ELEVAT), the hitch, the trailer.
void finish_position(const Elevat& el, const Vehicle& v, const Geometry& g, State& s, const Options& options) {
    for (int i = 0; i < 2; ++i) {
        const HubProfile& hub = el.single_hub(i);
        if (s.nw[i] != BogieState::rear_only)
            s.slope[i][0] = wheel1(hub, g, s.element[i][0], s.x_wheel[i][0], s.z_wheel[i][0], options.angle_snap);
        if (s.nw[i] != BogieState::front_only && v.bogie[i])
            s.slope[i][1] = wheel1(g.hub[i], g, s.element[i][1], s.x_wheel[i][1], s.z_wheel[i][1], options.angle_snap);
    }
    const auto to_hitch = el.memo.hitch(v.cg_to_hitch.angle + s.pitch[0]);
    s.x_hitch = s.x_cg[0] + v.cg_to_hitch.r * to_hitch.cos;
    s.z_hitch = s.z_cg[0] + v.cg_to_hitch.r * to_hitch.sin;
    if (v.unit_count == 2) place_trailer(v, g, s, options);
}

}  // namespace

MovebResult moveb(const Vehicle& v, const Geometry& g, State& s, double slope, const Options& options,
                  const EqsolSettings& settings, MovebMemo* memo) {
    MovebResult out;
    s.nw_previous = s.nw;
    MovebMemo local;
    Elevat el{v, g, options, memo ? *memo : local};
    el.step = g.step_in;
    el.euclidean_step = options.tolerance == ToleranceMode::tight || options.refined_step_in > 0.0;
    el.refined = options.refined_step_in > 0.0;
    el.x_prev = s.x_cg[0];
    el.z_prev = s.z_cg[0];
    const double pitch_prev = s.pitch[0];
    el.nw = {BogieState::both, BogieState::both};  // "upon entry assumes both wheels for all bogies"
    el.support = {v.to_support[0], v.to_support[1]};
    SmallVector xl = SmallVector::Zero(5);
    el.neql = 3;
    if (v.bogie[0]) { el.neql = 4; xl[3] = s.beam[0]; }
    if (v.bogie[1]) { el.neql += 1; xl[el.neql - 1] = s.beam[1]; }

    for (;;) {
        if (++out.passes > options.max_state_passes) { out.passes_exhausted = true; break; }
        solve_pass(el, g, s, xl, pitch_prev, slope, settings, out);
        if (bogie_limits(el, v, s, xl)) continue;
        if (v.tracked && substitute_spridlers(el, v, g, s, xl)) continue;
        break;
    }
    s.nw[0] = el.nw[0];
    s.nw[1] = el.nw[1];
    out.spridler_substituted = el.nw[0] == BogieState::spridler || el.nw[1] == BogieState::spridler;
    if (el.refined) {
        el.memo.advance = {s.x_cg[0] - el.x_prev, s.z_cg[0] - el.z_prev, s.pitch[0] - pitch_prev};
        el.memo.advance_states = out.passes == 1 && !out.passes_exhausted ? el.states() : -1;
    }
    finish_position(el, v, g, s, options);
    return out;
}

}  // namespace sweep::models::obstacle
