// The obstacle loop body of OBS78B [L2185-2520].
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "models/obstacle/clear.hpp"
#include "models/obstacle/crossing.hpp"
#include "models/obstacle/forces.hpp"
#include "models/obstacle/moveb.hpp"
#include "models/obstacle/progress.hpp"
#include "sweep/units.hpp"

namespace sweep::models::obstacle {
namespace {

EqsolSettings forces_settings(const Options& o) {
    EqsolSettings s;  // DSTEP = .001, DMAX = 100., ACC = 1., MAXFUN = 500 (U21)
    s.cauchy_first_step = true;  // NS01A: the first step bound is the Cauchy step (U15)
    if (o.tolerance == ToleranceMode::tight) {
        s.acc = 1e-8;
        s.dstep = 1e-6;
        s.cauchy_first_step = false;
        s.maxfun = 2000;
    }
    s.secant_start = o.refined_step_in > 0.0;  // sampling "refined": positions 1/32 in apart
    return s;
}

EqsolSettings moveb_settings(const Options& o, double step) {
    EqsolSettings s;
    s.dstep = 0.001;
    s.dmax = o.moveb_dmax;  // U13
    s.acc = 0.1 * step;     // U13: sum ELEV^2 <= 0.1*STEP
    s.maxfun = 500;
    s.cauchy_first_step = true;  // NS01A: the first step bound is the Cauchy step (U15)
    if (o.tolerance == ToleranceMode::tight) {
        s.acc = 1e-14;
        s.dstep = 1e-7;
        s.cauchy_first_step = false;
        s.maxfun = 2000;
    }
    return s;
}

template <class... Args>
std::string fmt(const char* format, Args... args) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, format, args...);
    return buffer;
}

void note_residual(CrossingResult::Residual& r, int position, double ssq, double x_cg) {
    ++r.positions;
    if (ssq > r.worst_ssq) {
        r.worst_ssq = ssq;
        r.worst_position = position;
        r.worst_x_cg = x_cg;
    }
}

// "no progress at x = ... in": where, by how much, and what is known to help.
std::string stall_message(const State& s, const Options& o, double step, int iloc, double exit_x, double ssqm) {
    const std::string where =
        fmt("no progress at x = %.2f in: the CG gained less than %.3g in (%.3g STEP) over positions %d-%d "
            "(front wheel x = %.2f in of %.2f in, last MOVEB SSQM = %.3g in^2)",
            s.x_cg[0], o.stall_min_gain_steps * step, o.stall_min_gain_steps, iloc - int(ProgressWatch::window) + 1,
            iloc, s.x_wheel[0][0], exit_x, ssqm);
    if (o.tolerance == ToleranceMode::tight)
        return where + "; the tight step |dCG| = STEP is met by stepping back and forth here (no sure remedy: "
                       "options.tolerance \"legacy\", the listing's forward root dx = sqrt|STEP^2 - dz^2|, rules "
                       "that out and completes some such rows)";
    return where + "; MOVEB finds no position STEP further on (no remedy known: check the CG height and the "
                   "bottom profile against the obstacle)";
}

bool finite_state(const State& s) {
    return std::isfinite(s.x_cg[0]) && std::isfinite(s.z_cg[0]) && std::isfinite(s.pitch[0]) &&
           std::isfinite(s.x_hitch) && std::isfinite(s.z_hitch);
}

// Flag 3: the listing's solver failures (D18, U14) and the port's state-pass cap, with the message.
void mark_solver_failure(CrossingResult& out, const Options& o, int iloc) {
    if (out.moveb_aborted || out.forces_failures > 0 || out.moveb_state_failures > 0) {
        out.flag = RowFlag::solver_failure;
        if (out.moveb_aborted)
            out.message = fmt("MOVEB could not place the vehicle: SSQM = %.4g in^2 > %.4g after position %.0f",
                              out.max_moveb_ssq, o.moveb_abort_ssq, double(iloc)) +
                          (out.aborted_after_spridler && o.tolerance == ToleranceMode::tight
                               ? " (after a spridler substitution: the tight step |dCG| = STEP cannot follow the "
                                 "CG jump the spridler needs; options.tolerance \"legacy\" lets the CG jump)"
                               : "");
        else if (out.forces_failures > 0)
            out.message = fmt("EQSOL CANNOT SOLVE FORCE & MOMENT EQS. at %.0f positions (max sum f^2 = %.4g lb^2)",
                              double(out.forces_failures), out.max_forces_ssq);
        else
            out.message = fmt("MOVEB bogie/spridler states did not settle within %.0f re-solves at %.0f positions",
                              double(o.max_state_passes), double(out.moveb_state_failures));
    }
}

