// FORCES on a single-wheel and a bogie vehicle against hand statics of the listing's force model
// (rigid wheels, CTF common to the powered wheels, tractive force moved to the wheel centre as the
// moment CTF*FN*r, moments CCW about the hitch).
#include <cmath>

#include <gtest/gtest.h>

#include "models/obstacle/crossing.hpp"
#include "models/obstacle/forces.hpp"
#include "test_support.hpp"

namespace so = sweep::models::obstacle;

namespace {

// Converged reference settings: residuals to 1e-10 lb^2, so loads are exact to ~1e-5 lb.
so::EqsolSettings tight() { return {1e-6, 100.0, 1e-10, 2000}; }

struct AtRest {
    so::Vehicle vehicle;
    so::Geometry geometry;
    so::State state;
};

AtRest at_rest(const so::VehicleInput& in, double grade_percent = 0.0) {
    AtRest a;
    a.vehicle = so::preprocess(in);
    a.geometry = so::obgeom(a.vehicle, {0.0, 180.0, 0.0}, std::atan(grade_percent / 100.0));
    a.state = so::initial_position(a.vehicle, a.geometry, {});
    return a;
}

so::ForceUnknowns guess(const so::Vehicle& v) { return {0.0, v.load_lb[0], v.load_lb[1], v.load_lb[2], 0.0, v.tongue_weight_lb}; }

std::array<double, 5> rolling(double c) { return {c, c, c, 0.0, 0.0}; }

}  // namespace

TEST(Forces, SingleWheelsOnFlatGroundWithRollingResistance) {
    so::VehicleInput in = obstacle_test::simple_wheeled();
    const AtRest a = at_rest(in);
    const double c = 0.05;
    const so::ForcesResult f = so::forces(a.vehicle, a.state, rolling(c), guess(a.vehicle), tight());
    const double w = 2000.0, r = 14.0;
    const double cgx = a.state.x_cg[0] - a.state.x_hitch;
    const double x1 = a.state.x_support[0] - a.state.x_hitch, x2 = a.state.x_support[1] - a.state.x_hitch;
    EXPECT_NEAR(cgx, 60.0, 1e-9);  // equal axle loads at x 100 and 20 in
    EXPECT_NEAR(f.xn[0], c, 1e-9);                 // XN(1) = c with every wheel powered
    EXPECT_NEAR(f.wheels.fsum_lb, c * w, 1e-5);    // FSUM = c W
    // sum FN = W; sum FN (x_i + r c) = W x_cg
    EXPECT_NEAR(f.wheels.normal[0][0], w * (cgx - r * c - x2) / (x1 - x2), 1e-5);
    EXPECT_NEAR(f.wheels.normal[0][0] + f.wheels.normal[1][0], w, 1e-5);
    EXPECT_LE(f.ssq, 1e-10);
}

TEST(Forces, UniformGradeNeedsTanAlphaPlusC) {
    const double grade = 10.0, c = 0.02, alpha = std::atan(grade / 100.0);
    const AtRest a = at_rest(obstacle_test::simple_wheeled(), grade);
    const so::ForcesResult f = so::forces(a.vehicle, a.state, rolling(c), guess(a.vehicle), tight());
    // single wheels on slope alpha: CTR = CTF - c = tan alpha; sum FN = W cos alpha
    EXPECT_NEAR(f.xn[0], std::tan(alpha) + c, 1e-9);
    EXPECT_NEAR(f.wheels.fsum_lb, 2000.0 * (std::sin(alpha) + c * std::cos(alpha)), 1e-5);
}

TEST(Forces, OnlyFrontWheelsPoweredCarryTheWholeTractiveForce) {
    so::VehicleInput in = obstacle_test::simple_wheeled();
    in.supports[1].powered = {false, false};
    const AtRest a = at_rest(in, 10.0);
    const so::ForcesResult f = so::forces(a.vehicle, a.state, rolling(0.0), guess(a.vehicle), tight());
    EXPECT_NEAR(f.wheels.fsum_lb, 2000.0 * std::sin(std::atan(0.1)), 1e-5);  // still W sin alpha
    EXPECT_DOUBLE_EQ(f.wheels.traction[1][0], 0.0);
}

namespace {

so::VehicleInput bogie_vehicle() {
    so::VehicleInput in = obstacle_test::simple_wheeled();
    for (auto& s : in.supports) {
        s.bogie = so::BogieInput{30.0, 20.0, -20.0};
        s.powered = {true, true};
        s.braked = {true, true};
    }
    return in;
}

}  // namespace

TEST(Forces, BogiesOnFlatGroundShareTheSupportLoadEqually) {
    const AtRest a = at_rest(bogie_vehicle());
    const so::ForcesResult f = so::forces(a.vehicle, a.state, rolling(0.0), guess(a.vehicle), tight());
    for (int i = 0; i < 2; ++i) {  // equal beam-normal forces: FN = support load / 2 per wheel
        EXPECT_NEAR(f.wheels.normal[i][0], 500.0, 1e-5) << "support " << i;
        EXPECT_NEAR(f.wheels.normal[i][1], 500.0, 1e-5) << "support " << i;
    }
    EXPECT_NEAR(f.xn[0], 0.0, 1e-9);
}

TEST(Forces, BogieOnItsFrontWheelOnly) {
    AtRest a = at_rest(bogie_vehicle());
    // front bogie at its CCW limit resting on the front wheel: the load acts b/2 ahead of the pivot
    a.state.nw[0] = so::BogieState::front_only;
    a.state.beam[0] = 0.0;  // level beam, so the wheel is exactly b/2 = 15 in ahead of the pivot
    const so::ForcesResult f = so::forces(a.vehicle, a.state, rolling(0.0), guess(a.vehicle), tight());
    const double cgx = a.state.x_cg[0] - a.state.x_hitch;
    const double x1 = a.state.x_support[0] - a.state.x_hitch + 15.0, x2 = a.state.x_support[1] - a.state.x_hitch;
    const double front = 2000.0 * (cgx - x2) / (x1 - x2);
    EXPECT_NEAR(f.wheels.normal[0][0], front, 1e-5);
    EXPECT_DOUBLE_EQ(f.wheels.normal[0][1], 0.0);
    EXPECT_NEAR(f.wheels.normal[1][0] + f.wheels.normal[1][1], 2000.0 - front, 1e-5);
}

TEST(Forces, TrailerAtRestHangsOnItsTongueWeight) {
    so::VehicleInput in = obstacle_test::simple_wheeled();
    so::TrailerInput t;
    t.tongue_weight_lb = 150.0;
    t.cg_height_in = 20.0;
    t.support = {"trailer axle", -60.0, 12.0, 600.0, std::nullopt, {false, false}, {true, false}};
    t.bottom_profile = {{-10.0, 15.0}, {-90.0, 15.0}};
    in.trailer = t;
    const AtRest a = at_rest(in);
    ASSERT_EQ(a.vehicle.unit_count, 2);
    const so::ForcesResult f = so::forces(a.vehicle, a.state, rolling(0.0), guess(a.vehicle), tight());
    EXPECT_NEAR(f.xn[5], 150.0, 1e-4);  // FHZ = HTCHF2
    EXPECT_NEAR(f.xn[4], 0.0, 1e-4);    // FHX = 0 on flat ground without rolling resistance
    EXPECT_NEAR(f.wheels.normal[2][0], 600.0, 1e-4);
    EXPECT_NEAR(f.wheels.normal[0][0] + f.wheels.normal[1][0], 2150.0, 1e-4);  // prime mover + tongue
}
