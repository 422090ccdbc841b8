// The physics invariants of the OBS78B crossing (models/obstacle/README.md) that do not depend on the uncertain
// M151 inputs: W sin(theta) on a long flank, flat ground, mound/ditch symmetry, 6.85 in clearance.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "models/obstacle/crossing.hpp"
#include "test_support.hpp"

namespace so = sweep::models::obstacle;

namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;

so::CrossingResult m151(double h, double a, double w, bool tight, double c = 0.0) {
    const so::Vehicle v = so::preprocess(obstacle_test::vehicle_input("m151"));
    so::Options o;
    if (tight) {
        o.tolerance = so::ToleranceMode::tight;
        o.wheel2_halvings = 50;
    }
    so::Terrain t;
    t.rolling_resistance = {c, c, c};
    return so::cross(v, t, {h, a, w}, 0.0, o);
}

}  // namespace

// Both axles on one 16 deg flank longer than the wheelbase, no rolling resistance: CTF = tan 16,
// sum FN = W cos 16, FSUM = W sin 16 = 799.34 lb (Appendix D: 799.3 on these six rows).
TEST(Invariants, WSinThetaOnALongFlank) {
    for (double a : {164.0, 196.0})
        for (double w : {5.88, 29.88, 141.6}) {
            const so::CrossingResult tight = m151(33.46, a, w, true);
            EXPECT_NEAR(tight.foomax_lb, 2900.0 * std::sin(16.0 * deg), 1e-3) << a << " deg, " << w << " in";
            // legacy tolerances: sum f^2 <= 1 lb^2 lets FSUM move by about 1 lb
            EXPECT_NEAR(m151(33.46, a, w, false).foomax_lb, 2900.0 * std::sin(16.0 * deg), 1.0) << a << ", " << w;
        }
}

// No configuration needs more than W sin A with zero rolling resistance, when every contact slope
// is within +-A <= 45 deg (A = the face angle): with one traction coefficient, sum Fx = 0 and
// sum Fz = W give FSUM / W = Sn S / (C^2 + Sn^2) (S, Sn, C = sums of FN, FN sin a, FN cos a),
// whose maximum over wheels at angles in [-A, A] is sin A for A <= 45 deg. Every 16/26/38 deg row
// of the M151 table (both tolerance modes; legacy residuals allow ~1 lb).
TEST(Invariants, NoRowNeedsMoreThanWSinTheFaceAngle) {
    for (double a : {142.0, 154.0, 164.0, 196.0, 206.0, 218.0})
        for (double h : {3.15, 15.75, 33.46})
            for (double w : {5.88, 29.88, 141.6})
                for (bool tight : {false, true}) {
                    const double bound = 2900.0 * std::sin(std::fabs(180.0 - a) * deg) + (tight ? 1e-3 : 1.0);
                    EXPECT_LE(m151(h, a, w, tight).foomax_lb, bound) << h << " in, " << a << " deg, " << w << " in";
                }
}

// Flat ground: FOOMAX = FOO = c W at every position, CLRMIN = the lowest bottom-profile point.
TEST(Invariants, FlatGround) {
    const double c = 0.03;
    const so::CrossingResult r = m151(15.75, 180.0, 29.88, true, c);
    EXPECT_EQ(r.flag, so::RowFlag::flat);
    EXPECT_NEAR(r.foomax_lb, c * 2900.0, 1e-4);
    EXPECT_NEAR(r.foo_lb, c * 2900.0, 1e-4);
    EXPECT_NEAR(r.clrmin_in, 10.0, 1e-9);  // the 10 in points at x 123 and 20 in
}

// A wide mound climbed and a wide ditch climbed out of put the vehicle in the same configurations
// (front axle on the 68 deg face, rear axle on the level below), so FSUM as a function of the front
// wheel's place on the face is the same; only where the positions fall differs (STEP = 8.14 in on a
// 36 in face). So the two FOOMAX may differ by at most the largest change of FSUM between two
// consecutive positions while the front axle climbs the face (Appendix D prints 2550.1 vs 2549.8).
TEST(Invariants, WideMoundAndWideDitchOfTheSameFaceAngle) {
    const so::Vehicle v = so::preprocess(obstacle_test::vehicle_input("m151"));
    so::Options o;
    o.tolerance = so::ToleranceMode::tight;
    const so::CrossingResult mound = so::cross(v, {}, {33.46, 112.0, 141.6}, 0.0, o, true);
    const so::CrossingResult ditch = so::cross(v, {}, {33.46, 248.0, 141.6}, 0.0, o, true);
    double jump = 0.0;
    for (const so::CrossingResult* r : {&mound, &ditch}) {
        const auto& f = r->history->fsum_lb;
        for (std::size_t k = 1; k < f.size(); ++k)
            if (std::min(f[k], f[k - 1]) > 0.5 * r->foomax_lb)  // both on the face, not the contact jump
                jump = std::max(jump, std::fabs(f[k] - f[k - 1]));
    }
    EXPECT_GT(jump, 0.0);
    EXPECT_LE(std::fabs(ditch.foomax_lb - mound.foomax_lb), jump);
    std::printf("wide 68 deg mound %.1f lb, ditch %.1f lb, largest sample-to-sample change %.1f lb\n", mound.foomax_lb,
                ditch.foomax_lb, jump);
    // on 16 deg both axles end up on one long flank, where FSUM is flat: equal to rounding
    const so::CrossingResult mound16 = so::cross(v, {}, {33.46, 164.0, 141.6}, 0.0, o);
    const so::CrossingResult ditch16 = so::cross(v, {}, {33.46, 196.0, 141.6}, 0.0, o);
    EXPECT_NEAR(ditch16.foomax_lb, mound16.foomax_lb, 1e-3);
}

