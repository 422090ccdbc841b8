// Validation against NRMM Vol. II Appendix D: the 25 legible M151 rows, and the M60A1 proposal
// over all 72 obstacles of the Appendix C terrain file (trends only). The model runs directly.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "models/obstacle/crossing.hpp"
#include "test_support.hpp"

namespace so = sweep::models::obstacle;

namespace {

struct Row {
    int row = 0;
    double clrmin = NAN, foomax = NAN, foo = NAN, height = 0, angle = 0, width = 0;
    bool legible = false;
};

std::vector<std::string> split_csv(const std::string& line) {  // fields may be quoted
    std::vector<std::string> out;
    std::string cur;
    bool quoted = false;
    for (char ch : line) {
        if (ch == '"') quoted = !quoted;
        else if (ch == ',' && !quoted) { out.push_back(cur); cur.clear(); }
        else cur += ch;
    }
    out.push_back(cur);
    return out;
}

std::vector<Row> appendix_d(const std::string& name) {
    std::ifstream in(std::string(SWEEP_TEST_DATA_DIR) + "/obstacle/" + name);
    std::vector<Row> rows;
    std::string line;
    bool header = true;
    auto num = [](const std::string& s) { return s.empty() ? NAN : std::stod(s); };
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header) { header = false; continue; }
        const auto f = split_csv(line);
        Row r;
        r.row = std::stoi(f[0]);
        r.clrmin = num(f[1]); r.foomax = num(f[2]); r.foo = num(f[3]);
        r.height = num(f[4]); r.width = num(f[6]); r.angle = num(f[7]);
        r.legible = f[8] == "yes";
        rows.push_back(r);
    }
    return rows;
}

struct Agreement {
    int rows = 0, clrmin = 0, foomax = 0;
};

Agreement compare(const so::Options& options, const char* label) {
    const so::Vehicle v = so::preprocess(obstacle_test::vehicle_input("m151"));
    Agreement a;
    std::printf("%s\n row  height  angle  width | CLRMIN pub   port | FOOMAX pub    port | FOO pub   port\n", label);
    for (const Row& r : appendix_d("m151_appendix_d.csv")) {
        if (!r.legible) continue;
        const so::CrossingResult c = so::cross(v, {}, {r.height, r.angle, r.width}, 0.0, options);
        const bool ok_c = std::fabs(c.clrmin_in - r.clrmin) <= 0.5;              // +-0.5 in
        const bool ok_f = std::fabs(c.foomax_lb - r.foomax) <= 0.05 * r.foomax;   // +-5 %
        ++a.rows;
        a.clrmin += ok_c;
        a.foomax += ok_f;
        std::printf(" %3d %7.2f %6.0f %6.2f | %6.2f %6.2f%s | %7.1f %7.1f%s | %6.1f %6.1f\n", r.row, r.height, r.angle,
                    r.width, r.clrmin, c.clrmin_in, ok_c ? " " : "*", r.foomax, c.foomax_lb, ok_f ? " " : "*", r.foo,
                    c.foo_lb);
    }
    std::printf("%s: %d of %d CLRMIN within 0.5 in, %d of %d FOOMAX within 5 %%\n", label, a.clrmin, a.rows, a.foomax, a.rows);
    return a;
}

}  // namespace

// The figures are the port's current agreement (README.md "Validation"); the floors guard against
// regressions. FOOMAX is low wherever one axle is on a steep face, which a hand statics check of
// the reconstructed vehicle confirms: the M151 weights/CG are inferred, not read (m151_vehicle.md).
TEST(AppendixD, M151LegibleRows) {
    so::Options legacy;
    const Agreement l = compare(legacy, "legacy tolerances");
    EXPECT_EQ(l.rows, 25);
    EXPECT_GE(l.clrmin, 20);
    EXPECT_GE(l.foomax, 8);
    so::Options tight;
    tight.tolerance = so::ToleranceMode::tight;
    tight.wheel2_halvings = 50;
    const Agreement t = compare(tight, "tight tolerances");
    EXPECT_GE(t.clrmin, 18);
    EXPECT_GE(t.foomax, 9);
}

// Sampling "refined" (STEP 1/32 in, |dCG| = STEP, tight): the converged crossing of the same
// vehicle. Its agreement is a measurement (README.md "What the legacy table hides"), not a target.
TEST(AppendixD, M151LegibleRowsRefined) {
    so::Options refined;
    refined.tolerance = so::ToleranceMode::tight;
    refined.wheel2_halvings = 50;
    refined.refined_step_in = 0.03125;
    const Agreement r = compare(refined, "refined sampling (tight)");
    EXPECT_EQ(r.rows, 25);
}

// Statics bound with zero rolling resistance. Every wheel contact lies on the hub profile, whose
// slope is within +-A of the ground (A = the face angle |180 - OBAA|). With one traction
// coefficient for all wheels, sum Fx = 0 and sum Fz = W give FSUM / W = Sn S / (C^2 + Sn^2)
// (S, Sn, C: the sums of FN, FN sin a, FN cos a). For A <= 45 deg its maximum over any split of
// the load between wheels at angles in [-A, A] is sin A (checked numerically; above 45 deg mixed
// contacts can exceed sin A, so no bound is claimed there). FOOMAX <= W sin A + the legacy FORCES
// residual (sum f^2 <= 1 lb^2, so ~1 lb).
double statics_bound(double weight, double obaa_deg) {
    const double a = std::fabs(180.0 - obaa_deg);
    return a <= 45.0 ? weight * std::sin(a * 3.14159265358979323846 / 180.0) + 1.0 : INFINITY;
}

