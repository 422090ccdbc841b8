// Failed and flagged runs in an NRMM table: nrmm-table refuses them unless --allow-flagged; with it
// a MOVEB abort is a no-go sentinel row and a solve above tolerance an overprint naming the
// routine; interp stops at the sentinel and warns at the overprint.
#include <gtest/gtest.h>

#include <sstream>

#include "models/obstacle/table/cli.hpp"
#include "models/obstacle/table/interpolation.hpp"
#include "models/obstacle/table/nrmm_table.hpp"
#include "models/obstacle/table/table_reader.hpp"
#include "sweep/error.hpp"

namespace sweep::models::obstacle::table {
namespace {

// One height, one angle, three widths: a clean row, a MOVEB abort, a MOVEB residual flag.
ResultsTable three_cells() {
    ResultsTable r;
    r.model = "obstacle";
    r.study = {{"base", {{"obstacle", {{"height_in", 33.46}, {"approach_angle_deg", 248.0}}}}}};
    r.columns = {"obstacle.width_in", "clrmin_in", "foomax_lb", "foo_lb", "flag"};
    r.data = {{5.88, 29.88, 141.6}, {2.5, 4.48, 3.0}, {2500.0, 0.0, 2600.0}, {300.0, -10015.1, 310.0}, {0.0, 3.0, 0.0}};
    r.run_id = {0, 1, 2};
    r.status = {0, 3, 3};
    r.failure_code = {"", "moveb_aborted", "moveb_residual"};
    r.failure_message = {"", "MOVEB could not place the vehicle: SSQM = 105.2 in^2 > 100 after position 103",
                         "MOVEB ended above its tolerance at 1 position(s)"};
    return r;
}

const std::string header = " NOHGT\n  1\n NANG\n  1\n NWDTH\n  3\n\n";

TEST(FlaggedCells, NrmmTableRefusesThemNamingEachCell) {
    CommandServices services{[](const std::filesystem::path&) { return three_cells(); }};
    std::ostringstream out, err;
    try {
        run_nrmm_table({"t.h5"}, services, out, err);
        FAIL() << "expected a refusal";
    } catch (const FileInputError& e) {
        EXPECT_STREQ(e.what(),
                     "t.h5: /runs: 2 of 3 cells are failed or flagged, and NRMM would read them as values "
                     "(--allow-flagged writes them marked):\n"
                     "  height 33.46 in, angle 248 deg, width 29.88 in: flagged moveb_aborted: MOVEB could not place "
                     "the vehicle: SSQM = 105.2 in^2 > 100 after position 103\n"
                     "  height 33.46 in, angle 248 deg, width 141.6 in: flagged moveb_residual: MOVEB ended above its "
                     "tolerance at 1 position(s)");
    }
    EXPECT_EQ(out.str(), "");
}

TEST(FlaggedCells, WithAllowFlaggedTheAbortIsASentinelAndTheResidualAnOverprint) {
    CommandServices services{[](const std::filesystem::path&) { return three_cells(); }};
    std::ostringstream out, err;
    EXPECT_EQ(run_nrmm_table({"t.h5", "--allow-flagged"}, services, out, err), 0);
    const std::string text = out.str();
    // the aborted cell's partial values (4.48, 0.0, -10015.1) are not written
    EXPECT_EQ(text.find("4.48"), std::string::npos) << text;
    EXPECT_EQ(text.find("-10015.1"), std::string::npos) << text;
    const std::string plus = "+" + std::string(60, ' ');
    EXPECT_NE(text.find("   2.50    2500.0     300.0     33.46      4.33      5.88\n"
                        " -99.99 9999999.9 9999999.9     33.46      4.33     29.88\n" +
                        plus + " MOVEB CANNOT PLACE VEHICLE: NO-GO SENTINEL ROW\n"
                        "   3.00    2600.0     310.0     33.46      4.33    141.60\n" +
                        plus + " MOVEB RESIDUAL ABOVE TOLERANCE\n"),
              std::string::npos)
        << text;

    const LegacyTable t = parse_nrmm_table(text, "t.txt");
    try {  // between the clean row and the sentinel: no value there
        interpolate(t, {33.46, 248.0, 10.0}, "t.txt");
        FAIL() << "expected no value at the sentinel";
    } catch (const FileInputError& e) {
        EXPECT_STREQ(e.what(), "t.txt: line 11: no value at height 33.46 in, angle 4.33 rad, width 29.88 in "
                               "(MOVEB CANNOT PLACE VEHICLE: NO-GO SENTINEL ROW): cannot interpolate there");
    }
    const auto v = interpolate(t, {33.46, 4.33 * 180.0 / 3.14159265358979323846, 141.6}, "t.txt");
    ASSERT_EQ(v.warnings.size(), 1u);
    EXPECT_EQ(v.warnings[0], "the table value at height 33.46 in, angle 4.33 rad, width 141.60 in (line 13) is "
                             "flagged MOVEB RESIDUAL ABOVE TOLERANCE");
    EXPECT_DOUBLE_EQ(v.max_force_lb, 2600.0);
}

TEST(FlaggedCells, TheOverprintNamesTheRoutine) {
    ResultsTable r = three_cells();
    r.failure_code = {"", "solver_failure", "forces_residual"};
    r.failure_message = {"", "EQSOL CANNOT SOLVE FORCE & MOMENT EQS. at 2 positions", "FORCES (EQSOL) ended above"};
    const NrmmTable table = table_from_results(r, "t.h5");
    EXPECT_EQ(table.entries[1].kind, EntryKind::row);
    EXPECT_EQ(table.entries[1].overprint, " EQSOL CANNOT SOLVE FORCE & MOMENT EQS.");  // FORMAT 962
    EXPECT_EQ(table.entries[2].overprint, " FORCES (EQSOL) RESIDUAL ABOVE TOLERANCE");
    r.failure_message[1] = "MOVEB bogie/spridler states did not settle within 20 re-solves at 1 positions";
    EXPECT_EQ(table_from_results(r, "t.h5").entries[1].overprint, " MOVEB STATES DID NOT SETTLE");
}

TEST(FlaggedCells, ACleanTableIsWrittenWithoutTheFlag) {
    ResultsTable r = three_cells();
    r.status = {0, 0, 0};
    r.failure_code = {"", "", ""};
    r.data[4] = {0.0, 0.0, 0.0};
    EXPECT_TRUE(unreliable_cells(r, "t.h5").empty());
    CommandServices services{[&](const std::filesystem::path&) { return r; }};
    std::ostringstream out, err;
    EXPECT_EQ(run_nrmm_table({"t.h5"}, services, out, err), 0);
    EXPECT_EQ(out.str().rfind(header, 0), 0u) << out.str();
    EXPECT_EQ(out.str().find('+'), std::string::npos);
}

}  // namespace
}  // namespace sweep::models::obstacle::table