// U20: |SLOPE| + |180 - OBAA| must stay strictly below vertical; else the row is the
// listing's message, with no physics run.
bool beyond_vertical(const Obstacle& obstacle, double slope, double grade_percent, CrossingResult& out) {
    const double face = std::fabs(180.0 - obstacle.approach_angle_deg) * units::deg_to_rad;
    if (std::fabs(slope) + face < 0.5 * units::pi) return false;
    out.flag = RowFlag::beyond_vertical;
    out.clrmin_in = out.foomax_lb = out.foo_lb = std::nan("");
    out.message = fmt("OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL: approach angle %.3f deg, grade %.3f %%",
                      obstacle.approach_angle_deg, grade_percent);
    return true;
}

// D2, D3: FORCES' first unknowns, the rolling resistance and the loads with the payload shared out.
ForceUnknowns first_unknowns(const Vehicle& v, const std::array<double, support_slots>& crr) {
    ForceUnknowns xn{};
    xn[0] = crr[0];  // RTOW(1): overwritten by FORCES (D2)
    for (int i = 0; i < v.support_count; ++i)  // D3
        xn[i + 1] = v.load_lb[i] + (v.payload1_lb + v.payload2_lb) / v.support_count;
    xn[4] = 0.0;
    xn[5] = v.tongue_weight_lb;
    return xn;
}

// The movement loop [L2389-2520]: one position after another, CLEAR, FORCES and MOVEB, with the
// CLRMIN/FOOMAX/FOO bookkeeping in the listing's order.
struct MovementLoop {
    const Vehicle& v;
    const Geometry& g;
    const Options& o;
    CrossingResult& out;
    State s;
    std::array<double, support_slots> crr{};
    ForceUnknowns xn{};
    EqsolSettings fset, mset;
    double exit_x = 0.0;  // U18: HX(1,10)
    double foo_sum = 0.0;
    int iloc = 0;
    ProgressWatch progress;
    ClearMemo clear_memo;  // the directions and solves of the last position (same bits: same results)
    ForcesMemo forces_memo;
    MovebMemo moveb_memo;

    // The time budget and the position cap, checked before each position; true: stop, failed.
    bool out_of_limits(const std::function<bool()>& expired) {
        if (expired && expired()) {
            out.failure = CrossingResult::Failure::timeout;
            out.message = fmt("time budget exhausted at position %.0f (front wheel x = %.2f in of %.2f in)", double(iloc),
                              s.x_wheel[0][0], exit_x);
            return true;
        }
        if (iloc >= o.max_positions) {
            out.failure = CrossingResult::Failure::too_many_positions;
            out.message = fmt("more than %.0f positions (STEP = %.4f in, front wheel x = %.2f in)", double(o.max_positions),
                              g.step_in, s.x_wheel[0][0]);
            return true;
        }
        return false;
    }

    Clearance clearance() {
        const Clearance c = clear(v, g, s, &clear_memo);
        if (c.clearance_in < out.clrmin_in) {
            out.clrmin_in = c.clearance_in;
            out.clrmin_where = c.where;
            out.clrmin_position = iloc;
        }
        return c;
    }

    void record_history(const ForcesResult& f, double clearance_in, double fsum) {
        auto& h = *out.history;
        h.x_cg_in.push_back(s.x_cg[0]);
        h.z_cg_in.push_back(s.z_cg[0]);
        h.pitch_rad.push_back(s.pitch[0]);
        h.clearance_in.push_back(clearance_in);
        h.fsum_lb.push_back(fsum);
        h.traction_coefficient.push_back(f.xn[0]);
        for (int i = 0; i < 3; ++i)
            h.support_normal_force_lb[i].push_back(
                i < v.support_count ? f.wheels.normal[i][0] + (v.bogie[i] ? f.wheels.normal[i][1] : 0.0) : 0.0);
    }

