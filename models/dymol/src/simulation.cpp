#include "models/dymol/simulation.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "sweep/units.hpp"

namespace sweep::models::dymol {

const WheelSide& Params::side(Wheel w) const {
    switch (w) {
    case front_right: return vehicle.front.right;
    case front_left: return vehicle.front.left;
    case rear_right: return vehicle.rear.right;
    case rear_left: return vehicle.rear.left;
    }
    return vehicle.front.right;
}

Derived derive(const Params& p) {
    const double g = sweep::units::g_in_per_s2;
    const Vehicle& v = p.vehicle;
    Derived d;
    // LOCATE THE CENTER OF GRAVITY OF THE VEHICLE BODY
    const double axle_weight_1 = v.front.left.static_load_lb + v.front.right.static_load_lb;  // AXWT1
    const double axle_weight_2 = v.rear.left.static_load_lb + v.rear.right.static_load_lb;    // AXWT2
    const double body_weight_1 = axle_weight_1 - v.front.assembly_weight_lb;                  // BODWT1
    const double body_weight_2 = axle_weight_2 - v.rear.assembly_weight_lb;                   // BODWT2
    const double body_weight = body_weight_1 + body_weight_2;                                 // BODTOT
    const double x12 = v.wheelbase_in;                                                        // X12
    d.cg_to_rear_in = body_weight_1 * x12 / body_weight;                                      // X2
    d.cg_to_front_in = x12 - d.cg_to_rear_in;                                                 // X3
    // CALCULATE THE BODY MASSES AND MASS MOMENT OF INERTIA
    d.body_mass = body_weight / g;
    d.wheel_mass[front_right] = 0.5 * v.front.assembly_weight_lb / g;
    d.wheel_mass[front_left] = d.wheel_mass[front_right];
    d.wheel_mass[rear_right] = 0.5 * v.rear.assembly_weight_lb / g;
    d.wheel_mass[rear_left] = d.wheel_mass[rear_right];
    const double w1 = v.front.track_width_in, w2 = v.rear.track_width_in;
    d.roll_inertia = (d.body_mass * (w1 * w1 + w2 * w2) / 24.0) * v.roll_inertia_factor;
    d.pitch_inertia = (d.body_mass * x12 * x12 / 12.0) * v.pitch_inertia_factor;
    for (std::size_t w = 0; w < wheel_count; ++w) d.soil_mass[w] = p.pavement[w].vibrating_weight_lb / g;
    return d;
}

long long step_count(const Params& p, std::size_t points) {
    const double v = p.speed_mph * sweep::units::mph_to_in_per_s;  // V (in/s)
    const double h = p.profile.spacing_in / v;                     // H = DSPACE*KSTEP/V, KSTEP = 1
    const auto itime = static_cast<long long>(p.time_limit_s / h); // ITIME = TLIM/H
    const long long istop = itime - 1;                             // DO 190 I2=1,ISTOP
    // NATPRO sets IEND when it needs the record after the last one: the step whose look-ahead
    // point would be the last point is not computed.
    const long long profile_limit = static_cast<long long>(points) - 2;
    return std::max(0LL, std::min(istop, profile_limit));
}

namespace {

struct Corner {  // D1R..D2L and DD1R..DD2L: body displacement and velocity over each wheel
    std::array<double, wheel_count> d{};
    std::array<double, wheel_count> dd{};
};

Corner body_corners(const State& s, double half_w1, double half_w2, double x3, double x2) {
    const auto& x = s.x;
    const auto& v = s.v;
    Corner c;
    c.d[front_right] = x[body_bounce] - half_w1 * x[body_roll] - x3 * x[body_pitch];
    c.d[front_left] = x[body_bounce] + half_w1 * x[body_roll] - x3 * x[body_pitch];
    c.d[rear_right] = x[body_bounce] - half_w2 * x[body_roll] + x2 * x[body_pitch];
    c.d[rear_left] = x[body_bounce] + half_w2 * x[body_roll] + x2 * x[body_pitch];
    c.dd[front_right] = v[body_bounce] - half_w1 * v[body_roll] - x3 * v[body_pitch];
    c.dd[front_left] = v[body_bounce] + half_w1 * v[body_roll] - x3 * v[body_pitch];
    c.dd[rear_right] = v[body_bounce] - half_w2 * v[body_roll] + x2 * v[body_pitch];
    c.dd[rear_left] = v[body_bounce] + half_w2 * v[body_roll] + x2 * v[body_pitch];
    return c;
}

std::string fmt(double v) {
    std::ostringstream out;
    out.precision(6);
    out << v;
    return out.str();
}

// The time step is spacing / speed (DRIVER): a slow run takes long steps, and the report's Newmark
// scheme (beta = 1/6, the linear-acceleration method) converges and stays stable only for steps
// well below the shortest natural period (stable for h < 0.55 T_min). Halving the spacing halves h.
std::string smaller_step_remedy(const Params& p) {
    return "; use a smaller profile.spacing_in (e.g. " + fmt(0.5 * p.profile.spacing_in) +
           " in: the time step is spacing / speed, and the Newmark method with beta = 1/6 needs steps well below the "
           "shortest natural period)";
}

// The step's constants (DRIVER): H and its multiples, the Newmark beta, per-wheel coefficients.
struct Coefficients {
    Derived d;
    double speed = 0.0;  // V
    double h = 0.0;      // H
    double ht2 = 0.0, h02 = 0.0, he2 = 0.0, hh02 = 0.0;
    double beta = 1.0 / 6.0;
    std::array<double, wheel_count> sk{}, cs{}, tk{}, ct{}, pk{}, cp{}, stat{};
    double half_w1 = 0.0, half_w2 = 0.0, x3 = 0.0, x2 = 0.0;
    double blowup_force_lb = 0.0;
};

Coefficients coefficients(const Params& p) {
    Coefficients k;
    k.d = derive(p);
    k.speed = p.speed_mph * sweep::units::mph_to_in_per_s;
    k.h = p.profile.spacing_in / k.speed;
    const double h = k.h;
    k.ht2 = 2.0 * h;
    k.h02 = 0.5 * h;
    k.he2 = h * h;
    k.hh02 = 0.5 * h * h;
    for (std::size_t w = 0; w < wheel_count; ++w) {
        const WheelSide& side = p.side(static_cast<Wheel>(w));
        k.sk[w] = side.suspension_stiffness_lb_per_in;
        k.cs[w] = side.suspension_damping_lb_s_per_in;
        k.tk[w] = side.tire_stiffness_lb_per_in;
        k.ct[w] = side.tire_damping_lb_s_per_in;
        k.stat[w] = side.static_load_lb;
        k.pk[w] = p.pavement[w].stiffness_lb_per_in;
        k.cp[w] = p.pavement[w].damping_lb_s_per_in;
    }
    k.half_w1 = p.vehicle.front.track_width_in / 2.0;
    k.half_w2 = p.vehicle.rear.track_width_in / 2.0;
    k.x3 = k.d.cg_to_front_in;
    k.x2 = k.d.cg_to_rear_in;
    const double total_weight = k.stat[0] + k.stat[1] + k.stat[2] + k.stat[3];
    // A tire force this far beyond anything physical means the state has blown up.
    k.blowup_force_lb = 1000.0 * total_weight;
    return k;
}

// NATPRO's excitation buffers: current VR(L,1) and look-ahead VR(L,2) per axle and side, and
// NDP(L), the profile point axle L reads next. The rear axle trails by the wheelbase.
struct Excitation {
    static constexpr double xri = 0.0, xli = 0.0;  // initial excitations ID(4)/10000, ID(5)/10000 (0 here)
    std::array<long long, 2> ndp;
    std::array<std::array<double, 2>, 2> current{{{xri, xli}, {xri, xli}}};  // [axle][0 right, 1 left]
    std::array<std::array<double, 2>, 2> ahead{{{xri, xli}, {xri, xli}}};
    std::array<double, wheel_count> previous{xri, xli, xri, xli};  // PV1R..PV2L

