// FORCES, CALFUN, NFORCE [L3151-3567].
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "models/obstacle/forces.hpp"

namespace sweep::models::obstacle {
namespace {

struct SupportForce {
    double px = 0.0, pz = 0.0, pm = 0.0;  // force and moment transmitted at the support point
};

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// IFIX(LOG10(a)) for a = |XN| >= 0.01, as trunc(log10(a)), and 10^that as pow(10, .), with the same
// bits but without the calls where that is certain: for 1 <= a < 1e22 the power k with
// 10^k <= a < 10^(k+1) by comparison with the exact powers (the literals 1e0..1e22 are exact, and
// pow returns an exact result exactly). Within a relative 1e-12 of a power, where log10's rounding
// could decide, and outside that range, log10 and pow as before: away from the powers log10(a) is
// more than 4e-13 from an integer, far beyond its error, so trunc gives k.
struct ScalePower {
    double exponent, scale;
};
constexpr std::array<double, 23> exact_powers_of_ten = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
ScalePower ifix_power_of_ten(double a) {
    if (a >= 1.0 && a < 1e22) {
        int k = 0;
        while (a >= exact_powers_of_ten[k + 1]) ++k;
        if (a >= exact_powers_of_ten[k] * (1.0 + 1e-12) && a <= exact_powers_of_ten[k + 1] * (1.0 - 1e-12))
            return {static_cast<double>(k), exact_powers_of_ten[k]};
    }
    const double exponent = std::trunc(std::log10(a));  // IFIX truncates toward 0
    return {exponent, std::nan("")};                  // scale: pow(10, exponent) where needed
}

bool same_bits(const double* a, const double* b, std::size_t n) {
    bool same = true;
    for (std::size_t i = 0; i < n; ++i) same &= same_bits(a[i], b[i]);
    return same;
}
template <std::size_t N>
bool same_bits(const std::array<double, N>& a, const std::array<double, N>& b) {
    return same_bits(a.data(), b.data(), N);
}
template <std::size_t N>
bool same_bits(const std::array<std::array<double, 2>, N>& a, const std::array<std::array<double, 2>, N>& b) {
    return same_bits(a[0].data(), b[0].data(), 2 * N);
}

// Every input of a FORCES solve, bit for bit (the sines and cosines follow from the angles).
bool same_solve(const ForcesMemo& m, const ForceSetup& f, const SmallVector& x0, const std::array<double, 6>& scale,
                const EqsolSettings& e) {
    const ForceSetup& p = m.setup;
    const EqsolSettings& q = m.settings;
    return m.valid && p.vehicle == f.vehicle && p.nw == f.nw && same_bits(p.rolling_resistance, f.rolling_resistance) &&
           same_bits(p.slope, f.slope) && same_bits(p.beam_to_horizontal, f.beam_to_horizontal) &&
           same_bits(p.x_arm, f.x_arm) && same_bits(p.z_arm, f.z_arm) && same_bits(p.cg_x, f.cg_x) &&
           same_bits(p.cg_z, f.cg_z) && same_bits(m.scale, scale) && m.x0.size() == x0.size() &&
           same_bits(m.x0.data(), x0.data(), static_cast<std::size_t>(x0.size())) &&
           same_bits(q.dstep, e.dstep) && same_bits(q.dmax, e.dmax) && same_bits(q.acc, e.acc) &&
           q.maxfun == e.maxfun && q.cauchy_first_step == e.cauchy_first_step;
}

}  // namespace

ForceSetup force_setup(const Vehicle& v, const State& s, const std::array<double, support_slots>& crr,
                       ForcesMemo* memo) {
    ForceSetup f;
    f.vehicle = &v;
    f.rolling_resistance = crr;
    f.nw = s.nw;
    for (int i = 0; i < support_slots; ++i)
        for (int j = 0; j < 2; ++j) {
            f.drive_factor[i][j] = v.powered[i][j] ? 1.0 : 0.0;
            f.brake_factor[i][j] = v.braked[i][j] ? 1.0 : 0.0;
        }
    for (int i = 0; i < v.support_count; ++i) {
        const BogieState nw = s.nw[i];
        const bool single = !v.bogie[i] || nw == BogieState::spridler;  // NFORCE's SINGLE branch
        for (int j = 0; j < 2; ++j) f.slope[i][j] = s.slope[i][j];
        const double pitch = s.pitch[i == trailer_axle ? 1 : 0];
        f.beam_to_horizontal[i] = s.beam[i] + pitch;  // BETAP = BETA + THETA (U12: trailer uses THETA(2))
        // The sines and cosines where they are read (the others stay 0): SINA of every loaded wheel
        // (FORCES' starting CTF), COSA of a single wheel, SINB/COSB of a bogie beam (NFORCE).
        if (memo) {  // the same values through the memo (both of each pair: one sincos)
            if (single || nw != BogieState::rear_only) {
                const auto d = memo->slope[i][0](s.slope[i][0]);
                f.sin_slope[i][0] = d.sin;
                if (single) f.cos_slope[i][0] = d.cos;
            }
            if (v.bogie[i] && nw != BogieState::front_only) f.sin_slope[i][1] = memo->slope[i][1](s.slope[i][1]).sin;
            if (!single) {
                const auto d = memo->beam[i](f.beam_to_horizontal[i]);
                f.sin_beam[i] = d.sin;
                f.cos_beam[i] = d.cos;
            }
        } else {
            if (single || nw != BogieState::rear_only) f.sin_slope[i][0] = std::sin(s.slope[i][0]);
            if (single) f.cos_slope[i][0] = std::cos(s.slope[i][0]);
            if (v.bogie[i] && nw != BogieState::front_only) f.sin_slope[i][1] = std::sin(s.slope[i][1]);
            if (!single) {
                f.sin_beam[i] = std::sin(f.beam_to_horizontal[i]);
                f.cos_beam[i] = std::cos(f.beam_to_horizontal[i]);
            }
        }
        f.x_arm[i] = s.x_support[i] - s.x_hitch;
        f.z_arm[i] = s.z_support[i] - s.z_hitch;
    }
    for (int k = 0; k < v.unit_count; ++k) {
        f.cg_x[k] = s.x_cg[k] - s.x_hitch;
        f.cg_z[k] = s.z_cg[k] - s.z_hitch;
    }
    return f;
}

namespace {

// NFORCE, SINGLE (U10: also the spridler substitute): one wheel, its force and moment.
SupportForce single_wheel(const ForceSetup& f, int i, PerWheel<double>& fn, PerWheel<double>& ctf) {
    const double rr = f.vehicle->radius_in[i];  // RR: rolling radius = EFFRAD
    ctf[i][1] = 0.0;
    double ctr = ctf[i][0] - f.rolling_resistance[i];
    if (fn[i][0] <= 0.0) ctr = 0.0;  // no traction or resistance on a lifting wheel
    const double sa = f.sin_slope[i][0], ca = f.cos_slope[i][0];
    SupportForce p;
    p.px = fn[i][0] * (ctr * ca - sa);
    p.pz = fn[i][0] * (ca + ctr * sa);
    p.pm = fn[i][0] * rr * ctf[i][0];  // tractive force shifted to the wheel centre
    return p;
}

// GAMMA = atan(CTF - CRR) and its cosine (the bogie branches only)
void wheel_angles(double ctf, double crr, double& gamma, double& cosg) {
    gamma = std::atan(ctf - crr);
    cosg = std::cos(gamma);
}

// NFORCE, BOGIE2: the same beam-normal force on both wheels.
SupportForce bogie_on_both(const ForceSetup& f, int i, PerWheel<double>& fn, const PerWheel<double>& ctf) {
    const double rr = f.vehicle->radius_in[i];
    const double crr = f.rolling_resistance[i];
    const double sb = f.sin_beam[i], cb = f.cos_beam[i];
    std::array<double, 2> gamma{}, cosg{};
    wheel_angles(ctf[i][0], crr, gamma[0], cosg[0]);
    if (same_bits(ctf[i][1], ctf[i][0])) {  // the same atan argument: the same bits
        gamma[1] = gamma[0];
        cosg[1] = cosg[0];
    } else {
        wheel_angles(ctf[i][1], crr, gamma[1], cosg[1]);
    }
    std::array<double, 2> delta{};
    for (int j = 0; j < 2; ++j) delta[j] = gamma[j] + f.beam_to_horizontal[i] - f.slope[i][j];
    const double force1 = fn[i][0] / cosg[0];
    const double bn = force1 * std::cos(delta[0]);
    const double bt1 = force1 * std::sin(delta[0]);
    const double force2 = bn / std::cos(delta[1]);
    fn[i][1] = force2 * cosg[1];
    const double bt2 = force2 * std::sin(delta[1]);
    const double btt = bt1 + bt2;
    SupportForce p;
    p.px = -2.0 * bn * sb + btt * cb;
    p.pz = 2.0 * bn * cb + btt * sb;
    p.pm = ctf[i][0] * fn[i][0] * rr + ctf[i][1] * fn[i][1] * rr;
    return p;
}

// NFORCE, BOGIE1: wheel j only (the unknown FN(I,1) is that wheel's load).
SupportForce bogie_on_one(const ForceSetup& f, int i, PerWheel<double>& fn, PerWheel<double>& ctf) {
    const double rr = f.vehicle->radius_in[i];
    const double sb = f.sin_beam[i], cb = f.cos_beam[i];
    const int j = f.nw[i] == BogieState::front_only ? 0 : 1;
    const int k = 1 - j;
    double bw = 0.5 * f.vehicle->bogie_width_in[i];
    const double load = fn[i][0];
    fn[i][j] = load;
    fn[i][k] = 0.0;
    ctf[i][k] = 0.0;
    if (j == 0) bw = -bw;
    double gamma = 0.0, cosg = 0.0;
    wheel_angles(ctf[i][j], f.rolling_resistance[i], gamma, cosg);
    const double delta = gamma + f.beam_to_horizontal[i] - f.slope[i][j];
    const double force = load <= 0.0 ? load : load / cosg;
    const double bn = force * std::cos(delta);
    const double bt = force * std::sin(delta);
    SupportForce p;
    p.px = -bn * sb + bt * cb;
    p.pz = bn * cb + bt * sb;
    p.pm = ctf[i][j] * load * rr - bn * bw;  // D7/U10: +BN*b/2 for the front wheel
    return p;
}

}  // namespace

std::array<double, 6> force_residuals(const ForceSetup& f, const ForceUnknowns& xn, WheelForces* out) {
    const Vehicle& v = *f.vehicle;
    // CALFUN
    const double ctfr = xn[0];
    // TEXT Sec. II.F.2.a: CTF = CTFR on the powered wheels when driving, on the braked ones when
    // braking, else 0 (POWERR = BRAKER = 1, U7)
    const PerWheel<double>& factor = ctfr >= 0.0 ? f.drive_factor : f.brake_factor;
    PerWheel<double> fn{}, ctf{};
    const double fhx = xn[4], fhz = xn[5];
    for (int i = 0; i < 3; ++i) {
        fn[i][0] = xn[1 + i];
        fn[i][1] = 1.0;  // irrelevant: overwritten or multiplied by CTF = 0
        for (int j = 0; j < 2; ++j) ctf[i][j] = ctfr * factor[i][j];
    }
    // NFORCE
    std::array<SupportForce, 3> p{};
    for (int i = 0; i < v.support_count; ++i) {
        const BogieState nw = f.nw[i];
        if (!v.bogie[i] || nw == BogieState::spridler) p[i] = single_wheel(f, i, fn, ctf);
        else if (nw == BogieState::both) p[i] = bogie_on_both(f, i, fn, ctf);
        else p[i] = bogie_on_one(f, i, fn, ctf);
    }
    std::array<double, 6> r{};
    r[0] = -fhx;                                   // XX  (+ CGFX(1) = 0)
    r[1] = -fhz + v.cg_force_z_lb[0];              // ZZ
    r[2] = v.cg_force_z_lb[0] * f.cg_x[0];         // XZM (- CGFX*CGZ = 0, + CGMY = 0)
    for (int i = 0; i < 2; ++i) {
        r[0] += p[i].px;
        r[1] += p[i].pz;
        r[2] += p[i].pm - p[i].px * f.z_arm[i] + p[i].pz * f.x_arm[i];  // U11
    }
    if (v.support_count == 3) {
        r[3] = p[2].px + fhx;
        r[4] = p[2].pz + fhz + v.cg_force_z_lb[1];
        r[5] = p[2].pm - p[2].px * f.z_arm[2] + p[2].pz * f.x_arm[2] + v.cg_force_z_lb[1] * f.cg_x[1];
    }
    if (out) {
        out->normal = fn;
        out->traction = ctf;
        out->fsum_lb = 0.0;
        for (int i = 0; i < v.support_count; ++i)
            for (int j = 0; j < 2; ++j) out->fsum_lb += fn[i][j] * ctf[i][j];
    }
    return r;
}

ForcesResult forces(const Vehicle& v, const State& s, const std::array<double, support_slots>& crr,
                    const ForceUnknowns& xn_in, const EqsolSettings& settings, ForcesMemo* memo) {
    ForceSetup setup = force_setup(v, s, crr, memo);
    ForceUnknowns xn = xn_in;
    for (int i = 0; i < v.support_count; ++i)  // U8: a bogie back on two wheels: halve its guess
        if (s.nw_previous[i] != BogieState::both && s.nw[i] == BogieState::both) xn[i + 1] *= 0.5;
    const int neq = v.unit_count == 1 ? 3 : 6;
    if (neq == 3) xn[3] = xn[4] = xn[5] = 0.0;  // E22

    // Initial traction coefficient: mean of (sin alpha - CRR) over the loaded wheels (D2, U9 "-").
    int n = 0;
    double salpha = 0.0;
    for (int i = 0; i < v.support_count; ++i) {
        if (s.nw[i] != BogieState::rear_only) { ++n; salpha += setup.sin_slope[i][0] - crr[i]; }
        if (v.bogie[i] && s.nw[i] != BogieState::front_only) { ++n; salpha += setup.sin_slope[i][1] - crr[i]; }
    }
    xn[0] = salpha / n;  // n >= 1: support 1 always has a loaded wheel
    const bool secant = settings.secant_start && memo && memo->secant_valid && memo->setup.nw == setup.nw;
    if (secant)  // sampling "refined": the last advance once more (exact where the forces are constant)
        for (int l = 0; l < neq; ++l) xn[l] = xn_in[l] + (xn_in[l] - memo->before_last[l]);

    std::array<double, 6> scale{};
    scale[0] = 1.0;
    SmallVector x0(neq);
    x0[0] = xn[0];
    double exponent_before = std::nan(""), scale_before = 1.0;  // the loads usually share a power of ten
    for (int l = 1; l < neq; ++l) {
        if (xn[l] > -0.01 && xn[l] < 0.01) xn[l] = 0.01;
        const ScalePower power = ifix_power_of_ten(std::fabs(xn[l]));
        const double exponent = power.exponent;
        if (!(exponent == exponent_before)) {  // (10^-0 = 10^0 exactly: -0 may stand for 0)
            scale_before = power.scale == power.scale ? power.scale : std::pow(10.0, exponent);
            exponent_before = exponent;
        }
        scale[l] = scale_before;
        x0[l] = xn[l] / scale[l];
    }
    auto unscale = [&](const SmallVector& x) {
        ForceUnknowns u{};
        for (int l = 0; l < neq; ++l) u[l] = x[l] * scale[l];
        return u;
    };
    auto residual = [&](const SmallVector& x, SmallVector& fvec) {
        const auto r = force_residuals(setup, unscale(x));
        for (int l = 0; l < neq; ++l) fvec[l] = r[l];
    };
    if (memo && same_solve(*memo, setup, x0, scale, settings)) return memo->result;
    if (settings.secant_start && memo) {
        memo->secant_valid = memo->valid && memo->setup.nw == setup.nw;
        memo->before_last = xn_in;
    }
    ForcesResult out;
    out.solver = eqsol(residual, x0, settings);
    out.xn = unscale(out.solver.x);
    out.residual = force_residuals(setup, out.xn, &out.wheels);  // CALFUN again at the returned point
    out.ssq = 0.0;
    for (int l = 0; l < neq; ++l) out.ssq += out.residual[l] * out.residual[l];
    if (memo) {
        memo->valid = true;
        memo->setup = setup;
        memo->x0 = x0;
        memo->scale = scale;
        memo->settings = settings;
        memo->result = out;
    }
    return out;
}

}  // namespace sweep::models::obstacle
