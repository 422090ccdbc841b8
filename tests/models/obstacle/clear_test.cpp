// CLEAR on hand-built profiles: the minimum vertical clearance and where it occurs (IDX encoding:
// N obstacle point, 10000 N unit-1 bottom point, 1111 hitch).
#include <cmath>

#include <gtest/gtest.h>

#include "models/obstacle/clear.hpp"
#include "test_support.hpp"

namespace so = sweep::models::obstacle;

namespace {

struct Fixture {
    so::Vehicle vehicle;
    so::Geometry geometry;
    so::State state;
};

Fixture level_over(double height, double angle, double width, double x_hitch,
                   std::vector<so::ProfilePoint> bottom = {{120.0, 10.0}, {0.0, 10.0}}) {
    so::VehicleInput in = obstacle_test::simple_wheeled();
    in.bottom_profile = std::move(bottom);
    Fixture f;
    f.vehicle = so::preprocess(in, {false});
    f.geometry = so::obgeom(f.vehicle, {angle > 180.0 ? -height : height, angle, width}, 0.0);
    f.state.x_hitch = x_hitch;
    f.state.z_hitch = in.hitch_height_in;  // at rest: the hitch at its height above flat ground
    return f;
}

}  // namespace

TEST(Clear, FlatGroundGivesTheLowestBottomPoint) {
    Fixture f = level_over(0.0, 180.0, 0.0, -30.0);
    const so::Clearance c = so::clear(f.vehicle, f.geometry, f.state);
    EXPECT_NEAR(c.clearance_in, 10.0, 1e-12);
    EXPECT_NE(c.where, 1111);  // a tie between obstacle and bottom points (rounding decides), never the hitch
}

TEST(Clear, MoundUnderTheBellyIsFoundAtTheObstacleCorner) {
    // 3.15 in, 38 deg mound with corners 4..7 at x 4.03..9.91 in, vehicle from x -30 to 90 in
    Fixture f = level_over(3.15, 142.0, 5.88, -30.0);
    const so::Clearance c = so::clear(f.vehicle, f.geometry, f.state);
    EXPECT_NEAR(c.clearance_in, 10.0 - 3.15, 1e-12);
    EXPECT_EQ(c.where, 4);  // obstacle breakpoint 4, the first top corner
}

TEST(Clear, ABottomPointInsideTheObstacleIsInterference) {
    // the second bottom point (x 60 in forward of the hitch, 2 in high) sits over the 15.75 in plateau
    Fixture f = level_over(15.75, 142.0, 60.0, -10.0, {{120.0, 10.0}, {60.0, 2.0}, {0.0, 10.0}});
    const so::Clearance c = so::clear(f.vehicle, f.geometry, f.state);
    EXPECT_NEAR(c.clearance_in, 2.0 - 15.75, 1e-12);
    EXPECT_EQ(c.where, 20000);
}

TEST(Clear, TheHitchCounts) {
    Fixture f = level_over(0.0, 180.0, 0.0, -30.0, {{120.0, 20.0}, {0.0, 20.0}});
    const so::Clearance c = so::clear(f.vehicle, f.geometry, f.state);
    EXPECT_NEAR(c.clearance_in, 18.0, 1e-12);
    EXPECT_EQ(c.where, 1111);
}

TEST(Clear, PitchRotatesTheProfileAboutTheHitch) {
    Fixture f = level_over(0.0, 180.0, 0.0, -30.0);
    f.state.pitch[0] = 0.1;  // nose up: the rear bottom point (8 in below the hitch) is lowest
    const so::Clearance c = so::clear(f.vehicle, f.geometry, f.state);
    EXPECT_NEAR(c.clearance_in, 18.0 - 8.0 * std::cos(0.1), 1e-12);
    EXPECT_EQ(c.where, 20000);
}

TEST(Clear, ObstacleHeightExtrapolatesTheEndElements) {
    Fixture f = level_over(3.15, 142.0, 5.88, 0.0);
    EXPECT_NEAR(so::obstacle_height(f.geometry, -1e4), 0.0, 1e-9);  // rounding of the polar rotation
    EXPECT_NEAR(so::obstacle_height(f.geometry, 7.0), 3.15, 1e-12);
    EXPECT_NEAR(so::obstacle_height(f.geometry, 2.0), 2.0 * std::tan(38.0 * 3.14159265358979323846 / 180.0), 1e-12);
    EXPECT_NEAR(so::obstacle_height(f.geometry, 1e4), 0.0, 1e-9);
}
