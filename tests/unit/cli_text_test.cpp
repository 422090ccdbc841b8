// The command line's words for people: durations.
#include <gtest/gtest.h>

#include "durations.hpp"

namespace sweep::cli {

TEST(HumanDuration, PicksTheUnitThatReads) {
    EXPECT_EQ(human_duration(0.0123), "12 ms");
    EXPECT_EQ(human_duration(0.00123), "1.2 ms");
    EXPECT_EQ(human_duration(0), "0 ms");
    EXPECT_EQ(human_duration(0.07), "0.1 s");
    EXPECT_EQ(human_duration(9.94), "9.9 s");
    EXPECT_EQ(human_duration(45.4), "45 s");
    EXPECT_EQ(human_duration(187), "3 min 07 s");
    EXPECT_EQ(human_duration(2 * 3600 + 3 * 60 + 20), "2 h 03 min");
    EXPECT_EQ(human_duration(3 * 86400 + 4 * 3600), "3 d 04 h");
    EXPECT_EQ(human_duration(-1), "?");
}

}  // namespace sweep::cli
