// Runs of consecutive ids, as merge's messages and the resubmit line (Slurm's --array) print them.
#include <gtest/gtest.h>

#include "sweep/id_ranges.hpp"

TEST(IdRanges, RunsOfConsecutiveIds) {
    EXPECT_EQ(sweep::id_ranges({}, ","), "");
    EXPECT_EQ(sweep::id_ranges({4}, ","), "4");
    EXPECT_EQ(sweep::id_ranges({0, 1, 2, 5, 7, 8}, ","), "0-2,5,7-8");
    EXPECT_EQ(sweep::id_ranges({0, 1, 2, 5, 7, 8}, ", "), "0-2, 5, 7-8");
    // at most `limit` runs, "..." only when more remain
    EXPECT_EQ(sweep::id_ranges({0, 1, 2, 5, 7, 8}, ", ", 2), "0-2, 5, ...");
    EXPECT_EQ(sweep::id_ranges({0, 1, 2, 5, 7, 8}, ", ", 3), "0-2, 5, 7-8");
    EXPECT_EQ(sweep::id_ranges({18446744073709551614ull, 18446744073709551615ull}, ","), "18446744073709551614-18446744073709551615");
}
