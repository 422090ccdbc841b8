// Hand-computed cases for the force routines (HCF, TRUCK, CVFS, HFORCE) and the derived draft gear
// constants. Each expected value is worked out in the comment beside it.
#include <gtest/gtest.h>

#include "models/train/forces.hpp"

namespace {

using namespace sweep::models::train;

// Round-off only: every case below is a handful of exact-ish double operations.
constexpr double tol = 1e-9;

DraftGear gear(double rate, double travel, double unload_rate, double unload_travel, double solid, double slack = 0) {
    DraftGear g;
    g.loading_rate = rate;
    g.loading_travel = travel;
    g.unloading_rate = unload_rate;
    g.unloading_travel = unload_travel;
    g.solid_rate = solid;
    g.slack_in = slack;
    return g;
}

// Gear A: loading 100 kips/in for 2 in (knee at D = 200 kips), unloading 20 kips/in for 5 in
// (100 kips), solid (underframe) 1000 kips/in.
const DraftGear a = gear(100, 2, 20, 5, 1000);

TEST(TrainDraftGear, TankCarOfFigure8MatchesTheFigure9Echo) {
    Car tank;
    tank.weight_kips = 85.5;
    tank.lading_weight_kips = 132.9;
    tank.underframe_stiffness_kips_per_in = 800;
    tank.draft_gear_stiffness_kips_per_in = 86.4;
    tank.draft_gear_hysteresis_load_kips = 40;
    tank.draft_gear_travel_in = 2.5;
    tank.truck_vertical_stiffness_kips_per_in = 90;
    const DraftGear g = draft_gear(tank);
    EXPECT_NEAR(g.loading_rate, 86.4 * 800 / 886.4, tol);   // ES1 = 77.978 printed
    EXPECT_NEAR(g.loading_rate, 77.978, 5e-4);
    EXPECT_NEAR(g.unloading_rate, 16.0 * 800 / 816.0, tol); // HL/DST = 16; ES2 = 15.686 printed
    EXPECT_NEAR(g.solid_rate, 800, tol);
    EXPECT_NEAR(g.loading_travel, 86.4 * 2.5 / g.loading_rate, tol);  // DS1 = 2.770 (README, 1)
    EXPECT_NEAR(g.unloading_travel, 40 / g.unloading_rate, tol);      // DS2 = 2.550 printed
    EXPECT_NEAR(g.unloading_travel, 2.550, 5e-4);
    EXPECT_NEAR(static_truck_displacement(tank), -1.213333333333, 1e-9);  // Y0 = -1.213 printed
}

TEST(TrainHcf, LoadingInCompressionOnBothGearRates) {
    // xc = -1 from rest: compression loading, IK = 1: P = 1 * 100/(200) * 100 = 50 -> -50.
    const CouplerForce f = horizontal_coupler_force(-1.0, 0.0, a, a, false);
    EXPECT_NEAR(f.force_kips, -50.0, tol);
    EXPECT_NEAR(f.x1_in, -0.5, tol);
    EXPECT_NEAR(f.x2_in, -0.5, tol);
}

TEST(TrainHcf, BothGearsSolid) {
    // xc = -5 > D4 = 4: IK = 4: P = (5 - 2 - 2 + 0.2 + 0.2) * 1000 / 2000 * 1000 = 700; X1 = 0.5 + 2.
    const CouplerForce f = horizontal_coupler_force(-5.0, 0.0, a, a, false);
    EXPECT_NEAR(f.force_kips, -700.0, tol);
    EXPECT_NEAR(f.x1_in, -2.5, tol);
    EXPECT_NEAR(f.x2_in, -2.5, tol);
}

TEST(TrainHcf, KneeIsContinuous) {
    // xc = -4 = D3 exactly: IK = 2 gives (4 - 2 + 0.2) * 1000/1100 * 100 = 200 = the knee load of IK = 1.
    const CouplerForce f = horizontal_coupler_force(-4.0, -3.0, a, a, false);
    EXPECT_NEAR(f.force_kips, -200.0, tol);
    EXPECT_NEAR(f.x1_in, -2.0, tol);
    EXPECT_NEAR(f.x2_in, -2.0, tol);
}

TEST(TrainHcf, RearGearSolidFirstInTension) {
    // Rear gear knee at 50 * 2 = 100 < 200: branch 27, D3 = 2 + 1 = 3, D4 = 2 + 0.1 + 2 = 4.1.
    // xc = 3.5 (tension, loading): IK = 3: P = (3.5 - 2 + 0.1) * 1000/1100 * 100 = 145.4545...
    const DraftGear soft = gear(50, 2, 20, 5, 1000);
    const CouplerForce f = horizontal_coupler_force(3.5, 0.0, a, soft, false);
    EXPECT_NEAR(f.force_kips, 1.6 * 1000.0 / 1100.0 * 100.0, tol);
    EXPECT_NEAR(f.x1_in, f.force_kips / 100.0, tol);
    EXPECT_NEAR(f.x2_in, (f.force_kips - 100.0) / 1000.0 + 2.0, tol);
    EXPECT_NEAR(f.x1_in + f.x2_in, 3.5, tol);
}

TEST(TrainHcf, UnloadingBranchesUseTheHysteresisRate) {
    // Tension unloading (0 <= xc < xco): rate 20: P = 2 * 20/40 * 20 = 20.
    EXPECT_NEAR(horizontal_coupler_force(2.0, 3.0, a, a, false).force_kips, 20.0, tol);
    // Compression unloading (xco < xc < 0): -20.
    EXPECT_NEAR(horizontal_coupler_force(-2.0, -3.0, a, a, false).force_kips, -20.0, tol);
    // Still loading when the deflection grows past the last print's: 2 * 100/200 * 100 = 100.
    EXPECT_NEAR(horizontal_coupler_force(2.0, 1.0, a, a, false).force_kips, 100.0, tol);
}

TEST(TrainHcf, TensionAfterCompressionLoads) {
    // xco < 0 and xc >= 0: tension loading (label 12, symmetric reading): +50.
    EXPECT_NEAR(horizontal_coupler_force(1.0, -1.0, a, a, false).force_kips, 50.0, tol);
}

TEST(TrainHcf, SlackCarriesNoForceThenShiftsTheCurve) {
    const DraftGear loose = gear(100, 2, 20, 5, 1000, 0.5);  // HCS2 = 0.5 + 0.5 = 1
    const CouplerForce inside = horizontal_coupler_force(-0.8, 0.0, loose, loose, false);
    EXPECT_EQ(inside.force_kips, 0.0);
    EXPECT_EQ(inside.x1_in, 0.0);
    EXPECT_EQ(inside.x2_in, 0.0);
    // xc = -2: 1 in past the slack: as xc = -1 without slack.
    EXPECT_NEAR(horizontal_coupler_force(-2.0, 0.0, loose, loose, false).force_kips, -50.0, tol);
}

TEST(TrainHcf, UncoupledImpactedEndCarriesNoTension) {
    EXPECT_EQ(horizontal_coupler_force(1.0, 0.0, a, a, true).force_kips, 0.0);
    EXPECT_NEAR(horizontal_coupler_force(-1.0, 0.0, a, a, true).force_kips, -50.0, tol);
}

TruckSpring spring(double friction = 0, TruckFriction kind = TruckFriction::coulomb) {
    // Figure 8 tank car: TVK 90, BK 1500, TST 2.5, Y0 = -218.4 / 180.
    return TruckSpring{90, 1500, 2.5, friction, kind, -218.4 / 180.0};
}

TEST(TrainTruck, StaticLoadIsHalfTheCarWeight) {
    const TruckForce f = truck_vertical_force(0, 0, 0, 0, 354, spring());
    EXPECT_NEAR(f.force_kips, 109.2, 1e-9);  // Figure 9: 109.19998 (single precision)
    EXPECT_FALSE(f.lifted);
}

TEST(TrainTruck, PitchLoadsOneTruckAndUnloadsTheOther) {
    // theta = 0.01, B = 40: front plate +0.4 in: 90 * (1.21333 - 0.4) = 73.2; rear 90 * 1.61333 = 145.2.
    EXPECT_NEAR(truck_vertical_force(0, 0.01, 0, 0, 40, spring()).force_kips, 73.2, 1e-9);
    const TruckForce rear = truck_vertical_force(0, 0.01, 0, 0, -40, spring());
    EXPECT_NEAR(rear.force_kips, 145.2, 1e-9);
    EXPECT_NEAR(rear.plate_displacement_in, -0.4, 1e-12);
}

TEST(TrainTruck, BottomingSwitchesToTheBolsterRate) {
    // y = -2: compression 3.21333 > 2.5: 90 * 2.5 + 1500 * 0.71333 = 225 + 1070 = 1295.
    EXPECT_NEAR(truck_vertical_force(-2, 0, 0, 0, 354, spring()).force_kips, 225 + 1500 * (3.213333333333333 - 2.5),
                1e-9);
    EXPECT_NEAR(truck_vertical_force(-2, 0, 0, 0, 354, spring()).force_kips, 1295.0, 1e-6);
}

TEST(TrainTruck, LiftOffAndSeparation) {
    const TruckForce lifted = truck_vertical_force(1.5, 0, 0, 0, 354, spring());  // 1.5 - 1.2133 >= 0
    EXPECT_EQ(lifted.force_kips, 0.0);
    EXPECT_TRUE(lifted.lifted);
    EXPECT_FALSE(lifted.separated);
    const TruckForce gone = truck_vertical_force(11.3, 0, 0, 0, 354, spring());  // 10.087 >= PL = 10
    EXPECT_TRUE(gone.separated);
    EXPECT_EQ(gone.force_kips, 0.0);
}

TEST(TrainTruck, CoulombFrictionOpposesTheSpringVelocity) {
    EXPECT_NEAR(truck_vertical_force(0, 0, -1, 0, 354, spring(5)).force_kips, 114.2, 1e-9);  // moving down
    EXPECT_NEAR(truck_vertical_force(0, 0, 1, 0, 354, spring(5)).force_kips, 104.2, 1e-9);   // moving up
    EXPECT_NEAR(truck_vertical_force(0, 0, 0, 0, 354, spring(5)).force_kips, 109.2, 1e-9);   // at rest
    // Velocity of the plate includes the pitch rate: dy + B dtheta = 0 - 354 * 0.01 < 0 at the rear.
    EXPECT_NEAR(truck_vertical_force(0, 0, 0, 0.01, -354, spring(5)).force_kips, 114.2, 1e-9);
}

TEST(TrainTruck, ViscousFriction) {
    // -TF * DA = -2 * (-1.5) = +3.
    EXPECT_NEAR(truck_vertical_force(0, 0, -1.5, 0, 354, spring(2, TruckFriction::viscous)).force_kips, 112.2, 1e-9);
}

const VerticalCouplerPair pair{0.2, 75, 50, 1.0, 1.2};  // VE = CD / (1/75 + 1/50) = 30 CD

TEST(TrainCvfs, WithinTheSlackNoForce) {
    const VerticalCoupler v = vertical_coupler_force(1.0, 0.0, 0.0, -100, pair);  // SP = 1.0 <= 1.2
    EXPECT_EQ(v.force_kips, 0.0);
    EXPECT_EQ(v.offset_in, 0.0);
}

TEST(TrainCvfs, FrictionHoldsTheCouplerFaces) {
    // SP = 2.2 >= 0: slack VCS(I+1) = 1.2, CD = 1, VE = 30 <= VF = 0.2 * 200 = 40: V = 30, no slip.
    const VerticalCoupler v = vertical_coupler_force(2.7, 0.5, 0.0, -200, pair);
    EXPECT_NEAR(v.force_kips, 30.0, tol);
    EXPECT_EQ(v.offset_in, 0.0);
}

TEST(TrainCvfs, FacesSlipWhenTheElasticForceExceedsFriction) {
    // VF = 0.2 * 100 = 20 < VE = 30: V = 20, CE = 1 * 20/30, new slip base 0.5 + (1 - 2/3).
    const VerticalCoupler v = vertical_coupler_force(2.7, 0.0, 0.5, 100, pair);
    EXPECT_NEAR(v.force_kips, 20.0, tol);
    EXPECT_NEAR(v.offset_in, 0.5 + 1.0 / 3.0, tol);
    EXPECT_FALSE(v.disengaged);
}

TEST(TrainCvfs, NegativeOffsetUsesTheFrontSlackAndDisengagesPastTheCouplerHeight) {
    // SP = -12.7 - (-10.5) = -2.2 < 0: slack VCS(I) = 1.0, CD = 1.2; no horizontal force: VF = 0, so
    // the faces slip all the way: V = 0, slip base -10.5 - 1.2 = -11.7, |SP| > CH = 11: disengaged.
    const VerticalCoupler v = vertical_coupler_force(-12.7, 0.0, -10.5, 0.0, pair);
    EXPECT_EQ(v.force_kips, 0.0);
    EXPECT_NEAR(v.offset_in, -11.7, tol);
    EXPECT_TRUE(v.disengaged);
}

const RidingMass lading{0.01, 250, 132.9};  // RLF, RLK, WL of Figure 8: FFM = 0.01 * 132.9 = 1.329

TEST(TrainHforce, StuckLadingFollowsTheBody) {
    // Relative speed 0, body decelerating at -1 in/s^2: inertia 132.9/386.4 = 0.34394 < 1.329: stuck,
    // F = -FA = WL/g * a = -0.34394.
    const RidingForce f = riding_mass_force(-1.0, -200, -200, 0, 0, 132.9, lading);
    EXPECT_TRUE(f.stuck);
    EXPECT_NEAR(f.force_kips, -132.9 / 386.4, tol);
}

TEST(TrainHforce, StuckTestSlipsWhenFrictionCannotHold) {
    // Body at -1 g: FA = 132.9 > 1.329: slip, FF = -FFM (FA > 0), F = 0 - 1.329.
    const RidingForce f = riding_mass_force(-386.4, -200, -200, 0, 0, 132.9, lading);
    EXPECT_FALSE(f.stuck);
    EXPECT_NEAR(f.force_kips, -1.329, tol);
}

TEST(TrainHforce, SlidingFrictionOpposesTheRelativeVelocity) {
    // Lading faster toward -x than the body: FF = +FFM; spring 250 * 0.01 = 2.5: F = 3.829.
    EXPECT_NEAR(riding_mass_force(0, -200, -211.2, 0.01, 0.0, 132.9, lading).force_kips, 3.829, tol);
    // Lading slower: FF = -FFM.
    EXPECT_NEAR(riding_mass_force(0, -211.2, -200, 0.0, 0.0, 132.9, lading).force_kips, -1.329, tol);
}

TEST(TrainHforce, SpringHeldByFriction) {
    // Stuck, no acceleration, 0.001 in spring: FE = 0.25 < 1.329: FF = -0.25, net 0.
    const RidingForce f = riding_mass_force(0, -5, -5, 0.001, 0.0, 132.9, lading);
    EXPECT_TRUE(f.stuck);
    EXPECT_NEAR(f.force_kips, 0.0, tol);
}

TEST(TrainHforce, NoMassNoForce) {
    EXPECT_EQ(riding_mass_force(-386.4, 0, 5, 1, 0, 0, RidingMass{0.01, 250, 0.0}).force_kips, 0.0);
}

}  // namespace
