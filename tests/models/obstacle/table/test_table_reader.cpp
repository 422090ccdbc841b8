// Reading NRMM tables: sweep's own output, the original's message lines, and bad files.
#include <gtest/gtest.h>

#include "models/obstacle/table/nrmm_table.hpp"
#include "models/obstacle/table/table_reader.hpp"
#include "sweep/error.hpp"
#include "table_text.hpp"

namespace sweep::models::obstacle::table {
namespace {

TEST(TableReader, ReadsTheSmallTable) {
    const LegacyTable t = parse_nrmm_table(test::small_table(), "t.txt");
    EXPECT_EQ(t.heights_in, (std::vector<double>{10, 20}));
    EXPECT_EQ(t.angles_rad, (std::vector<double>{2, 3}));
    EXPECT_EQ(t.widths_in, (std::vector<double>{0, 100}));
    EXPECT_EQ(t.node(1, 1, 1).min_clearance_in, 128.0);
    EXPECT_EQ(t.node(1, 0, 1).max_force_lb, 100 + 200 + 100 + 200);
    EXPECT_EQ(t.node(0, 1, 0).line, 12);  // 9 header lines, then rows; (0,1,0) is the 3rd row
}

TEST(TableReader, RoundTripsWhatNrmmTableWrites) {
    // The Appendix C grid (3 heights x 8 angles x 3 widths) through the writer and back.
    const std::vector<double> h{3.15, 15.75, 33.46}, a{112, 142, 154, 164, 196, 206, 218, 248}, w{5.88, 29.88, 141.6};
    NrmmTable table{3, 8, 3, 0.0, {}};
    for (double wi : w) for (double ai : a) for (double hi : h) {
        TableEntry e;
        e.height_in = hi;
        e.approach_angle_deg = ai;
        e.width_in = wi;
        e.min_clearance_in = hi - 10;
        e.max_force_lb = ai * 10;
        e.mean_force_lb = wi;
        e.solver_warning = hi == 33.46 && ai == 248 && wi == 141.6;
        table.entries.push_back(e);
    }
    const LegacyTable t = parse_nrmm_table(format_nrmm_table(table), "t.txt");
    EXPECT_EQ(t.heights_in, h);
    EXPECT_EQ(t.angles_rad, (std::vector<double>{1.95, 2.48, 2.69, 2.86, 3.42, 3.60, 3.80, 4.33}));
    EXPECT_EQ(t.widths_in, w);
    EXPECT_DOUBLE_EQ(t.node(0, 3, 1).min_clearance_in, -6.85);
    EXPECT_DOUBLE_EQ(t.node(0, 3, 1).max_force_lb, 1640.0);
    EXPECT_TRUE(t.node(2, 7, 2).solver_warning);
    EXPECT_FALSE(t.node(1, 7, 2).solver_warning);
}

TEST(TableReader, MessageLinesMarkObstaclesWithoutARow) {
    const LegacyTable t = parse_nrmm_table(test::small_table(true, true), "t.txt");
    EXPECT_FALSE(t.node(1, 1, 1).has_value);
    EXPECT_EQ(t.node(1, 1, 1).note, "OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL");
    EXPECT_TRUE(t.node(0, 0, 0).solver_warning);
    EXPECT_TRUE(t.node(0, 1, 1).has_value);
}

std::string error_of(const std::string& text) {
    try {
        parse_nrmm_table(text, "t.txt");
    } catch (const FileInputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(TableReader, BadFilesSayWhereAndWhat) {
    EXPECT_EQ(error_of("hello\n"), "t.txt: no 'CLRMIN FOOMAX FOO HOVALS AVALS WVALS' header line: not an OBS78B obstacle table");
    EXPECT_EQ(error_of(" CLRMIN    FOOMAX    FOO\n   6.85     541.3      31.2\n"),
              "t.txt: line 1: the header has no HOVALS AVALS WVALS columns: a single-obstacle table (LSIG = 2) has no "
              "grid to interpolate in");
    EXPECT_EQ(error_of(" NOHGT\n  2\n NANG\n  2\n CLRMIN FOOMAX FOO HOVALS AVALS WVALS\n"),
              "t.txt: line 5: expected the counts NOHGT, NANG, NWDTH on the lines before the header, found 2 integer(s)");

    std::string text = test::small_table();
    EXPECT_EQ(error_of(text.substr(0, text.rfind(" 128.0"))),
              "t.txt: line 8: NOHGT x NANG x NWDTH = 2 x 2 x 2 = 8 obstacles, but the file has 7");
    EXPECT_EQ(error_of(text + "   1.0 2.0\n"),
              "t.txt: line 18: expected 6 numbers (CLRMIN FOOMAX FOO HOVALS AVALS WVALS), found 2 word(s): '1.0 2.0'");

    // Rows out of terrain order: the 2nd row has the 1st row's height.
    std::string swapped = test::small_table();
    const auto second = swapped.find("     20.00      2.00      0.00");
    swapped.replace(second, 10, "     10.00");
    EXPECT_EQ(error_of(swapped), "t.txt: line 11: height 10.00 in appears twice on the height axis (rows run height "
                                 "fastest, then angle, then width: NOHGT = 2, NANG = 2, NWDTH = 2)");
    // A row off its grid line: the 4th row (h = 20, a = 3) says width 50 instead of 0.
    std::string off = test::small_table();
    const auto fourth = off.find("     20.00      3.00      0.00");
    off.replace(fourth, 30, "     20.00      3.00     50.00");
    EXPECT_EQ(error_of(off), "t.txt: line 13: WVALS 50.00 is not the grid width 0.00 in of obstacle 4 (rows run height "
                             "fastest, then angle, then width: NOHGT = 2, NANG = 2, NWDTH = 2)");

    EXPECT_EQ(error_of(test::small_table() + " OBSTACLE NOT COMPLETED: timeout\n"),
              "t.txt: line 18: 'OBSTACLE NOT COMPLETED: timeout' is not followed by an identification line (OBH OBAA "
              "OBW GRADE)");
}

}  // namespace
}  // namespace sweep::models::obstacle::table

namespace sweep::models::obstacle::table {
namespace {

TEST(TableReader, AcceptsOtherSpacingAndIdentifiersBesideTheCounts) {
    // The original's column positions are not known (FORMAT 9073 is lost): any blank-separated
    // layout reads, numbers without a leading zero included, counts beside their identifiers.
    const std::string text = "NOHGT 2\nNANG 1\nNWDTH 1\nCLRMIN FOOMAX FOO HOVALS AVALS WVALS\n"
                             "INCHES POUNDS POUNDS INCHES RADIANS INCHES\n"
                             "  -.73   1346.9 145.5  33.46 2.48 141.60\n"
                             " 6.85 1443.9 10.1 3.15 2.48 141.6\n";
    const LegacyTable t = parse_nrmm_table(text, "t.txt");
    EXPECT_EQ(t.heights_in, (std::vector<double>{3.15, 33.46}));  // sorted ascending
    EXPECT_EQ(t.node(0, 0, 0).min_clearance_in, 6.85);
    EXPECT_EQ(t.node(1, 0, 0).min_clearance_in, -0.73);
    EXPECT_EQ(t.node(1, 0, 0).line, 6);
}

TEST(TableReader, AsteriskFieldsAreNodesWithoutAValue) {
    const std::string text = " NOHGT\n  1\n NANG\n  1\n NWDTH\n  1\n\n CLRMIN FOOMAX FOO HOVALS AVALS WVALS\n"
                             " ******       1.0       1.0      3.15      1.95      5.88\n";
    const LegacyTable t = parse_nrmm_table(text, "t.txt");
    EXPECT_FALSE(t.node(0, 0, 0).has_value);
    EXPECT_EQ(t.node(0, 0, 0).note, "a value too wide for its field (printed as asterisks)");
}

}  // namespace
}  // namespace sweep::models::obstacle::table
