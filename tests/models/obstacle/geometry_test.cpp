// OBGEOM and WHEEL3/WHEEL1/WHEEL2 against the geometry: every hub-profile case of Figures II.A.3/4,
// hub points at distance R from the obstacle, continuity at the case boundaries, rotation, STEP.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "models/obstacle/geometry.hpp"
#include "test_support.hpp"

namespace so = sweep::models::obstacle;

namespace {

constexpr double pi = 3.14159265358979323846;

double segment_distance(double px, double pz, double ax, double az, double bx, double bz) {
    const double dx = bx - ax, dz = bz - az, l2 = dx * dx + dz * dz;
    const double t = l2 == 0.0 ? 0.0 : std::clamp(((px - ax) * dx + (pz - az) * dz) / l2, 0.0, 1.0);
    return std::hypot(px - ax - t * dx, pz - az - t * dz);
}

// Distance from a point to the obstacle polyline, its end elements extended far beyond the ends.
double obstacle_distance(const so::Geometry& g, double x, double z) {
    double d = 1e300;
    for (int i = 0; i < so::elements; ++i) {
        double ax = g.ox[i], az = g.oz[i], bx = g.ox[i + 1], bz = g.oz[i + 1];
        const double len = std::hypot(bx - ax, bz - az);
        if (i == 0) { ax -= 1e4 * (bx - ax) / len; az -= 1e4 * (bz - az) / len; }
        if (i == so::elements - 1) { bx += 1e4 * (bx - ax) / len; bz += 1e4 * (bz - az) / len; }
        d = std::min(d, segment_distance(x, z, ax, az, bx, bz));
    }
    return d;
}

so::Geometry geometry(double height, double angle, double width, double slope = 0.0, bool bottom_check = false) {
    const so::Vehicle v = so::preprocess(obstacle_test::simple_wheeled());
    so::Obstacle ob{angle > 180.0 ? -height : height, angle, width};
    return so::obgeom(v, ob, slope, {bottom_check, true});
}

struct Case {
    double height, angle, width;
    so::HubCase expected;
};

// One obstacle per hub-profile case for the R = 14 in wheel of simple_wheeled().
const Case cases[] = {
    {15.75, 142.0, 29.88, so::HubCase::mound_climb},    // M-A: 38 deg face, h > R(1 - cos)
    {3.15, 112.0, 5.88, so::HubCase::mound_low},        // M-B: h = 3.15 < R(1 - cos 68 deg) = 8.76
    {3.15, 248.0, 5.88, so::HubCase::ditch_span},       // D1: opening 8.4 in < 2 R sin 68 deg
    {0.5, 196.0, 100.0, so::HubCase::ditch_edge_bottom},// D2: R cos 16 deg <= R - depth
    {33.46, 218.0, 5.88, so::HubCase::ditch_wedge},     // D3: bottom 5.88 < 2 R tan 19 deg
    {33.46, 218.0, 29.88, so::HubCase::ditch_normal},   // D4
    {15.75, 180.0, 29.88, so::HubCase::flat},           // 180 deg: flat ground (E1)
};

}  // namespace

TEST(Obgeom, EveryCaseIsReached) {
    for (const Case& c : cases) {
        const so::Geometry g = geometry(c.height, c.angle, c.width);
        EXPECT_EQ(g.hub[0].hub_case, c.expected) << c.height << " in, " << c.angle << " deg, " << c.width << " in";
    }
}

// Every hub breakpoint and every point along every element is exactly R from the obstacle: the hub
// profile is the path of the wheel centre. 1e-9 in: the constructions are exact up to rounding.
TEST(Obgeom, HubProfileIsAtDistanceRFromTheObstacle) {
    for (const Case& c : cases) {
        const so::Geometry g = geometry(c.height, c.angle, c.width);
        const so::HubProfile& hub = g.hub[0];
        for (int i = 0; i < so::breakpoints; ++i)
            EXPECT_NEAR(obstacle_distance(g, hub.hx[i], hub.hz[i]), hub.radius_in, 1e-9)
                << "case " << static_cast<int>(c.expected) << " hub point " << i + 1;
        for (int e = 0; e < so::elements; ++e) {
            if (hub.kind[e] == so::ElemKind::point) continue;
            for (double t : {0.1, 0.37, 0.5, 0.81}) {
                const double x = hub.hx[e] + t * (hub.hx[e + 1] - hub.hx[e]);
                const so::Elevation el = so::wheel3(hub, x, 0.0);
                EXPECT_EQ(el.element, e);
                EXPECT_NEAR(obstacle_distance(g, x, el.profile_z_in), hub.radius_in, 1e-9)
                    << "case " << static_cast<int>(c.expected) << " element " << e + 1 << " t " << t;
            }
        }
    }
}