// CLRMIN = 10.00 - 3.15 = 6.85 in for every steep 3.15 in mound: the 10 in point 10 in ahead of
// the front axle passes over the plateau while the wheels are still on the flat.
TEST(Invariants, M151ClearsSteepLowMoundsBy685) {
    for (double a : {112.0, 142.0, 154.0})
        for (double w : {5.88, 29.88, 141.6}) EXPECT_NEAR(m151(3.15, a, w, false).clrmin_in, 6.85, 0.005) << a << ", " << w;
}

// A symmetric crossing without rolling resistance: the climb and the descent nearly cancel, so FOO
// is about (1 - RAF)/2 of the mean |FSUM| and positive with RAF = 0.5 (Appendix D: +90 to +123 lb).
TEST(Invariants, FooIsPositiveWithRafOneHalf) {
    for (double w : {5.88, 29.88, 141.6}) {
        const so::CrossingResult r = m151(33.46, 164.0, w, false);
        EXPECT_GT(r.foo_lb, 50.0);
        EXPECT_LT(r.foo_lb, 150.0);
    }
}

// The same invariant with a trailer (6 unknowns): an unpowered single-axle or bogie trailer is
// pulled up a 16 deg flank longer than the whole train (80 in high: 290 in of flank for a 160 in
// train), so the prime mover's powered wheels supply (W1 + W2) sin 16 = 2750 sin 16 = 758.0 lb.
TEST(Invariants, WSinThetaWithATrailer) {
    for (bool bogie : {false, true}) {
        so::VehicleInput in = obstacle_test::simple_wheeled();
        so::TrailerInput t;
        t.tongue_weight_lb = 150.0;
        t.cg_height_in = 20.0;
        t.support = {"trailer axle", -60.0, 12.0, 600.0, std::nullopt, {false, false}, {true, true}};
        if (bogie) t.support.bogie = so::BogieInput{24.0, 15.0, -15.0};
        t.bottom_profile = {{-10.0, 15.0}, {-90.0, 15.0}};
        in.trailer = t;
        const so::Vehicle v = so::preprocess(in);
        so::Options o;
        o.tolerance = so::ToleranceMode::tight;
        o.wheel2_halvings = 50;
        for (double a : {164.0, 196.0}) {
            const so::CrossingResult r = so::cross(v, {}, {80.0, a, 300.0}, 0.0, o);
            EXPECT_EQ(r.flag, so::RowFlag::normal) << r.message;
            EXPECT_NEAR(r.foomax_lb, 2750.0 * std::sin(16.0 * deg), 1e-3) << (bogie ? "bogie " : "single ") << a;
        }
    }
}

// The predominant slope rotates the whole obstacle: on a 10 % grade the flat run needs
// W sin(atan 0.1), and the long 16 deg flank W sin(16 deg + atan 0.1).
TEST(Invariants, GradeAddsToTheFlankAngle) {
    const so::Vehicle v = so::preprocess(obstacle_test::vehicle_input("m151"));
    so::Options o;
    o.tolerance = so::ToleranceMode::tight;
    const double grade = std::atan(0.1);
    const so::CrossingResult flat = so::cross(v, {}, {15.75, 180.0, 29.88}, 10.0, o);
    EXPECT_NEAR(flat.foomax_lb, 2900.0 * std::sin(grade), 1e-3);
    EXPECT_NEAR(flat.foo_lb, 2900.0 * std::sin(grade), 1e-3);
    const so::CrossingResult flank = so::cross(v, {}, {33.46, 164.0, 141.6}, 10.0, o);
    EXPECT_NEAR(flank.foomax_lb, 2900.0 * std::sin(16.0 * deg + grade), 1e-3);
    // downhill: the descent is braked, so FOO falls below its level-ground value
    EXPECT_LT(so::cross(v, {}, {33.46, 164.0, 141.6}, -10.0, o).foo_lb, flank.foo_lb);
}
