// NRMM's trilinear interpolation: exact at nodes, linear between, clamped outside, a hand case.
#include <gtest/gtest.h>

#include "models/obstacle/table/interpolation.hpp"
#include "sweep/error.hpp"
#include "sweep/units.hpp"
#include "table_text.hpp"

namespace sweep::models::obstacle::table {
namespace {

// --angle is OBAA in degrees; the table's AVALS are radians.
ObstacleQuery at(double h, double a_rad, double w) { return {h, a_rad * units::rad_to_deg, w}; }

// Degrees -> radians -> the bracket weight costs a few ulps; values are O(100..600).
constexpr double round_off = 1e-9;

TEST(Interpolation, ExactAtEveryGridNode) {
    const LegacyTable t = parse_nrmm_table(test::small_table(), "t.txt");
    for (std::size_t ih = 0; ih < 2; ++ih) for (std::size_t ia = 0; ia < 2; ++ia) for (std::size_t iw = 0; iw < 2; ++iw) {
        const auto v = interpolate(t, at(t.heights_in[ih], t.angles_rad[ia], t.widths_in[iw]), "t.txt");
        EXPECT_NEAR(v.min_clearance_in, t.node(ih, ia, iw).min_clearance_in, round_off);
        EXPECT_NEAR(v.max_force_lb, t.node(ih, ia, iw).max_force_lb, round_off);
        EXPECT_EQ(v.mean_force_lb, 7.0);
        EXPECT_TRUE(v.warnings.empty());
    }
}

TEST(Interpolation, HeightAndWidthNodesAreExactToTheBit) {
    // No angle round trip: the height/width weights are exactly 0 or 1 at nodes.
    const LegacyTable t = parse_nrmm_table(test::small_table(), "t.txt");
    const ObstacleQuery q{20.0, 2.0 * units::rad_to_deg, 100.0};
    EXPECT_EQ(interpolate(t, q, "t.txt").min_clearance_in, 32.0);
}

TEST(Interpolation, LinearBetweenNodes) {
    // FOOMAX = 100 + 10 h + 50 a + 2 w is linear: trilinear interpolation must reproduce it anywhere.
    const LegacyTable t = parse_nrmm_table(test::small_table(), "t.txt");
    for (double h : {10.0, 12.5, 17.0, 20.0}) for (double a : {2.0, 2.3, 2.9}) for (double w : {0.0, 33.0, 99.0}) {
        EXPECT_NEAR(interpolate(t, at(h, a, w), "t.txt").max_force_lb, 100 + 10 * h + 50 * a + 2 * w, round_off);
    }
    // Half way along one edge: the mean of the two nodes.
    EXPECT_NEAR(interpolate(t, at(15.0, 2.0, 0.0), "t.txt").min_clearance_in, 1.5, round_off);
}

TEST(Interpolation, HandComputedTrilinearCase) {
    // h = 12.5 (t_h = 0.25), a = 2.6 rad (t_a = 0.6), w = 10 (t_w = 0.1); CLRMIN corners are
    // (1|2)*(1|4)*(1|16), so the sum of the eight weighted corners factorises:
    //   (0.75 + 0.25*2) * (0.4 + 0.6*4) * (0.9 + 0.1*16) = 1.25 * 2.8 * 2.5 = 8.75
    // and term by term 0.27 + 0.18 + 1.62 + 1.08 + 0.48 + 0.32 + 2.88 + 1.92 = 8.75.
    const LegacyTable t = parse_nrmm_table(test::small_table(), "t.txt");
    const auto v = interpolate(t, at(12.5, 2.6, 10.0), "t.txt");
    EXPECT_NEAR(v.min_clearance_in, 8.75, round_off);
    EXPECT_NEAR(v.max_force_lb, 100 + 125 + 130 + 20, round_off);
}

TEST(Interpolation, ClampedOutsideTheGridWithAWarning) {
    const LegacyTable t = parse_nrmm_table(test::small_table(), "t.txt");
    const auto v = interpolate(t, at(50.0, 2.0, -5.0), "t.txt");
    EXPECT_NEAR(v.min_clearance_in, 2.0, round_off);  // node (h = 20, a = 2, w = 0)
    ASSERT_EQ(v.warnings.size(), 2u);
    EXPECT_EQ(v.warnings[0], "height 50.00 in is outside the table (10.00 to 20.00 in): clamped to 20.00 in");
    EXPECT_EQ(v.warnings[1], "width -5.00 in is outside the table (0.00 to 100.00 in): clamped to 0.00 in");

    const auto angle = interpolate(t, ObstacleQuery{10.0, 200.0, 0.0}, "t.txt");
    EXPECT_NEAR(angle.min_clearance_in, 4.0, round_off);  // clamped to a = 3 rad
    ASSERT_EQ(angle.warnings.size(), 1u);
    EXPECT_EQ(angle.warnings[0], "angle 200.00 deg is outside the table (114.59 to 171.89 deg): clamped to 171.89 deg");

    // Within the printed resolution (0.005) of the edge: clamped silently.
    const auto close = interpolate(t, at(20.004, 2.0, 100.0), "t.txt");
    EXPECT_NEAR(close.min_clearance_in, 32.0, round_off);
    EXPECT_TRUE(close.warnings.empty());
    EXPECT_EQ(interpolate(t, at(20.006, 2.0, 100.0), "t.txt").warnings.size(), 1u);
}

TEST(Interpolation, MissingCornerIsAnErrorOnlyWhenItIsNeeded) {
    const LegacyTable t = parse_nrmm_table(test::small_table(true), "t.txt");
    EXPECT_NEAR(interpolate(t, at(10.0, 2.5, 100.0), "t.txt").min_clearance_in, 40.0, round_off);  // ih = 0 only
    try {
        interpolate(t, at(15.0, 2.5, 50.0), "t.txt");
        FAIL() << "expected an error";
    } catch (const FileInputError& e) {
        EXPECT_STREQ(e.what(), "t.txt: line 17: no value at height 20.00 in, angle 3.00 rad, width 100.00 in (OBSTACLE "
                               "ANGLE-GRADE COMBINATION EXCEEDS VERTICAL): cannot interpolate there");
    }
}

TEST(Interpolation, WarnsAboutCornersFlaggedByEqsol) {
    const LegacyTable t = parse_nrmm_table(test::small_table(false, true), "t.txt");
    const auto v = interpolate(t, at(12.0, 2.0, 0.0), "t.txt");
    ASSERT_EQ(v.warnings.size(), 1u);
    EXPECT_EQ(v.warnings[0], "the table value at height 10.00 in, angle 2.00 rad, width 0.00 in (line 10) is flagged "
                             "EQSOL CANNOT SOLVE FORCE & MOMENT EQS.");
}

}  // namespace
}  // namespace sweep::models::obstacle::table