TEST(Obgeom, ElementKindsFollowTheCaseTables) {
    using K = so::ElemKind;
    const auto kinds = [](const so::Geometry& g) { return g.hub[0].kind; };
    EXPECT_EQ(kinds(geometry(15.75, 142.0, 29.88)),
              (std::array<K, 9>{K::line, K::point, K::line, K::arc, K::line, K::arc, K::line, K::point, K::line}));
    EXPECT_EQ(kinds(geometry(3.15, 112.0, 5.88)),
              (std::array<K, 9>{K::line, K::point, K::point, K::arc, K::line, K::arc, K::point, K::point, K::line}));
    EXPECT_EQ(kinds(geometry(3.15, 248.0, 5.88)),
              (std::array<K, 9>{K::line, K::arc, K::point, K::point, K::point, K::point, K::point, K::arc, K::line}));
    EXPECT_EQ(kinds(geometry(0.5, 196.0, 100.0)),
              (std::array<K, 9>{K::line, K::arc, K::point, K::point, K::line, K::point, K::point, K::arc, K::line}));
    EXPECT_EQ(kinds(geometry(33.46, 218.0, 5.88)),
              (std::array<K, 9>{K::line, K::arc, K::line, K::point, K::point, K::point, K::line, K::arc, K::line}));
    EXPECT_EQ(kinds(geometry(33.46, 218.0, 29.88)),
              (std::array<K, 9>{K::line, K::arc, K::line, K::point, K::line, K::point, K::line, K::arc, K::line}));
    // E8: a triangular mound has a point element on top, both arcs about the same corner
    EXPECT_EQ(geometry(15.75, 142.0, 0.0).hub[0].kind[4], K::point);
}

// Continuity at the case boundaries: just either side of a boundary the hub points agree to the
// size of the step across it (the parameter moves by 1e-7 relative; points must agree to 1e-5 in).
namespace {

template <class Make>
void expect_continuous(Make make, double lo, double hi) {
    const so::HubCase a = make(lo).hub[0].hub_case, b = make(hi).hub[0].hub_case;
    ASSERT_NE(a, b);
    for (int n = 0; n < 200 && hi - lo > 1e-9 * std::fabs(hi); ++n) {
        const double mid = 0.5 * (lo + hi);
        (make(mid).hub[0].hub_case == a ? lo : hi) = mid;
    }
    const so::Geometry ga = make(lo), gb = make(hi);
    for (int i = 0; i < so::breakpoints; ++i) {
        EXPECT_NEAR(ga.hub[0].hx[i], gb.hub[0].hx[i], 1e-5) << "hub point " << i + 1 << " at " << lo;
        EXPECT_NEAR(ga.hub[0].hz[i], gb.hub[0].hz[i], 1e-5) << "hub point " << i + 1 << " at " << lo;
    }
}

}  // namespace

TEST(Obgeom, ContinuousAtTheMoundBoundary) {  // M-A <-> M-B at h = R (1 - cos theta)
    expect_continuous([](double h) { return geometry(h, 112.0, 5.88); }, 1.0, 15.0);
    // the face segment 3-4 has zero length there
    const double h = 14.0 * (1.0 - std::cos(68.0 * pi / 180.0));
    EXPECT_NEAR(geometry(h * (1 + 1e-12), 112.0, 5.88).hub[0].length[2], 0.0, 1e-5);
}

TEST(Obgeom, ContinuousAtTheDitchBoundaries) {
    // D1 -> D3 -> D4 as the ditch widens (38 deg walls, 33.46 in deep), width as the parameter
    expect_continuous([](double w) { return geometry(33.46, 218.0, w); }, 5.88, 29.88);  // D3 -> D4
    expect_continuous([](double w) { return geometry(33.46, 248.0, w); }, 0.0, 29.88);   // D1/D3 -> D4
    // D2 <-> D4 as the depth grows past R (1 - cos theta')
    expect_continuous([](double d) { return geometry(d, 196.0, 100.0); }, 0.2, 3.0);
    // D1 -> D2 on a shallow ditch: continuous only with the E2 bottom check (fixed mode)
    expect_continuous([](double w) { return geometry(3.15, 248.0, w, 0.0, true); }, 0.0, 40.0);
}

