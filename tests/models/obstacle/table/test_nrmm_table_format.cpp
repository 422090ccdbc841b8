// The NRMM table text, line by line, against a transcribed Appendix D snippet and the listing's
// FORMAT statements for the lines OBS78B writes instead of a row.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "models/obstacle/table/nrmm_table.hpp"

namespace sweep::models::obstacle::table {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// The snippet file without its '#' citation header.
std::vector<std::string> snippet() {
    std::ifstream in(std::string(SWEEP_TEST_DATA_DIR) + "/obstacle/table/appendix_d_m151_snippet.txt");
    EXPECT_TRUE(in.good());
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] != '#') lines.push_back(line);
    }
    return lines;
}

TableEntry row(double h, double a, double w, double clrmin, double foomax, double foo) {
    TableEntry e;
    e.height_in = h;
    e.approach_angle_deg = a;
    e.width_in = w;
    e.min_clearance_in = clrmin;
    e.max_force_lb = foomax;
    e.mean_force_lb = foo;
    return e;
}

TEST(NrmmTableFormat, MatchesTheAppendixDSnippet) {
    NrmmTable table;
    table.height_count = 3;
    table.angle_count = 8;
    table.width_count = 3;
    // M151 rows 49, 51-54 (Appendix D, PAGE D-5). FOO of row 49 is a small negative mean: "-0.0".
    table.entries = {row(3.15, 112, 141.6, 6.85, 541.3, -0.04), row(33.46, 112, 141.6, -11.44, 2550.1, 128.8),
                     row(3.15, 142, 141.6, 6.85, 1443.9, 10.1), row(15.75, 142, 141.6, 2.84, 1174.6, 68.0),
                     row(33.46, 142, 141.6, -0.73, 1346.9, 145.5)};
    const auto expected = snippet();
    const auto got = lines_of(format_nrmm_table(table));
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "line " << i + 1;
}

TEST(NrmmTableFormat, AvalsIsTheApproachAngleInRadians) {
    // 206 deg -> 3.5954 rad, printed 3.60 (DATA_REPORT's degree -> radian check of Appendix D).
    EXPECT_EQ(format_table_row(row(15.75, 206, 5.88, 1.21, 757.6, 135.1)),
              "   1.21     757.6     135.1     15.75      3.60      5.88");
}

TEST(NrmmTableFormat, BeyondVerticalWritesFormat191InsteadOfARow) {
    NrmmTable table{1, 1, 1, 2.5, {}};
    TableEntry e = row(3.15, 90, 5.88, 0, 0, 0);
    e.kind = EntryKind::beyond_vertical;
    table.entries = {e};
    const auto got = lines_of(format_nrmm_table(table));
    ASSERT_EQ(got.size(), 11u);
    EXPECT_EQ(got[9], " OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL");
    EXPECT_EQ(got[10], "     3.150    90.000     5.880     2.500");  // 4F10.3 OBH,OBAA,OBW,GRADE
}

TEST(NrmmTableFormat, SolverFailureAddsTheEqsolOverprintLine) {
    NrmmTable table{1, 1, 1, 0.0, {}};
    TableEntry e = row(33.46, 248, 141.6, -15.46, 2549.8, 147.3);
    e.solver_warning = true;
    table.entries = {e};
    const auto got = lines_of(format_nrmm_table(table));
    ASSERT_EQ(got.size(), 11u);
    EXPECT_EQ(got[9], " -15.46    2549.8     147.3     33.46      4.33    141.60");
    // FORMAT 962: (1H+,60X,39H EQSOL CANNOT SOLVE FORCE & MOMENT EQS.)
    EXPECT_EQ(got[10], "+" + std::string(60, ' ') + " EQSOL CANNOT SOLVE FORCE & MOMENT EQS.");
}

TEST(NrmmTableFormat, NotCompletedRunsKeepTheirPlaceWithTheReason) {
    NrmmTable table{1, 1, 1, 0.0, {}};
    TableEntry e = row(15.75, 218, 29.88, 0, 0, 0);
    e.kind = EntryKind::not_completed;
    e.message = "timeout after 600 s";
    table.entries = {e};
    const auto got = lines_of(format_nrmm_table(table));
    ASSERT_EQ(got.size(), 11u);
    EXPECT_EQ(got[9], " OBSTACLE NOT COMPLETED: timeout after 600 s");
    EXPECT_EQ(got[10], "    15.750   218.000    29.880     0.000");
}

TEST(NrmmTableFormat, ValuesTooWideForTheirFieldAreAsterisks) {
    EXPECT_EQ(format_table_row(row(3.15, 112, 5.88, -123.4, 1.0, 1.0)),
              " ******       1.0       1.0      3.15      1.95      5.88");
}

}  // namespace
}  // namespace sweep::models::obstacle::table
