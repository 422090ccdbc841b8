// MOVEB keeps every loaded wheel on its hub profile and advances the CG by STEP; the bogie-limit
// state machine keeps free beams inside their limits; the spridler substitution and the trailer.
#include <cmath>

#include <gtest/gtest.h>

#include "models/obstacle/crossing.hpp"
#include "models/obstacle/moveb.hpp"
#include "test_support.hpp"

namespace so = sweep::models::obstacle;

namespace {

// Tight MOVEB settings: sum ELEV^2 <= 1e-14 in^2, so wheels sit on their profiles to 1e-7 in.
so::EqsolSettings tight() { return {1e-7, 100.0, 1e-14, 2000}; }

struct Walk {
    int steps = 0, limited = 0, substituted = 0;
};

// Walks the vehicle across the obstacle with MOVEB alone and checks every position.
Walk walk(const so::VehicleInput& in, double height, double angle, double width) {
    const so::Vehicle v = so::preprocess(in);
    so::Options o;
    o.tolerance = so::ToleranceMode::tight;
    const so::Geometry g = so::obgeom(v, {angle > 180.0 ? -height : height, angle, width}, 0.0);
    so::State s = so::initial_position(v, g, o);
    Walk w;
    while (s.x_wheel[0][0] <= g.hub[0].hx[9] && w.steps < 5000) {
        const double x0 = s.x_cg[0], z0 = s.z_cg[0];
        const so::MovebResult m = so::moveb(v, g, s, 0.0, o, tight());
        ++w.steps;
        EXPECT_LE(m.ssq, 1e-12) << "step " << w.steps;
        EXPECT_NEAR(std::hypot(s.x_cg[0] - x0, s.z_cg[0] - z0), g.step_in, 1e-6) << "step " << w.steps;
        EXPECT_GT(s.x_cg[0], x0);
        for (int i = 0; i < 2; ++i) {
            const so::BogieState nw = s.nw[i];
            if (nw == so::BogieState::spridler) {
                ++w.substituted;
                EXPECT_NEAR(so::wheel3(g.hub[i], s.x_support[i], s.z_support[i]).elevation_in, 0.0, 1e-6);
                continue;
            }
            if (!v.bogie[i]) {
                EXPECT_NEAR(so::wheel3(g.hub[i], s.x_wheel[i][0], s.z_wheel[i][0]).elevation_in, 0.0, 1e-6)
                    << "support " << i << " step " << w.steps;
                continue;
            }
            if (nw != so::BogieState::both) ++w.limited;
            for (int j = 0; j < 2; ++j) {
                const bool loaded = nw == so::BogieState::both || (j == 0) == (nw == so::BogieState::front_only);
                if (!loaded) continue;
                EXPECT_NEAR(so::wheel3(g.hub[i], s.x_wheel[i][j], s.z_wheel[i][j]).elevation_in, 0.0, 1e-6)
                    << "support " << i << " wheel " << j << " step " << w.steps;
            }
            if (nw == so::BogieState::both) {
                EXPECT_LT(s.beam[i], v.limit_up_rad[i]);
                EXPECT_GT(s.beam[i], v.limit_down_rad[i]);
                // the beam's wheels are b apart about the pivot
                EXPECT_NEAR(std::hypot(s.x_wheel[i][0] - s.x_wheel[i][1], s.z_wheel[i][0] - s.z_wheel[i][1]),
                            v.bogie_width_in[i], 1e-9);
            } else {
                EXPECT_DOUBLE_EQ(s.beam[i], nw == so::BogieState::front_only ? v.limit_up_rad[i] : v.limit_down_rad[i]);
            }
        }
        // the hitch follows the prime mover rigidly
        EXPECT_NEAR(std::hypot(s.x_hitch - s.x_cg[0], s.z_hitch - s.z_cg[0]), v.cg_to_hitch.r, 1e-9);
    }
    EXPECT_LT(w.steps, 5000);
    return w;
}

}  // namespace

TEST(Moveb, SingleWheelsStayOnTheirProfilesOverAMound) {
    const Walk w = walk(obstacle_test::vehicle_input("m151"), 15.75, 142.0, 29.88);
    EXPECT_GT(w.steps, 20);
}

TEST(Moveb, SingleWheelsStayOnTheirProfilesThroughADitch) {
    walk(obstacle_test::vehicle_input("m151"), 15.75, 218.0, 29.88);
}

TEST(Moveb, BogiesReachTheirLimitsAndStayOnTheirProfiles) {
    const Walk w = walk(obstacle_test::vehicle_input("m60a1"), 33.46, 112.0, 29.88);
    EXPECT_GT(w.limited, 0);  // a 68 deg, 33 in face puts the bogies on their limits
}

TEST(Moveb, TrackedVehicleThroughADitch) {
    walk(obstacle_test::vehicle_input("m60a1"), 33.46, 218.0, 141.6);
}

TEST(Moveb, TheSpridlerReplacesAnInterferingSupport) {
    // a tall steep mound: the front idler (52 in ahead of the front road wheel, carried 35 in higher by
    // the 50 in hub radius) hits the 68 deg face before the front bogie can climb it
    so::VehicleInput in = obstacle_test::vehicle_input("m60a1");
    const Walk w = walk(in, 60.0, 112.0, 141.6);
    EXPECT_GT(w.substituted, 0);
}

TEST(Moveb, TrailerFollowsOnItsProfile) {
    so::VehicleInput in = obstacle_test::simple_wheeled();
    so::TrailerInput t;
    t.tongue_weight_lb = 150.0;
    t.cg_height_in = 20.0;
    t.support = {"trailer axle", -60.0, 12.0, 600.0, std::nullopt, {false, false}, {true, false}};
    t.bottom_profile = {{-10.0, 15.0}, {-90.0, 15.0}};
    in.trailer = t;
    const so::Vehicle v = so::preprocess(in);
    so::Options o;
    o.wheel2_halvings = 50;
    const so::Geometry g = so::obgeom(v, {15.75, 142.0, 29.88}, 0.0);
    so::State s = so::initial_position(v, g, o);
    for (int n = 0; n < 200 && s.x_wheel[0][0] <= g.hub[0].hx[9]; ++n) {
        so::moveb(v, g, s, 0.0, o, tight());
        // the trailer axle is on hub profile 3 at its polar distance behind the hitch
        EXPECT_NEAR(so::wheel3(g.hub[2], s.x_support[2], s.z_support[2]).elevation_in, 0.0, 1e-6) << n;
        EXPECT_NEAR(std::hypot(s.x_support[2] - s.x_hitch, s.z_support[2] - s.z_hitch), v.to_support[2].r, 1e-6) << n;
    }
}
