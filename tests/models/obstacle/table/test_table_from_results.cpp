// Results rows -> the NRMM table grid: terrain-file order whatever the study's axis order,
// parameters from the base when not swept, flags and failed runs, and the grid checks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "models/obstacle/table/nrmm_table.hpp"
#include "sweep/error.hpp"

namespace sweep::models::obstacle::table {
namespace {

const std::vector<double> heights{3.15, 15.75};
const std::vector<double> angles{112, 248};
const std::vector<double> widths{5.88, 141.6};

// A made-up but recognisable output per node: CLRMIN = h, FOOMAX = a*10, FOO = w.
ResultsTable grid_results(bool height_slowest) {
    ResultsTable r;
    r.model = "obstacle";
    r.study = {{"model", "obstacle"}, {"base", {{"grade_percent", 0.0}}}};
    r.columns = {"obstacle.height_in", "obstacle.approach_angle_deg", "obstacle.width_in",
                 "clrmin_in",          "foomax_lb",                   "foo_lb",
                 "flag"};
    r.units = {"in", "deg", "in", "in", "lb", "lb", "1"};
    r.data.assign(r.columns.size(), {});
    auto add = [&](double h, double a, double w) {
        r.run_id.push_back(static_cast<std::int64_t>(r.run_id.size()));
        r.status.push_back(0);
        r.failure_message.push_back("");
        r.data[0].push_back(h);
        r.data[1].push_back(a);
        r.data[2].push_back(w);
        r.data[3].push_back(h);
        r.data[4].push_back(a * 10);
        r.data[5].push_back(w);
        r.data[6].push_back(0.0);
    };
    if (height_slowest) {
        for (double h : heights) for (double a : angles) for (double w : widths) add(h, a, w);
    } else {
        for (double w : widths) for (double a : angles) for (double h : heights) add(h, a, w);
    }
    return r;
}

void expect_terrain_order(const NrmmTable& t) {
    ASSERT_EQ(t.entries.size(), 8u);
    EXPECT_EQ(t.height_count, 2);
    EXPECT_EQ(t.angle_count, 2);
    EXPECT_EQ(t.width_count, 2);
    std::size_t k = 0;
    for (double w : widths) {
        for (double a : angles) {
            for (double h : heights) {
                const TableEntry& e = t.entries[k++];
                EXPECT_EQ(e.height_in, h);
                EXPECT_EQ(e.approach_angle_deg, a);
                EXPECT_EQ(e.width_in, w);
                EXPECT_EQ(e.kind, EntryKind::row);
                EXPECT_EQ(e.min_clearance_in, h);
                EXPECT_EQ(e.max_force_lb, a * 10);
                EXPECT_EQ(e.mean_force_lb, w);
            }
        }
    }
}

TEST(TableFromResults, TerrainOrderFromCOrderStudy) { expect_terrain_order(table_from_results(grid_results(false), "out.h5")); }

TEST(TableFromResults, TerrainOrderWhateverTheAxisNesting) {
    expect_terrain_order(table_from_results(grid_results(true), "out.h5"));
}

TEST(TableFromResults, UnsweptParameterComesFromTheBase) {
    ResultsTable r;
    r.model = "obstacle";
    r.study = {{"base", {{"obstacle", {{"width_in", 29.88}, {"approach_angle_deg", 164.0}}}, {"grade_percent", 1.5}}}};
    r.columns = {"obstacle.height_in", "clrmin_in", "foomax_lb", "foo_lb"};
    r.data = {{3.15, 15.75}, {7.45, 4.86}, {411.2, 443.4}, {28.8, 5.1}};
    r.run_id = {0, 1};
    r.status = {0, 0};
    r.failure_message = {"", ""};
    const NrmmTable t = table_from_results(r, "out.h5");
    ASSERT_EQ(t.entries.size(), 2u);
    EXPECT_EQ(t.width_count, 1);
    EXPECT_EQ(t.entries[1].width_in, 29.88);
    EXPECT_EQ(t.entries[1].approach_angle_deg, 164.0);
    EXPECT_EQ(t.grade_percent, 1.5);
}

TEST(TableFromResults, FlagsAndFailedRuns) {
    ResultsTable r = grid_results(false);
    r.data[6][1] = 2.0;  // beyond vertical
    r.data[6][2] = 3.0;  // solver failure: the row is kept, with the EQSOL warning
    r.data[6][3] = 1.0;  // flat ground: an ordinary row
    r.status[4] = 1;
    r.failure_message[4] = "not_converged: MOVEB\nstalled";
    r.status[5] = 2;
    r.data[3][6] = std::numeric_limits<double>::quiet_NaN();
    const NrmmTable t = table_from_results(r, "out.h5");
    EXPECT_EQ(t.entries[0].kind, EntryKind::row);
    EXPECT_EQ(t.entries[1].kind, EntryKind::beyond_vertical);
    EXPECT_EQ(t.entries[2].kind, EntryKind::row);
    EXPECT_TRUE(t.entries[2].solver_warning);
    EXPECT_EQ(t.entries[3].kind, EntryKind::row);
    EXPECT_FALSE(t.entries[3].solver_warning);
    EXPECT_EQ(t.entries[4].kind, EntryKind::not_completed);
    EXPECT_EQ(t.entries[4].message, "not_converged: MOVEB stalled");  // one line
    EXPECT_EQ(t.entries[5].message, "not run");
    EXPECT_EQ(t.entries[6].message, "output is not a number");
}

std::string error_of(const ResultsTable& r) {
    try {
        table_from_results(r, "out.h5");
    } catch (const FileInputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(TableFromResults, ErrorsSayWhatIsWrong) {
    ResultsTable r = grid_results(false);
    r.model = "train";
    r.columns[3] = "clearance";
    EXPECT_EQ(error_of(r), "out.h5: /runs/clrmin_in: results of model 'train' have no output clrmin_in: nrmm-table needs runs "
                           "that output clrmin_in [in], foomax_lb [lb] and foo_lb [lb] over obstacle.height_in, "
                           "obstacle.approach_angle_deg and obstacle.width_in (the obstacle model's, or a command study that "
                           "declares them)");

    r = grid_results(false);
    r.model = "command";  // an external simulator with the three outputs: a table like any other
    EXPECT_EQ(error_of(r), "(no error)");
    r.units[4] = "N";
    EXPECT_EQ(error_of(r), "out.h5: /runs/foomax_lb: unit \"N\", expected \"lb\" (NRMM's table is in inches and pounds)");

    r = grid_results(false);
    r.columns[3] = "clearance";
    EXPECT_EQ(error_of(r), "out.h5: /runs/clrmin_in: column missing (expected the table output clrmin_in)");

    r = grid_results(false);
    r.columns[2] = "something_else";
    EXPECT_EQ(error_of(r), "out.h5: /study/base/obstacle/width_in: missing: obstacle.width_in is neither a swept "
                           "column in /runs nor set in the study's base");

    r = grid_results(false);
    for (auto& column : r.data) column.pop_back();
    r.run_id.pop_back();
    r.status.pop_back();
    EXPECT_EQ(error_of(r), "out.h5: /runs: the runs are not a complete height x angle x width grid (2 x 2 x 2 = 8 "
                           "nodes, 7 runs): no run has height 15.75 in, angle 248 deg, width 141.6 in");

    r = grid_results(false);
    for (auto& column : r.data) column.push_back(column[0]);
    r.run_id.push_back(8);
    r.status.push_back(0);
    EXPECT_EQ(error_of(r), "out.h5: /runs: height 3.15 in, angle 112 deg, width 5.88 in appears in runs 0 and 8: the "
                           "study varies more than the obstacle (write one table per vehicle)");
}

}  // namespace
}  // namespace sweep::models::obstacle::table
