// The profile generators (XBUMP, FBUMP) and the tire-contact moving average (PRFAVG).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "models/dymol/generated_profiles.hpp"
#include "models/dymol/input.hpp"
#include "models/dymol/profile_pipeline.hpp"
#include "test_support.hpp"

namespace {

using namespace sweep::models::dymol;

// The crossing of the 30 mph reference deck.
Crossing reference_crossing() {
    Crossing c;
    c.approach_length_in = 200, c.departure_length_in = 300, c.ramp_length_in = 36, c.exit_ramp_length_in = 36;
    c.gap_width_in = c.exit_gap_width_in = c.flangeway_width_in = c.exit_flangeway_width_in = 2.5;
    c.rail_top_width_in = c.exit_rail_top_width_in = 3, c.middle_length_in = 56;
    c.ramp_toe_step_in = c.exit_ramp_toe_step_in = 0.25, c.ramp_rise_in = c.exit_ramp_rise_in = 2.0;
    c.gap_depth_in = c.exit_gap_depth_in = 1.0, c.rail_height_in = c.exit_rail_height_in = 0.5;
    c.flangeway_depth_in = c.exit_flangeway_depth_in = 1.5;
    return c;
}

TEST(DymolProfile, CrossingSegments) {
    const Crossing c = reference_crossing();
    // Segment ends: 200 | 236 | 238.5 | 241.5 | 244 | 300 | 302.5 | 305.5 | 308 | 344
    EXPECT_EQ(crossing_height_in(c, 0.5), 0.0);
    EXPECT_EQ(crossing_height_in(c, 200.0), 0.0);                      // x <= A1
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 218.0), 0.25 + 2.0 / 36.0 * 18.0);  // ramp
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 236.0), 2.25);             // ramp closed at its top
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 236.5), 1.25);             // gap C1, depth CH1
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 238.5), 1.25);             // (a, b]
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 239.0), 2.75);             // rail T1, +TH1
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 242.0), 0.75);             // flangeway D1, -DH1
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 270.0), 2.25);             // middle EE
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 301.0), 0.75);             // flangeway D2
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 304.0), 2.75);             // rail T2
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 307.0), 1.25);             // gap C2
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 326.0), 2.25 - 2.0 / 36.0 * 18.0);  // second ramp
    EXPECT_DOUBLE_EQ(crossing_height_in(c, 400.0), 0.0);              // SM1+BH1-(BH2+SM2)
    Crossing lopsided = c;
    lopsided.exit_ramp_rise_in = 1.0;
    EXPECT_DOUBLE_EQ(crossing_height_in(lopsided, 400.0), 1.0);
}

TEST(DymolProfile, SineBumps) {
    Bumps b{200.0, 0.5, 36.0, 36.0, 4};
    EXPECT_EQ(bump_height_in(b, 199.5), 0.0);
    EXPECT_DOUBLE_EQ(bump_height_in(b, 209.0), 0.5 * std::sin(6.28318 * 9.0 / 36.0));  // the listing's 6.28318
    EXPECT_DOUBLE_EQ(bump_height_in(b, 236.0 + 27.0), 0.5 * std::sin(6.28318 * 27.0 / 36.0));
    EXPECT_EQ(bump_height_in(b, 236.0), 0.0);  // where two bumps touch the later one (sin 0) wins
    EXPECT_DOUBLE_EQ(bump_height_in(b, 344.0), 0.5 * std::sin(6.28318));  // end of the last bump
    EXPECT_EQ(bump_height_in(b, 344.5), 0.0);
    Bumps none = b;
    none.count = 0;
    EXPECT_EQ(bump_height_in(none, 209.0), 0.0);
}

TEST(DymolProfile, ContactPoints) {
    EXPECT_EQ(contact_points(0.5, 8.0), 17u);    // 8/0.5+1 = 17, odd
    EXPECT_EQ(contact_points(1.0, 8.0), 9u);
    EXPECT_EQ(contact_points(2.027, 8.0), 5u);   // INT(4.95) = 4, made odd
    EXPECT_EQ(contact_points(2.0, 8.0), 5u);
    EXPECT_EQ(contact_points(10.0, 8.0), 1u);
}

