// The models' shared FORTRAN card reading and number texts (models/common).
#include <gtest/gtest.h>

#include <limits>

#include "models/common/fortran_cards.hpp"
#include "models/common/number_text.hpp"
#include "sweep/error.hpp"

namespace sweep::models {
namespace {

using fortran::Blanks;
using fortran::read_integer;
using fortran::read_real;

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
    EXPECT_DOUBLE_EQ(*read_real("      3.15", 2), 3.15);
    EXPECT_DOUBLE_EQ(*read_real("       315", 2), 3.15);   // no point: 2 implied decimals
    EXPECT_DOUBLE_EQ(*read_real(" 1 12.0 0 ", 2), 112.0);  // BLANK='NULL': blanks ignored
    EXPECT_DOUBLE_EQ(*read_real("          ", 2), 0.0);    // all blank: zero
    EXPECT_DOUBLE_EQ(*read_real("  1.5E+02", 2), 150.0);
    EXPECT_DOUBLE_EQ(*read_real("    -.5", 2), -0.5);
    EXPECT_EQ(*read_real("  150", 3), 0.15);     // F5.3 without a point: 3 implied decimals
    EXPECT_EQ(*read_real(" 1 2 . 5", 2), 12.5);  // blanks are ignored (BN)
    EXPECT_FALSE(read_real("  abc", 2).has_value());
    EXPECT_FALSE(read_integer("       2.5").has_value());
    EXPECT_FALSE(read_real("  11x.00", 2).has_value());
    EXPECT_FALSE(read_real("   1.2.3", 2).has_value());
    EXPECT_FALSE(read_real("     -", 2).has_value());
}

TEST(FortranInput, IntegersAndFields) {
    EXPECT_EQ(*read_integer(" 3"), 3);
    EXPECT_EQ(*read_integer("  "), 0);
    EXPECT_FALSE(read_integer(" x").has_value());
    EXPECT_EQ(fortran::field("         8         3", 9, 2), " 8");
    EXPECT_EQ(fortran::field("         8", 19, 2), "");  // short record: blanks
}

TEST(FortranInput, ExponentsAreEOrDOrABareSign) {
    EXPECT_EQ(*read_real("1.5D2", 0), 150.0);
    EXPECT_EQ(*read_real("1.5+02", 0), 150.0);
    EXPECT_EQ(*read_real("1.5-1", 0), 0.15);
    EXPECT_EQ(*read_real("15E1", 2), 1.5);  // the implied decimals apply to the mantissa
    EXPECT_FALSE(read_real("1.5E", 0).has_value());
    EXPECT_FALSE(read_real("1.5E+", 0).has_value());
}

TEST(FortranInput, TheValueIsTheCorrectlyRoundedReadingOfTheText) {
    // 1.23 * 10^-1 in two roundings is 0.12300000000000001; the text means 0.123.
    EXPECT_EQ(*read_real("1.23E-1", 0), 0.123);
    EXPECT_EQ(*read_real("  1234567", 5), 12.34567);
}

TEST(FortranInput, BlanksInsideAFieldCanBeRejected) {
    EXPECT_FALSE(read_real(" 1 12.0", 0, Blanks::rejected).has_value());
    EXPECT_FALSE(read_integer(" 1 2", Blanks::rejected).has_value());
    EXPECT_EQ(*read_real("   12.5 ", 0, Blanks::rejected), 12.5);  // blanks at either end are no digits
    EXPECT_EQ(*read_integer("  ", Blanks::rejected), 0);
    EXPECT_EQ(*read_integer("-7", Blanks::rejected), -7);
}

TEST(FortranInput, IntegersOfMoreThan18DigitsAreRefused) {
    EXPECT_EQ(*read_integer("999999999999999999"), 999999999999999999LL);
    EXPECT_FALSE(read_integer("9999999999999999999").has_value());
    EXPECT_FALSE(read_integer("+").has_value());
}

TEST(CardDeck, NumbersRecordsFromOneAndNamesTheFileInFailures) {
    fortran::CardDeck deck("first\r\n\n  \nlast", "deck.dat");
    EXPECT_EQ(deck.line(), 0U);
    EXPECT_EQ(deck.next(), "first");  // the CR of a CRLF file is no column
    EXPECT_EQ(deck.line(), 1U);
    EXPECT_FALSE(deck.only_blanks_left());
    EXPECT_EQ(deck.next(), "");
    EXPECT_EQ(deck.next(), "  ");
    EXPECT_EQ(deck.next(), "last");
    EXPECT_TRUE(deck.exhausted());
    EXPECT_TRUE(deck.only_blanks_left());
    try {
        deck.fail("a message");
        FAIL() << "fail() returned";
    } catch (const FileInputError& e) {
        EXPECT_STREQ(e.what(), "deck.dat: line 4: a message");
    }
}

TEST(NumberText, FixedAndGeneralAsPrintf) {
    EXPECT_EQ(fixed(2.345, 2), "2.35");
    EXPECT_EQ(fixed(-0.004, 2), "-0.00");
    EXPECT_EQ(general(0.1 + 0.2), "0.3");
    EXPECT_EQ(general(0.1 + 0.2, 17), "0.30000000000000004");
    EXPECT_EQ(general(-1.5e-7), "-1.5e-07");
}

}  // namespace
}  // namespace sweep::models