// E2, kept on purpose in legacy mode: case D1 does not test for the bottom, so a wheel spanning a
// shallow steep ditch sinks below the physically possible path (R + h above the bottom).
TEST(Obgeom, LegacyCaseD1IgnoresTheDitchBottom) {
    const so::Geometry legacy = geometry(3.15, 248.0, 23.0);       // opening 25.5 in, sag 9.9 in > 3.15
    ASSERT_EQ(legacy.hub[0].hub_case, so::HubCase::ditch_span);
    EXPECT_LT(legacy.hub[0].hz[4], 14.0 - 3.15 - 1.0);
    const so::Geometry fixed = geometry(3.15, 248.0, 23.0, 0.0, true);
    EXPECT_EQ(fixed.hub[0].hub_case, so::HubCase::ditch_edge_bottom);
    EXPECT_NEAR(fixed.hub[0].hz[4], 14.0 - 3.15, 1e-12);
    for (int i = 0; i < so::breakpoints; ++i)
        EXPECT_NEAR(obstacle_distance(fixed, fixed.hub[0].hx[i], fixed.hub[0].hz[i]), 14.0, 1e-9);
}

// Rotation by the predominant slope commutes with the disk offset: rotated hub points are the
// slope-0 hub points rotated (1e-9 in: rounding; no angle snap fires for these points).
TEST(Obgeom, RotationByTheSlope) {
    const double slope = std::atan(0.1);
    const so::Geometry g0 = geometry(15.75, 142.0, 29.88), g1 = geometry(15.75, 142.0, 29.88, slope);
    for (int i = 0; i < so::breakpoints; ++i) {
        const double x = g0.hub[0].hx[i], z = g0.hub[0].hz[i];
        EXPECT_NEAR(g1.hub[0].hx[i], x * std::cos(slope) - z * std::sin(slope), 1e-9);
        EXPECT_NEAR(g1.hub[0].hz[i], x * std::sin(slope) + z * std::cos(slope), 1e-9);
        EXPECT_NEAR(obstacle_distance(g1, g1.hub[0].hx[i], g1.hub[0].hz[i]), 14.0, 1e-9);
    }
    EXPECT_NEAR(g1.oa[0], slope, 1e-15);
    EXPECT_NEAR(g1.oa[2], slope + 38.0 * pi / 180.0, 1e-12);
}

TEST(Obgeom, StepIs49PercentOfTheShortestHubElementOrOneInch) {
    for (const Case& c : cases) {
        const so::Geometry g = geometry(c.height, c.angle, c.width);
        double shortest = 1000.0;
        for (int k = 0; k < 2; ++k)
            for (double len : g.hub[k].length)
                if (len > 0.0) shortest = std::min(shortest, len);
        EXPECT_DOUBLE_EQ(g.step_in, std::max(0.49 * shortest, 1.0));
    }
    // 3.15 in, 142 deg mound: the arcs are the shortest elements
    const so::Geometry g = geometry(3.15, 142.0, 5.88);
    EXPECT_GE(g.step_in, 1.0);
}

TEST(Wheel1, SlopeUnderTheWheel) {
    const so::Geometry g = geometry(15.75, 142.0, 29.88);
    const so::HubProfile& hub = g.hub[0];
    EXPECT_DOUBLE_EQ(so::wheel1(hub, g, 0, hub.hx[0], hub.hz[0]), 0.0);                // approach
    EXPECT_NEAR(so::wheel1(hub, g, 2, hub.hx[2], hub.hz[2]), 38.0 * pi / 180.0, 1e-12); // face
    EXPECT_NEAR(so::wheel1(hub, g, 3, hub.hx[4], hub.hz[4]), 0.0, 1e-12);               // arc top: level
    EXPECT_NEAR(so::wheel1(hub, g, 6, hub.hx[6], hub.hz[6]), -38.0 * pi / 180.0, 1e-12);
}

// WHEEL2 puts the point on the hub profile at the requested distance behind the given point.
TEST(Wheel2, PointOnTheProfileAtTheDistance) {
    const so::Geometry g = geometry(15.75, 142.0, 29.88);
    const so::HubProfile& hub = g.hub[0];
    struct { double x, z, r; } probes[] = {{0.0, 40.0, 50.0}, {30.0, 40.0, 25.0}, {60.0, 45.0, 20.0}, {100.0, 30.0, 30.0}};
    for (const auto& p : probes) {
        const so::Placement q = so::wheel2(hub, g, 8, p.r, p.x, p.z, 50);
        EXPECT_LT(q.x_in, p.x);
        EXPECT_NEAR(std::hypot(q.x_in - p.x, q.z_in - p.z), p.r, 1e-6);
        EXPECT_NEAR(so::wheel3(hub, q.x_in, q.z_in).elevation_in, 0.0, 1e-6);
    }
}