// All 72 obstacles of the M60A1 proposal complete without a flagged row, with the report's trends.
// The vehicle data are a proposal (the data column of Appendix B was lost), so the published rows
// are compared and printed, not asserted.
TEST(AppendixD, M60A1AllObstaclesAndTrends) {
    const so::Vehicle v = so::preprocess(obstacle_test::vehicle_input("m60a1"));
    const double weight = -v.cg_force_z_lb[0];  // the loaded weight (one unit): 112 000 lb proposed
    const double heights[] = {3.15, 15.75, 33.46}, angles[] = {112, 142, 154, 164, 196, 206, 218, 248},
                 widths[] = {5.88, 29.88, 141.6};
    double largest = 0.0, largest_height = 0.0, largest_angle = 0.0;
    for (double w : widths) {
        std::array<double, 8> low{};
        for (int ai = 0; ai < 8; ++ai)
            for (double h : heights) {
                const so::CrossingResult r = so::cross(v, {}, {h, angles[ai], w}, 0.0, {});
                EXPECT_EQ(r.flag, so::RowFlag::normal) << h << " " << angles[ai] << " " << w << ": " << r.message;
                EXPECT_EQ(r.failure, so::CrossingResult::Failure::none);
                EXPECT_LE(r.foomax_lb, statics_bound(weight, angles[ai])) << h << " " << angles[ai] << " " << w;
                if (r.foomax_lb > largest) {
                    largest = r.foomax_lb;
                    largest_height = h;
                    largest_angle = angles[ai];
                }
                if (h == 3.15) low[ai] = r.foomax_lb;
                // interference only in the deep (33.46 in) ditches
                if (r.clrmin_in < 0.0) {
                    EXPECT_GT(angles[ai], 180.0) << h << " " << angles[ai] << " " << w;
                    EXPECT_EQ(h, 33.46);
                }
                if (h == 33.46 && (angles[ai] == 164 || angles[ai] == 196)) {
                    // W sin 16 on the long flank; legacy FORCES residuals (sum f^2 <= 1 lb^2) allow ~1 lb
                    EXPECT_NEAR(r.foomax_lb, weight * std::sin(16.0 * 3.14159265358979323846 / 180.0), 1.0);
                }
            }
        // the three steepest 3.15 in mounds give identical FOOMAX (the 50 in hub wheel meets the corner)
        // (identical configurations; the FORCES solutions differ only by rounding: 1e-9 relative)
        EXPECT_NEAR(low[0], low[1], 1e-9 * low[0]) << w;
        EXPECT_NEAR(low[1], low[2], 1e-9 * low[1]) << w;
    }
    // The largest force of the table is met on the tallest obstacle with a 68 deg face (112 deg mound
    // or 248 deg ditch), as in Appendix D, whose legible rows there read 0.71 W (rows 27, 51, 72).
    std::printf("M60A1: largest FOOMAX = %.3f W at %.2f in, %.0f deg\n", largest / weight, largest_height, largest_angle);
    EXPECT_EQ(largest_height, 33.46);
    EXPECT_TRUE(largest_angle == 112.0 || largest_angle == 248.0) << largest_angle;
    EXPECT_GT(largest / weight, 0.6);

    // The published legible rows, for the record (and the count, printed for the model README).
    int rows = 0, clrmin = 0, foomax = 0;
    std::printf("M60A1 proposal vs Appendix D legible rows\n row  height  angle  width | CLRMIN pub   port | FOOMAX pub    port\n");
    for (const Row& r : appendix_d("m60a1_appendix_d.csv")) {
        if (!r.legible) continue;
        const so::CrossingResult c = so::cross(v, {}, {r.height, r.angle, r.width}, 0.0, {});
        const bool ok_c = std::fabs(c.clrmin_in - r.clrmin) <= 0.5, ok_f = std::fabs(c.foomax_lb - r.foomax) <= 0.05 * r.foomax;
        ++rows;
        clrmin += ok_c;
        foomax += ok_f;
        std::printf(" %3d %7.2f %6.0f %6.2f | %6.2f %6.2f%s | %7.1f %7.1f%s\n", r.row, r.height, r.angle, r.width, r.clrmin,
                    c.clrmin_in, ok_c ? " " : "*", r.foomax, c.foomax_lb, ok_f ? " " : "*");
    }
    std::printf("M60A1 proposal: %d of %d CLRMIN within 0.5 in, %d of %d FOOMAX within 5 %%\n", clrmin, rows, foomax, rows);
    EXPECT_EQ(rows, 15);
}

// Every published M60A1 FOOMAX that can be read, against the same statics bound at the proposal's
// weight (112 000 lb, from the three 33.46 in, 16 deg rows). Rows 18 and 42 (206 deg ditches) are
// twice the bound: no plausible weight of the tank explains them, so they are OCR misreads or NS01A
// stopping far from a solution in the listing. Rows 63 and 65 are 12 % and 7 % above it: the weight
// is a proposal, so those two prove nothing. The port stays under the bound on every row (above).
TEST(AppendixD, M60A1PublishedRowsAboveTheStaticsBound) {
    const double weight = -so::preprocess(obstacle_test::vehicle_input("m60a1")).cg_force_z_lb[0];
    ASSERT_NEAR(weight, 112000.0, 1e-6);  // the proposal's weight this comparison is about
    std::vector<int> above;
    for (const Row& r : appendix_d("m60a1_appendix_d.csv")) {
        if (std::isnan(r.foomax) || r.foomax <= statics_bound(weight, r.angle)) continue;
        above.push_back(r.row);
        std::printf("row %d (%.2f in, %.0f deg, %.2f in): FOOMAX %.1f lb = %.2f x the bound\n", r.row, r.height, r.angle,
                    r.width, r.foomax, r.foomax / statics_bound(weight, r.angle));
    }
    EXPECT_EQ(above, (std::vector<int>{18, 42, 63, 65}));
}
