// The command line's words for people: durations and the nearest-name guess.
#include <gtest/gtest.h>

#include "did_you_mean.hpp"
#include "durations.hpp"

namespace sweep::cli {

TEST(HumanDuration, PicksTheUnitThatReads) {
    EXPECT_EQ(human_duration(0.07), "0.1 s");
    EXPECT_EQ(human_duration(9.94), "9.9 s");
    EXPECT_EQ(human_duration(45.4), "45 s");
    EXPECT_EQ(human_duration(187), "3 min 07 s");
    EXPECT_EQ(human_duration(2 * 3600 + 3 * 60 + 20), "2 h 03 min");
    EXPECT_EQ(human_duration(3 * 86400 + 4 * 3600), "3 d 04 h");
    EXPECT_EQ(human_duration(-1), "?");
}

TEST(ClosestName, WithinAThirdOfTheLength) {
    EXPECT_EQ(edit_distance("forse", "force"), 1u);
    EXPECT_EQ(edit_distance("rnu", "run"), 1u);  // a swap of neighbours is one edit
    EXPECT_EQ(closest_name("--forse", {"--resume", "--force"}).value_or(""), "--force");
    EXPECT_EQ(closest_name("rn", {"run", "plan"}).value_or(""), "run");
    EXPECT_FALSE(closest_name("frobnicate", {"run", "plan", "merge"}).has_value());
}

}  // namespace sweep::cli
