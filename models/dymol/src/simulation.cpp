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

}  // namespace

SimulationResult simulate(const Params& p, const WheelPaths& path, const RunContext& context,
                          const SimulationOptions& options) {
    SimulationResult r;
    const Derived d = derive(p);
    const double speed = p.speed_mph * sweep::units::mph_to_in_per_s;  // V
    const double h = p.profile.spacing_in / speed;                     // H
    const double ht2 = 2.0 * h, h02 = 0.5 * h, he2 = h * h, hh02 = 0.5 * h * h;
    const double beta = 1.0 / 6.0;
    r.time_step_s = h;
    const long long steps = step_count(p, path.size());

    std::array<double, wheel_count> sk{}, cs{}, tk{}, ct{}, pk{}, cp{}, stat{};
    for (std::size_t w = 0; w < wheel_count; ++w) {
        const WheelSide& side = p.side(static_cast<Wheel>(w));
        sk[w] = side.suspension_stiffness_lb_per_in;
        cs[w] = side.suspension_damping_lb_s_per_in;
        tk[w] = side.tire_stiffness_lb_per_in;
        ct[w] = side.tire_damping_lb_s_per_in;
        stat[w] = side.static_load_lb;
        pk[w] = p.pavement[w].stiffness_lb_per_in;
        cp[w] = p.pavement[w].damping_lb_s_per_in;
    }
    const double half_w1 = p.vehicle.front.track_width_in / 2.0;
    const double half_w2 = p.vehicle.rear.track_width_in / 2.0;
    const double x3 = d.cg_to_front_in, x2 = d.cg_to_rear_in;
    const double total_weight = stat[0] + stat[1] + stat[2] + stat[3];
    // A tire force this far beyond anything physical means the state has blown up.
    const double blowup_force_lb = 1000.0 * total_weight;

    // NATPRO's excitation buffers: current VR(L,1) and look-ahead VR(L,2) per axle and side, and
    // NDP(L), the profile point axle L reads next. The rear axle trails by the wheelbase.
    const double xri = 0.0, xli = 0.0;  // initial excitations ID(4)/10000, ID(5)/10000 (0 here)
    std::array<long long, 2> ndp{1, static_cast<long long>(1.0 - p.vehicle.wheelbase_in / p.profile.spacing_in)};
    std::array<std::array<double, 2>, 2> current{{{xri, xli}, {xri, xli}}};  // [axle][0 right, 1 left]
    std::array<std::array<double, 2>, 2> ahead{{{xri, xli}, {xri, xli}}};
    std::array<double, wheel_count> previous{xri, xli, xri, xli};  // PV1R..PV2L

    State s = options.initial.value_or(State{});
    std::array<double, dof_count> a_est = s.a;  // ADD...: the estimates the correction is taken from
    std::array<double, wheel_count> tire_force{}, soil_force{};  // DYF, DYPV
    std::array<bool, wheel_count> lifted{};
    for (auto& w : r.wheels) {
        w.peak_lb = -std::numeric_limits<double>::infinity();
        w.min_lb = std::numeric_limits<double>::infinity();
    }
    if (options.want_series) {
        const auto n = static_cast<std::size_t>(steps / p.output_every_steps + 1);
        r.series.time_s.reserve(n);
        r.series.distance_in.reserve(n);
        r.series.maysmeter_in.reserve(n);
        for (std::size_t w = 0; w < wheel_count; ++w) {
            r.series.excitation_in[w].reserve(n);
            r.series.load_lb[w].reserve(n);
        }
    }
    double mays_sum = 0.0, mays_previous = 0.0;  // XMAYSA, XMAYSM
    long long m = 0, pass_total = 0;
    const long long max_passes = p.solver.max_passes;

    for (long long i2 = 1; i2 <= steps; ++i2) {
        if ((i2 & 255) == 0 && context.expired()) {
            r.outcome = Outcome::timeout;
            r.message = "time budget exceeded at step " + std::to_string(i2) + " of " + std::to_string(steps);
            return r;
        }
        // NATPRO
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
        ++m;
        // Predictor
        for (std::size_t i = 0; i < dof_count; ++i) {
            s.x[i] += h * s.v[i] + hh02 * s.a[i];
            s.v[i] += h * s.a[i];
        }
        long long passes = 0;
        bool converged = false;
        bool forced = false;
        Corner c;
        double largest_change = 0.0;
        while (true) {
            c = body_corners(s, half_w1, half_w2, x3, x2);
            if (passes == max_passes - 1) forced = true;  // IF(ICOUNT.EQ.30) KONVER=1
            ++passes;
            for (std::size_t w = 0; w < wheel_count; ++w) {
                const std::size_t axle = w / 2, sd = w % 2;
                const double px = s.x[soil_1r + w], dpx = s.v[soil_1r + w];
                // DYNAMIC FORCE ON THE PAVEMENT: central difference of the excitation
                soil_force[w] = cp[w] * ((ahead[axle][sd] - previous[w]) / ht2 - dpx) + pk[w] * (current[axle][sd] - px);
                // DYNAMIC FORCES ON THE TIRE
                tire_force[w] = ct[w] * (dpx - s.v[wheel_1r + w]) + tk[w] * (px - s.x[wheel_1r + w]);
                lifted[w] = tire_force[w] + stat[w] < 0.0;
                if (lifted[w]) tire_force[w] = -stat[w];  // no tension on the pavement
            }
            std::array<double, wheel_count> spring{}, damper{};
            for (std::size_t w = 0; w < wheel_count; ++w) {
                spring[w] = sk[w] * (c.d[w] - s.x[wheel_1r + w]);
                damper[w] = cs[w] * (c.dd[w] - s.v[wheel_1r + w]);
            }
            // ACCELERATION ESTIMATES FROM DIFFERENTIAL EQUATIONS OF MOTION
            for (std::size_t w = 0; w < wheel_count; ++w) {
                s.a[wheel_1r + w] = (spring[w] + damper[w] + tire_force[w]) / d.wheel_mass[w];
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
                s.a[soil_1r + w] = (soil_force[w] - tire_force[w]) / d.soil_mass[w];
            }
            // CHECK FOR CONVERGENCE (absolute, every acceleration)
            converged = true;
            largest_change = 0.0;
            for (std::size_t i = 0; i < dof_count; ++i) {
                const double change = std::abs(a_est[i] - s.a[i]);
                if (!(change <= p.solver.tolerance)) converged = false;
                if (!(change <= largest_change)) largest_change = change;
            }
            // REVISE ESTIMATES (also on the converging pass)
            for (std::size_t i = 0; i < dof_count; ++i) {
                const double delta = s.a[i] - a_est[i];
                s.v[i] += h02 * delta;
                s.x[i] += beta * he2 * delta;
                a_est[i] = s.a[i];
            }
            if (converged || forced) break;
        }
        r.steps = i2;
        pass_total += passes;
        r.max_passes = std::max(r.max_passes, passes);
        for (std::size_t w = 0; w < wheel_count; ++w) {
            if (lifted[w]) ++r.wheels[w].liftoff_steps;
        }
        bool finite = true;
        for (std::size_t i = 0; i < dof_count; ++i) finite = finite && std::isfinite(s.x[i]) && std::isfinite(s.v[i]) && std::isfinite(s.a[i]);
        double worst_force = 0.0;
        for (double f : tire_force) worst_force = std::max(worst_force, std::abs(f));
        if (!finite || !(worst_force <= blowup_force_lb)) {
            r.outcome = Outcome::diverged;
            r.message = "state blew up at step " + std::to_string(i2) + " (t = " + fmt(static_cast<double>(i2) * h) +
                        " s): " + (finite ? "tire force " + fmt(worst_force) + " lb exceeds 1000 x the vehicle weight" :
                                            std::string("non-finite displacement, velocity or acceleration")) +
                        "; time step " + fmt(h) + " s, spacing " + fmt(p.profile.spacing_in) + " in" + smaller_step_remedy(p);
            return r;
        }
        if (!converged) {
            ++r.unconverged_steps;
            if (r.unconverged_steps > p.solver.max_unconverged_steps) {
                r.outcome = Outcome::not_converged;
                r.message = "Newmark iteration not converged at step " + std::to_string(i2) + " (t = " +
                            fmt(static_cast<double>(i2) * h) + " s): largest acceleration change " + fmt(largest_change) +
                            " > CLOTOL " + fmt(p.solver.tolerance) + " after " + std::to_string(passes) + " passes; " +
                            std::to_string(r.unconverged_steps) + " steps hit the pass cap (allowed " +
                            std::to_string(p.solver.max_unconverged_steps) + "); time step " + fmt(h) + " s, spacing " +
                            fmt(p.profile.spacing_in) + " in" + smaller_step_remedy(p);
                return r;
            }
        }
        if (options.record_bounce) r.body_bounce_in.push_back(s.x[body_bounce]);
        if (m == p.output_every_steps) {
            m = 0;
            ++r.output_steps;
            const double time = static_cast<double>(i2) * h;  // TIME=I2*H
            // MAYS METER SIMULATOR: rear axle relative to the body above it (D2 from the last pass)
            const double mays = 0.5 * (s.x[wheel_1r + rear_right] + s.x[wheel_1r + rear_left] - c.d[rear_right] - c.d[rear_left]);
            mays_sum += std::abs(mays - mays_previous);
            mays_previous = mays;
            for (std::size_t w = 0; w < wheel_count; ++w) {
                const double load = tire_force[w] + stat[w];  // TDF = DYF + AXWT
                WheelStats& ws = r.wheels[w];
                if (load > ws.peak_lb) {
                    ws.peak_lb = load;
                    ws.peak_time_s = time;
                }
                ws.min_lb = std::min(ws.min_lb, load);
            }
            if (options.want_series) {
                r.series.time_s.push_back(time);
                r.series.distance_in.push_back(time * speed);
                r.series.maysmeter_in.push_back(mays_sum);
                for (std::size_t w = 0; w < wheel_count; ++w) {
                    r.series.excitation_in[w].push_back(current[w / 2][w % 2]);
                    r.series.load_lb[w].push_back(tire_force[w] + stat[w]);
                }
            }
        }
        for (std::size_t w = 0; w < wheel_count; ++w) previous[w] = current[w / 2][w % 2];  // label 180
    }
    r.maysmeter_in = mays_sum;
    r.mean_passes = r.steps > 0 ? static_cast<double>(pass_total) / static_cast<double>(r.steps) : 0.0;
    if (r.output_steps == 0) {
        for (std::size_t w = 0; w < wheel_count; ++w) {
            r.wheels[w].peak_lb = r.wheels[w].min_lb = stat[w];
        }
    }
    return r;
}

}  // namespace sweep::models::dymol