    explicit Excitation(const Params& p) : ndp{1, static_cast<long long>(1.0 - p.vehicle.wheelbase_in / p.profile.spacing_in)} {}

    // NATPRO
    void advance(const WheelPaths& path) {
        for (std::size_t axle = 0; axle < 2; ++axle) {
            const long long idel = ++ndp[axle];
            if (idel <= 0) {
                current[axle] = {xri, xli};
                ahead[axle] = {xri, xli};
            } else {
                current[axle] = ahead[axle];
                const auto k = static_cast<std::size_t>(std::min<long long>(idel, static_cast<long long>(path.size()))) - 1;
                ahead[axle] = {path.right_in[k], path.left_in[k]};
            }
        }
    }
    double now(std::size_t w) const { return current[w / 2][w % 2]; }
    void remember() {  // label 180
        for (std::size_t w = 0; w < wheel_count; ++w) previous[w] = now(w);
    }
};

// The solver's state across steps, and what the last pass of a step left.
struct NewmarkState {
    State s;
    std::array<double, dof_count> a_est{};  // ADD...: the estimates the correction is taken from
    std::array<double, wheel_count> tire_force{}, soil_force{};  // DYF, DYPV
    std::array<bool, wheel_count> lifted{};
    Corner c;
    long long passes = 0;
    bool converged = false;
    double largest_change = 0.0;
};

// The forces on the pavement and the tires, and the accelerations from the equations of motion.
void accelerations(NewmarkState& q, const Coefficients& k, const Excitation& e) {
    State& s = q.s;
    const Corner& c = q.c;
    const Derived& d = k.d;
    const auto& sk = k.sk;
    const auto& cs = k.cs;
    const double half_w1 = k.half_w1, half_w2 = k.half_w2, x3 = k.x3, x2 = k.x2;
    for (std::size_t w = 0; w < wheel_count; ++w) {
        const std::size_t axle = w / 2, sd = w % 2;
        const double px = s.x[soil_1r + w], dpx = s.v[soil_1r + w];
        // DYNAMIC FORCE ON THE PAVEMENT: central difference of the excitation
        q.soil_force[w] = k.cp[w] * ((e.ahead[axle][sd] - e.previous[w]) / k.ht2 - dpx) + k.pk[w] * (e.current[axle][sd] - px);
        // DYNAMIC FORCES ON THE TIRE
        q.tire_force[w] = k.ct[w] * (dpx - s.v[wheel_1r + w]) + k.tk[w] * (px - s.x[wheel_1r + w]);
        q.lifted[w] = q.tire_force[w] + k.stat[w] < 0.0;
        if (q.lifted[w]) q.tire_force[w] = -k.stat[w];  // no tension on the pavement
    }
    std::array<double, wheel_count> spring{}, damper{};
    for (std::size_t w = 0; w < wheel_count; ++w) {
        spring[w] = sk[w] * (c.d[w] - s.x[wheel_1r + w]);
        damper[w] = cs[w] * (c.dd[w] - s.v[wheel_1r + w]);
    }
    // ACCELERATION ESTIMATES FROM DIFFERENTIAL EQUATIONS OF MOTION
    for (std::size_t w = 0; w < wheel_count; ++w) {
        s.a[wheel_1r + w] = (spring[w] + damper[w] + q.tire_force[w]) / d.wheel_mass[w];
    }
    s.a[body_roll] = (half_w1 * sk[0] * (c.d[0] - s.x[wheel_1r + 0]) - half_w1 * sk[1] * (c.d[1] - s.x[wheel_1r + 1]) +
                      half_w2 * sk[2] * (c.d[2] - s.x[wheel_1r + 2]) - half_w2 * sk[3] * (c.d[3] - s.x[wheel_1r + 3]) +
                      half_w1 * cs[0] * (c.dd[0] - s.v[wheel_1r + 0]) - half_w1 * cs[1] * (c.dd[1] - s.v[wheel_1r + 1]) +
                      half_w2 * cs[2] * (c.dd[2] - s.v[wheel_1r + 2]) - half_w2 * cs[3] * (c.dd[3] - s.v[wheel_1r + 3])) /
                     d.roll_inertia;
    s.a[body_pitch] = (x3 * spring[0] + x3 * spring[1] - x2 * spring[2] - x2 * spring[3] + x3 * damper[0] +
                       x3 * damper[1] - x2 * damper[2] - x2 * damper[3]) /
                      d.pitch_inertia;
    s.a[body_bounce] = (-spring[0] - spring[1] - spring[2] - spring[3] - damper[0] - damper[1] - damper[2] -
                        damper[3]) /
                       d.body_mass;
    // ACCELERATION OF SOIL MASSES
    for (std::size_t w = 0; w < wheel_count; ++w) {
        s.a[soil_1r + w] = (q.soil_force[w] - q.tire_force[w]) / d.soil_mass[w];
    }
}

// One step: the predictor, then Newmark passes until every acceleration converged or the cap.
void newmark_step(NewmarkState& q, const Coefficients& k, const Excitation& e, const Params& p) {
    State& s = q.s;
    // Predictor
    for (std::size_t i = 0; i < dof_count; ++i) {
        s.x[i] += k.h * s.v[i] + k.hh02 * s.a[i];
        s.v[i] += k.h * s.a[i];
    }
    q.passes = 0;
    q.converged = false;
    bool forced = false;
    q.largest_change = 0.0;
    while (true) {
        q.c = body_corners(s, k.half_w1, k.half_w2, k.x3, k.x2);
        if (q.passes == p.solver.max_passes - 1) forced = true;  // IF(ICOUNT.EQ.30) KONVER=1
        ++q.passes;
        accelerations(q, k, e);
        // CHECK FOR CONVERGENCE (absolute, every acceleration)
        q.converged = true;
        q.largest_change = 0.0;
        for (std::size_t i = 0; i < dof_count; ++i) {
            const double change = std::abs(q.a_est[i] - s.a[i]);
            if (!(change <= p.solver.tolerance)) q.converged = false;
            if (!(change <= q.largest_change)) q.largest_change = change;
        }
        // REVISE ESTIMATES (also on the converging pass)
        for (std::size_t i = 0; i < dof_count; ++i) {
            const double delta = s.a[i] - q.a_est[i];
            s.v[i] += k.h02 * delta;
            s.x[i] += k.beta * k.he2 * delta;
            q.a_est[i] = s.a[i];
        }
        if (q.converged || forced) break;
    }
}

// After a step: false (outcome and message set) when the state blew up or too many steps hit the
// pass cap.
bool step_ok(SimulationResult& r, const NewmarkState& q, const Coefficients& k, const Params& p, long long i2) {
    const State& s = q.s;
    const double h = k.h;
    bool finite = true;
    for (std::size_t i = 0; i < dof_count; ++i) finite = finite && std::isfinite(s.x[i]) && std::isfinite(s.v[i]) && std::isfinite(s.a[i]);
    double worst_force = 0.0;
    for (double f : q.tire_force) worst_force = std::max(worst_force, std::abs(f));
    if (!finite || !(worst_force <= k.blowup_force_lb)) {
        r.outcome = Outcome::diverged;
        r.message = "state blew up at step " + std::to_string(i2) + " (t = " + fmt(static_cast<double>(i2) * h) +
                    " s): " + (finite ? "tire force " + fmt(worst_force) + " lb exceeds 1000 x the vehicle weight" :
                                        std::string("non-finite displacement, velocity or acceleration")) +
                    "; time step " + fmt(h) + " s, spacing " + fmt(p.profile.spacing_in) + " in" + smaller_step_remedy(p);
        return false;
    }
    if (!q.converged) {
        ++r.unconverged_steps;
        if (r.unconverged_steps > p.solver.max_unconverged_steps) {
            r.outcome = Outcome::not_converged;
            r.message = "Newmark iteration not converged at step " + std::to_string(i2) + " (t = " +
                        fmt(static_cast<double>(i2) * h) + " s): largest acceleration change " + fmt(q.largest_change) +
                        " > CLOTOL " + fmt(p.solver.tolerance) + " after " + std::to_string(q.passes) + " passes; " +
                        std::to_string(r.unconverged_steps) + " steps hit the pass cap (allowed " +
                        std::to_string(p.solver.max_unconverged_steps) + "); time step " + fmt(h) + " s, spacing " +
                        fmt(p.profile.spacing_in) + " in" + smaller_step_remedy(p);
            return false;
        }
    }
    return true;
}

// The Maysmeter sum XMAYSA and its last reading XMAYSM.
struct Maysmeter {
    double sum = 0.0;
    double previous = 0.0;
};

// An output step (every IFREQ-th): the Maysmeter, each wheel's peak and minimum, the series.
void record_output(SimulationResult& r, const NewmarkState& q, const Coefficients& k, const Excitation& e, long long i2, Maysmeter& mays_meter,
                   bool want_series) {
    const State& s = q.s;
    const Corner& c = q.c;
    ++r.output_steps;
    const double time = static_cast<double>(i2) * k.h;  // TIME=I2*H
    // MAYS METER SIMULATOR: rear axle relative to the body above it (D2 from the last pass)
    const double mays = 0.5 * (s.x[wheel_1r + rear_right] + s.x[wheel_1r + rear_left] - c.d[rear_right] - c.d[rear_left]);
    mays_meter.sum += std::abs(mays - mays_meter.previous);
    mays_meter.previous = mays;
    for (std::size_t w = 0; w < wheel_count; ++w) {
        const double load = q.tire_force[w] + k.stat[w];  // TDF = DYF + AXWT
        WheelStats& ws = r.wheels[w];
        if (load > ws.peak_lb) {
            ws.peak_lb = load;
            ws.peak_time_s = time;
        }
        ws.min_lb = std::min(ws.min_lb, load);
    }
    if (want_series) {
        r.series.time_s.push_back(time);
        r.series.distance_in.push_back(time * k.speed);
        r.series.maysmeter_in.push_back(mays_meter.sum);
        for (std::size_t w = 0; w < wheel_count; ++w) {
            r.series.excitation_in[w].push_back(e.now(w));
            r.series.load_lb[w].push_back(q.tire_force[w] + k.stat[w]);
        }
    }
}

void reserve_series(SimulationResult& r, long long steps, long long output_every_steps) {
    const auto n = static_cast<std::size_t>(steps / output_every_steps + 1);
    r.series.time_s.reserve(n);
    r.series.distance_in.reserve(n);
    r.series.maysmeter_in.reserve(n);
    for (std::size_t w = 0; w < wheel_count; ++w) {
        r.series.excitation_in[w].reserve(n);
        r.series.load_lb[w].reserve(n);
    }
}

}  // namespace

SimulationResult simulate(const Params& p, const WheelPaths& path, const RunContext& context,
                          const SimulationOptions& options) {
    SimulationResult r;
    const Coefficients k = coefficients(p);
    r.time_step_s = k.h;
    const long long steps = step_count(p, path.size());
    Excitation e(p);
    NewmarkState q;
    q.s = options.initial.value_or(State{});
    q.a_est = q.s.a;
    for (auto& w : r.wheels) {
        w.peak_lb = -std::numeric_limits<double>::infinity();
        w.min_lb = std::numeric_limits<double>::infinity();
    }
    if (options.want_series) reserve_series(r, steps, p.output_every_steps);
    Maysmeter mays_meter;
    long long m = 0, pass_total = 0;

    for (long long i2 = 1; i2 <= steps; ++i2) {
        if ((i2 & 255) == 0 && context.expired()) {
            r.outcome = Outcome::timeout;
            r.message = "time budget exceeded at step " + std::to_string(i2) + " of " + std::to_string(steps);
            return r;
        }
        e.advance(path);
        ++m;
        newmark_step(q, k, e, p);
        r.steps = i2;
        pass_total += q.passes;
        r.max_passes = std::max(r.max_passes, q.passes);
        for (std::size_t w = 0; w < wheel_count; ++w) {
            if (q.lifted[w]) ++r.wheels[w].liftoff_steps;
        }
        if (!step_ok(r, q, k, p, i2)) return r;
        if (options.record_bounce) r.body_bounce_in.push_back(q.s.x[body_bounce]);
        if (m == p.output_every_steps) {
            m = 0;
            record_output(r, q, k, e, i2, mays_meter, options.want_series);
        }
        e.remember();
    }
    r.maysmeter_in = mays_meter.sum;
    r.mean_passes = r.steps > 0 ? static_cast<double>(pass_total) / static_cast<double>(r.steps) : 0.0;
    if (r.output_steps == 0) {
        for (std::size_t w = 0; w < wheel_count; ++w) {
            r.wheels[w].peak_lb = r.wheels[w].min_lb = k.stat[w];
        }
    }
    return r;
}

}  // namespace sweep::models::dymol
