// Numerical trouble is a failed run with a reason, never numbers: the 10 mph / 2.027 in case of the
// reading notes (item 14: the 58 Hz soil mode makes the iteration diverge), the pass cap, the time budget.
#include <gtest/gtest.h>

#include "models/dymol/card_deck.hpp"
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

}  // namespace