// Independent reference: the direct mean of the NTA points centred on k, raw where it does not fit.
std::vector<double> direct_mean(const std::vector<double>& raw, std::size_t nta) {
    const std::size_t half = nta / 2;
    std::vector<double> out(raw.size());
    for (std::size_t k = 0; k < raw.size(); ++k) {
        if (k < half || k + half >= raw.size()) {
            out[k] = raw[k];
            continue;
        }
        double sum = 0.0;
        for (std::size_t j = k - half; j <= k + half; ++j) sum += raw[j];
        out[k] = sum / static_cast<double>(nta);
    }
    return out;
}

TEST(DymolProfile, AverageOfReferenceCrossingMatchesDirectWindowedMean) {
    auto input = dymol_test::truck_input();
    input["profile"] = {{"spacing_in", 0.5}};
    input["crossing"] = {{"approach_length_in", 200}, {"departure_length_in", 300}, {"ramp_length_in", 36},
                         {"gap_width_in", 2.5}, {"flangeway_width_in", 2.5}, {"rail_top_width_in", 3},
                         {"middle_length_in", 56}, {"ramp_toe_step_in", 0.25}, {"ramp_rise_in", 2.0},
                         {"gap_depth_in", 1.0}, {"rail_height_in", 0.5}, {"flangeway_depth_in", 1.5}};
    const Params p = parse_params(input);
    EXPECT_EQ(profile_points(p, nullptr), 1500u);  // X = 644 in < 750*0.5: NREC = 2 records
    const WheelPaths raw = raw_wheel_paths(p, nullptr);
    for (std::size_t i = 0; i < raw.size(); ++i) {
        ASSERT_EQ(raw.right_in[i], crossing_height_in(reference_crossing(), static_cast<double>(i + 1) * 0.5));
    }
    const WheelPaths avg = wheel_path_excitation(p, nullptr);
    const auto expected = direct_mean(raw.right_in, 17);
    for (std::size_t i = 0; i < avg.size(); ++i) {
        ASSERT_NEAR(avg.right_in[i], expected[i], 1e-12) << "point " << i + 1;  // acceptance: 1e-12 in
        ASSERT_NEAR(avg.left_in[i], expected[i], 1e-12) << "point " << i + 1;
    }
    // The average really smooths: one point before the rail top it differs from the raw profile.
    EXPECT_GT(std::abs(avg.right_in[477] - raw.right_in[477]), 0.1);
}

TEST(DymolProfile, RunningSumStaysOnTheDirectMeanOverALongRoughProfile) {
    std::mt19937_64 rng(42);
    std::normal_distribution<double> height(0.0, 1.0);
    std::vector<double> raw(200000);
    for (auto& v : raw) v = 3.0 + height(rng);  // an offset makes the running sum's rounding visible
    for (std::size_t nta : {1u, 5u, 17u, 41u}) {
        const auto got = contact_average(raw, nta);
        const auto expected = direct_mean(raw, nta);
        double worst = 0.0;
        for (std::size_t i = 0; i < raw.size(); ++i) worst = std::max(worst, std::abs(got[i] - expected[i]));
        EXPECT_LE(worst, 1e-12) << "NTA " << nta;
    }
}

TEST(DymolProfile, SumOfMeasuredBumpsAndCrossing) {
    auto input = dymol_test::truck_input();
    input["bumps"] = {{"start_in", 100.0}, {"height_in", 0.5}, {"width_in", 36.0}, {"count", 1}};
    input["crossing"] = {{"approach_length_in", 50.0}, {"departure_length_in", 0.0}, {"middle_length_in", 0.0},
                         {"ramp_toe_step_in", 1.0}, {"exit_ramp_toe_step_in", 0.0}};
    input["profile"] = {{"spacing_in", 0.5}, {"length_in", 100.0 + 36.0 + 10.0}, {"measured", {{"file", "unused.csv"}, {"scale", 2.0}}}};
    const Params p = parse_params(input);
    ProfileData measured;
    measured.spacing_in = 0.5;
    measured.right_in.assign(400, 0.1);
    measured.left_in.assign(400, -0.1);
    const WheelPaths raw = raw_wheel_paths(p, &measured);
    ASSERT_EQ(raw.size(), 292u);
    const std::size_t i = 2 * 109 - 1;  // x = 109 in: a quarter into the bump, past the step
    const double bump = 0.5 * std::sin(6.28318 * 9.0 / 36.0);
    EXPECT_DOUBLE_EQ(raw.right_in[i], 2.0 * 0.1 + bump + 1.0);
    EXPECT_DOUBLE_EQ(raw.left_in[i], 2.0 * -0.1 + bump + 1.0);
}

}  // namespace
