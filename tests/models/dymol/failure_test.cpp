// Numerical trouble is a failed run with a reason, never numbers: the 10 mph / 2.027 in case of the
// reading notes (item 14: the 58 Hz soil mode makes the iteration diverge), the pass cap, the time budget.
#include <gtest/gtest.h>

#include "models/dymol/importer.hpp"
#include "models/dymol/plugin.hpp"
#include "test_support.hpp"

namespace {

nlohmann::json crossing_at(double speed_mph, double spacing_in) {
    auto base = sweep::models::dymol::deck_study(dymol_test::data_dir() / "crossing_30mph_deck.dat").at("base");
    base["speed_mph"] = speed_mph;
    base["profile"] = {{"spacing_in", spacing_in}};
    return base;
}

TEST(DymolFailure, LowSpeedCoarseSpacingFailsWithAReason) {
    const auto r = sweep::models::make_dymol_model()->run(crossing_at(10.0, 2.027), {});
    EXPECT_TRUE(r.outcome == sweep::Outcome::diverged || r.outcome == sweep::Outcome::not_converged)
        << sweep::to_string(r.outcome);
    EXPECT_TRUE(r.scalars.empty());
    EXPECT_EQ(r.message.rfind("state blew up at step 96 (t = 1.10564 s): tire force ", 0), 0u) << r.message;
    EXPECT_NE(r.message.find("time step 0.011517 s, spacing 2.027 in"), std::string::npos) << r.message;
}

TEST(DymolFailure, RepeatedPassCapIsNotConverged) {
    const auto r = sweep::models::make_dymol_model()->run(crossing_at(20.0, 2.027), {});
    ASSERT_EQ(r.outcome, sweep::Outcome::not_converged) << r.message;
    EXPECT_EQ(r.message.rfind("Newmark iteration not converged at step 97 (t = 0.558577 s): largest acceleration change ", 0), 0u)
        << r.message;
    EXPECT_NE(r.message.find("after 31 passes; 2 steps hit the pass cap (allowed 1)"), std::string::npos) << r.message;
    // The same case at the reference spacing converges.
    EXPECT_TRUE(sweep::models::make_dymol_model()->run(crossing_at(20.0, 0.5), {}).ok());
}

TEST(DymolFailure, ExpiredDeadlineIsTimeout) {
    sweep::RunContext context;
    context.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    const auto r = sweep::models::make_dymol_model()->run(crossing_at(30.0, 0.5), context);
    EXPECT_EQ(r.outcome, sweep::Outcome::timeout);
    EXPECT_EQ(r.message, "time budget exceeded at step 256 of 1498");
}

TEST(DymolRunLength, TimeLimitAndProfileEndBothStopTheRun) {
    const auto model = sweep::models::make_dymol_model();
    auto input = crossing_at(30.0, 0.5);
    input["time_limit_s"] = 0.5;  // H = 0.5/528 s: ITIME = INT(0.5/H) = 528, steps 1..527
    auto out = dymol_test::scalars(model->run(input, {}));
    EXPECT_EQ(out.at("steps"), 527.0);
    EXPECT_EQ(out.at("output_steps"), 263.0);
    EXPECT_DOUBLE_EQ(out.at("time_step_s"), 0.5 / 528.0);
    input["time_limit_s"] = 10.0;  // the 1500-point profile ends first: 1498 steps
    input["output_every_steps"] = 3;
    out = dymol_test::scalars(model->run(input, {}));
    EXPECT_EQ(out.at("steps"), 1498.0);
    EXPECT_EQ(out.at("output_steps"), 499.0);
}

TEST(DymolRunLength, SameInputSameBits) {
    const auto model = sweep::models::make_dymol_model();
    const auto input = crossing_at(45.0, 0.5);
    sweep::RunContext context;
    context.want_series = true;
    const auto a = model->run(input, context), b = model->run(input, context);
    ASSERT_TRUE(a.ok());
    ASSERT_EQ(a.scalars.size(), b.scalars.size());
    for (std::size_t i = 0; i < a.scalars.size(); ++i) EXPECT_EQ(a.scalars[i].value, b.scalars[i].value);
    ASSERT_EQ(a.series.size(), 11u);
    for (std::size_t i = 0; i < a.series.size(); ++i) EXPECT_EQ(a.series[i].values, b.series[i].values);
}

}  // namespace
