// Sampling "refined": STEP <= refined_step_in with |dCG| = STEP. OBS78B's STEP rule (49 % of the
// shortest hub element, >= 1 in) samples FSUM's peak at a face corner too coarsely: FOOMAX
// converges only linearly in STEP (1.7 % change from 1/4 to 1/8 in on a 3.15 in, 112 deg mound).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "models/obstacle/crossing.hpp"
#include "test_support.hpp"

namespace so = sweep::models::obstacle;

namespace {

so::CrossingResult refined(double step_in, double h, double a, double w) {
    const so::Vehicle v = so::preprocess(obstacle_test::vehicle_input("m151"));
    so::Options o;
    o.tolerance = so::ToleranceMode::tight;
    o.wheel2_halvings = 50;
    o.refined_step_in = step_in;
    return so::cross(v, {}, {h, a, w}, 0.0, o);
}

}  // namespace

// Halving the default refined step (1/32 in) moves CLRMIN by < 0.05 in and FOOMAX by < 0.5 % on
// low steep obstacles (3.15-8 in on 68 and 38 deg faces), where the legacy STEP is 2.6-8 in, and on
// the deep ones.
TEST(Sampling, RefinedStepConverges) {
    const double step = 0.03125;
    for (double h : {3.15, 5.0, 8.0, 15.75, 33.46})
        for (double a : {112.0, 142.0, 218.0, 248.0})
            for (double w : {5.88, 141.6}) {
                const so::CrossingResult coarse = refined(step, h, a, w), fine = refined(step / 2, h, a, w);
                ASSERT_EQ(coarse.failure, so::CrossingResult::Failure::none) << coarse.message;
                ASSERT_EQ(fine.failure, so::CrossingResult::Failure::none) << fine.message;
                EXPECT_DOUBLE_EQ(coarse.step_in, step);
                EXPECT_LT(std::fabs(coarse.clrmin_in - fine.clrmin_in), 0.05) << h << " in, " << a << " deg, " << w << " in";
                EXPECT_LT(std::fabs(coarse.foomax_lb - fine.foomax_lb), 0.005 * std::fabs(fine.foomax_lb))
                    << h << " in, " << a << " deg, " << w << " in: " << coarse.foomax_lb << " vs " << fine.foomax_lb;
            }
}

// The counter-case: at 1/4 in FOOMAX of the 3.15 in, 112 deg mound still moves by > 1 % when the
// step is halved, so the convergence above is the step's doing, not a lenient bound.
TEST(Sampling, AQuarterInchIsNotConverged) {
    const double coarse = refined(0.25, 3.15, 112, 5.88).foomax_lb, fine = refined(0.125, 3.15, 112, 5.88).foomax_lb;
    EXPECT_GT(std::fabs(coarse - fine), 0.01 * fine);
}

// The refined step bounds the CG travel per position: |dCG| = STEP to the solver's tolerance, also
// on the deep 68 deg walls where the listing's sqrt|STEP^2 - dz^2| lets the CG drop by more.
TEST(Sampling, TheCgMovesOneStepPerPosition) {
    const so::Vehicle v = so::preprocess(obstacle_test::vehicle_input("m151"));
    so::Options o;
    o.tolerance = so::ToleranceMode::tight;
    o.refined_step_in = 0.03125;
    const so::CrossingResult r = so::cross(v, {}, {33.46, 248, 5.88}, 0.0, o, true);
    ASSERT_EQ(r.failure, so::CrossingResult::Failure::none);
    const auto& x = r.history->x_cg_in;
    const auto& z = r.history->z_cg_in;
    double worst = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i) worst = std::max(worst, std::fabs(std::hypot(x[i] - x[i - 1], z[i] - z[i - 1]) - 0.03125));
    EXPECT_LT(worst, 1e-6);

    // legacy (the listing's STEP and root): some positions move the CG by more than STEP
    const so::CrossingResult l = so::cross(v, {}, {33.46, 248, 5.88}, 0.0, {}, true);
    double longest = 0.0;
    for (std::size_t i = 1; i < l.history->x_cg_in.size(); ++i)
        longest = std::max(longest, std::hypot(l.history->x_cg_in[i] - l.history->x_cg_in[i - 1],
                                               l.history->z_cg_in[i] - l.history->z_cg_in[i - 1]));
    EXPECT_GT(longest, 1.2 * l.step_in) << "STEP " << l.step_in;
    std::printf("legacy 33.46 x 248 x 5.88: STEP %.3f in, largest CG move %.3f in\n", l.step_in, longest);
}
