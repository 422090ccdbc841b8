// FORTRAN Fw.d / Iw output and input, as OBS78B's tables and terrain files use them.
#include <gtest/gtest.h>

#include "models/obstacle/table/fortran_io.hpp"

namespace sweep::obstacle_table {
namespace {

TEST(FortranOutput, RightJustifiesAndRounds) {
    EXPECT_EQ(fortran_f(6.85, 6, 2), "  6.85");
    EXPECT_EQ(fortran_f(-21.6, 6, 2), "-21.60");
    EXPECT_EQ(fortran_f(2550.1, 9, 1), "   2550.1");
    EXPECT_EQ(fortran_f(141.6, 9, 2), "   141.60");
    EXPECT_EQ(fortran_f(99999.99, 10, 3), " 99999.990");
}

TEST(FortranOutput, DropsTheLeadingZeroBelowOneAsAppendixDShows) {
    // M151 rows 54 and 41 print CLRMIN "-. 73" and ". 78" (OCR), row 49 FOO "-0.0".
    EXPECT_EQ(fortran_f(-0.73, 6, 2), "  -.73");
    EXPECT_EQ(fortran_f(0.78, 6, 2), "   .78");
    EXPECT_EQ(fortran_f(-0.04, 9, 1), "     -0.0");
    EXPECT_EQ(fortran_f(0.0, 9, 1), "      0.0");
}

TEST(FortranOutput, OverflowIsAsterisks) {
    EXPECT_EQ(fortran_f(-123.45, 6, 2), "******");
    EXPECT_EQ(fortran_f(std::numeric_limits<double>::quiet_NaN(), 6, 2), "******");
    EXPECT_EQ(fortran_i(123, 2), "**");
    EXPECT_EQ(fortran_i(8, 2), " 8");
}

TEST(FortranInput, ImpliedDecimalsBlanksAndExponents) {
    EXPECT_DOUBLE_EQ(*read_fortran_real("      3.15", 2), 3.15);
    EXPECT_DOUBLE_EQ(*read_fortran_real("       315", 2), 3.15);  // no point: 2 implied decimals
    EXPECT_DOUBLE_EQ(*read_fortran_real(" 1 12.0 0 ", 2), 112.0);   // BLANK='NULL': blanks ignored
    EXPECT_DOUBLE_EQ(*read_fortran_real("          ", 2), 0.0);     // all blank: zero
    EXPECT_DOUBLE_EQ(*read_fortran_real("  1.5E+02", 2), 150.0);
    EXPECT_DOUBLE_EQ(*read_fortran_real("    -.5", 2), -0.5);
    EXPECT_FALSE(read_fortran_real("  11x.00", 2).has_value());
    EXPECT_FALSE(read_fortran_real("   1.2.3", 2).has_value());
    EXPECT_FALSE(read_fortran_real("     -", 2).has_value());
}

TEST(FortranInput, IntegersAndFields) {
    EXPECT_EQ(*read_fortran_int(" 3"), 3);
    EXPECT_EQ(*read_fortran_int("  "), 0);
    EXPECT_FALSE(read_fortran_int(" x").has_value());
    EXPECT_EQ(fortran_field("         8         3", 9, 2), " 8");
    EXPECT_EQ(fortran_field("         8", 19, 2), "");  // short record: blanks
}

}  // namespace
}  // namespace sweep::obstacle_table