    // FORCES at this position, FOOMAX and FOO; false: a non-finite force or clearance (failed).
    bool forces_at(const Clearance& c) {
        const ForcesResult f = forces(v, s, crr, xn, fset, &forces_memo);
        xn = f.xn;
        out.last_forces_ssq = f.ssq;
        out.max_forces_ssq = std::max(out.max_forces_ssq, f.ssq);
        if (!(f.ssq <= o.forces_fail_ssq)) ++out.forces_failures;
        else if (f.ssq > fset.acc) note_residual(out.forces_residual, iloc, f.ssq, s.x_cg[0]);
        double fsum = f.wheels.fsum_lb;
        if (!std::isfinite(fsum) || !std::isfinite(c.clearance_in)) {
            out.failure = CrossingResult::Failure::diverged;
            out.message = fmt("non-finite clearance or tractive force at position %.0f (FSUM = %g, clearance = %g)",
                              double(iloc), fsum, c.clearance_in);
            return false;
        }
        if (fsum > out.foomax_lb) {
            out.foomax_lb = fsum;
            out.foomax_position = iloc;
        }
        if (out.history) record_history(f, c.clearance_in, fsum);
        if (fsum < 0.0) fsum *= o.raf;  // U1
        foo_sum += fsum;
        return true;
    }

    enum class Next { position, last, failed };

    // MOVEB to the next position, with the abort (U14), residual and stall checks.
    Next advance(double slope) {
        const MovebResult m = moveb(v, g, s, slope, o, mset, &moveb_memo);
        out.max_moveb_ssq = std::max(out.max_moveb_ssq, m.ssq);
        if (!finite_state(s)) {
            out.failure = CrossingResult::Failure::diverged;
            out.message = fmt("MOVEB produced a non-finite position after position %.0f (SSQM = %g)", double(iloc), m.ssq);
            return Next::failed;
        }
        if (m.passes_exhausted) ++out.moveb_state_failures;  // bogie/spridler states did not settle
        if (!(m.ssq <= o.moveb_abort_ssq)) {  // U14: the listing abandons the obstacle (no row)
            out.moveb_aborted = true;
            out.aborted_after_spridler = m.spridler_substituted;
            return Next::last;
        }
        if (m.ssq > mset.acc) note_residual(out.moveb_residual, iloc, m.ssq, s.x_cg[0]);
        if (progress.stalled_after(s.x_cg[0], s.z_cg[0], o.stall_min_gain_steps * g.step_in)) {
            out.failure = CrossingResult::Failure::stalled;
            out.positions = iloc;
            out.message = stall_message(s, o, g.step_in, iloc, exit_x, m.ssq);
            return Next::failed;
        }
        return Next::position;
    }
};

}  // namespace

CrossingResult cross(const Vehicle& v, const Terrain& terrain, const Obstacle& obstacle_in, double grade_percent,
                     const Options& o, bool want_history, const std::function<bool()>& expired) {
    CrossingResult out;
    const double slope = std::atan(grade_percent / 100.0);
    if (beyond_vertical(obstacle_in, slope, grade_percent, out)) return out;
    Obstacle ob = obstacle_in;
    if (180.0 - ob.approach_angle_deg < 0.0) ob.height_in = -std::fabs(ob.height_in);  // ditch: negative
    Geometry g = obgeom(v, ob, slope, {o.ditch_bottom_check, o.angle_snap});
    if (o.refined_step_in > 0.0) g.step_in = std::min(g.step_in, o.refined_step_in);  // sampling "refined"
    if (g.flat) out.flag = RowFlag::flat;
    out.step_in = g.step_in;

    MovementLoop loop{v, g, o, out, initial_position(v, g, o)};
    for (int i = 0; i < 3; ++i) loop.crr[i] = terrain.rolling_resistance[i];
    loop.xn = first_unknowns(v, loop.crr);
    out.clrmin_in = o.clrmin_start_in;
    out.foomax_lb = 0.0;
    if (want_history) out.history.emplace();
    loop.fset = forces_settings(o);
    loop.mset = moveb_settings(o, g.step_in);
    loop.exit_x = g.hub[front].hx[breakpoints - 1];
    out.moveb_residual.acc = loop.mset.acc;
    out.forces_residual.acc = loop.fset.acc;
    do {
        if (loop.out_of_limits(expired)) return out;
        ++loop.iloc;
        const Clearance c = loop.clearance();
        if (!loop.forces_at(c)) return out;
        const MovementLoop::Next next = loop.advance(slope);
        if (next == MovementLoop::Next::failed) return out;
        if (next == MovementLoop::Next::last) break;
    } while (loop.s.x_wheel[0][0] <= loop.exit_x);

    out.positions = loop.iloc;
    out.foo_lb = loop.foo_sum / loop.iloc;
    mark_solver_failure(out, o, loop.iloc);
    return out;
}

}  // namespace sweep::models::obstacle
