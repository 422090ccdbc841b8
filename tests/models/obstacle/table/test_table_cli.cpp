// The commands and the importer as the sweep CLI calls them.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "models/obstacle/table/cli.hpp"
#include "models/obstacle/table_commands.hpp"
#include "sweep/error.hpp"
#include "table_text.hpp"

namespace sweep::models::obstacle::table {
namespace {

namespace fs = std::filesystem;

struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() / ("sweep_table_cli_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
};

std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(TableCli, RegistersTheCommandsAndTheImporter) {
    const auto cmds = commands();
    ASSERT_EQ(cmds.size(), 2u);
    EXPECT_EQ(cmds[0].name, "nrmm-table");
    EXPECT_EQ(cmds[0].usage, "OUT.h5 [-o FILE] [--allow-flagged]");
    EXPECT_EQ(cmds[1].name, "interp");
    EXPECT_EQ(cmds[1].usage, "TABLE --height H --angle A --width W");
    const auto imps = importers();
    ASSERT_EQ(imps.size(), 1u);
    EXPECT_EQ(imps[0].name, "obs78b-terrain");
    const json fragment = imps[0].read(std::string(SWEEP_TEST_DATA_DIR) + "/obstacle/table/terrain_sample.dat");
    EXPECT_EQ(fragment.at("axes").size(), 3u);
}

TEST(TableCli, InterpPrintsTheThreeValuesWithUnits) {
    TempDir dir;
    const fs::path table = dir.path / "t.txt";
    std::ofstream(table) << test::small_table();
    std::ostringstream out, err;
    // 2.6 rad = 148.969 deg: the hand-computed case of test_interpolation (CLRMIN 8.75).
    const int code = run_interp({table.string(), "--height", "12.5", "--angle", "148.96902673", "--width", "10"}, out, err);
    EXPECT_EQ(code, 0);
    EXPECT_EQ(out.str(), "CLRMIN 8.75 in\nFOOMAX 375.0 lb\nFOO 7.0 lb\n");
    EXPECT_EQ(err.str(), "");
}

TEST(TableCli, InterpWarnsOnStderrWhenItClamps) {
    TempDir dir;
    const fs::path table = dir.path / "t.txt";
    std::ofstream(table) << test::small_table();
    std::ostringstream out, err;
    EXPECT_EQ(run_interp({table.string(), "--height", "25", "--angle", "114.59155903", "--width", "0"}, out, err), 0);
    EXPECT_EQ(out.str(), "CLRMIN 2.00 in\nFOOMAX 400.0 lb\nFOO 7.0 lb\n");
    EXPECT_EQ(err.str(), "sweep: warning: " + table.string() +
                             ": height 25.00 in is outside the table (10.00 to 20.00 in): clamped to 20.00 in\n");
}

TEST(TableCli, InterpTakesNegativeNumbersAsValues) {
    TempDir dir;
    const fs::path table = dir.path / "t.txt";
    std::ofstream(table) << test::small_table();
    std::ostringstream out, err;
    EXPECT_EQ(run_interp({table.string(), "--height", "10", "--angle", "114.59155903", "--width", "-5"}, out, err), 0);
    EXPECT_EQ(out.str(), "CLRMIN 1.00 in\nFOOMAX 300.0 lb\nFOO 7.0 lb\n");
    EXPECT_NE(err.str().find("width -5.00 in is outside the table"), std::string::npos) << err.str();
}

TEST(TableCli, UsageErrorsReturnTwo) {
    // The first line is CLI11's own wording; the usage line is ours.
    std::ostringstream out, err;
    EXPECT_EQ(run_interp({"t.txt", "--height", "3", "--angle", "112"}, out, err), 2);
    EXPECT_EQ(err.str(), "sweep interp: --width is required\n"
                         "usage: sweep interp TABLE --height H --angle A --width W\n");

    std::ostringstream out2, err2;
    EXPECT_EQ(run_interp({"t.txt", "--height", "high", "--angle", "112", "--width", "1"}, out2, err2), 2);
    EXPECT_EQ(err2.str(), "sweep interp: Could not convert: --height = high\n"
                          "usage: sweep interp TABLE --height H --angle A --width W\n");

    std::ostringstream out3, err3;
    EXPECT_EQ(run_nrmm_table({}, CommandServices{}, out3, err3), 2);
    EXPECT_EQ(err3.str(), "sweep nrmm-table: OUT.h5 is required\nusage: sweep nrmm-table OUT.h5 [-o FILE] [--allow-flagged]\n");

    std::ostringstream out4, err4;
    EXPECT_EQ(run_nrmm_table({"a.h5", "--bogus"}, CommandServices{}, out4, err4), 2);
    EXPECT_EQ(err4.str(), "sweep nrmm-table: The following argument was not expected: --bogus\n"
                          "usage: sweep nrmm-table OUT.h5 [-o FILE] [--allow-flagged]\n");

    std::ostringstream out5, err5;
    EXPECT_EQ(run_interp({"--help"}, out5, err5), 0);
    EXPECT_NE(out5.str().find("Usage: sweep interp [OPTIONS] TABLE"), std::string::npos) << out5.str();
    EXPECT_NE(out5.str().find("--height FLOAT REQUIRED"), std::string::npos);
}

TEST(TableCli, InterpOnAMissingFile) {
    std::ostringstream out, err;
    try {
        run_interp({"/nonexistent/t.txt", "--height", "3", "--angle", "112", "--width", "1"}, out, err);
        FAIL() << "expected an error";
    } catch (const FileInputError& e) {
        EXPECT_STREQ(e.what(), "/nonexistent/t.txt: cannot open the table file: No such file or directory");
    }
}

ResultsTable one_obstacle_results() {
    ResultsTable r;
    r.model = "obstacle";
    r.study = {{"base", {{"obstacle", {{"height_in", 3.15}, {"approach_angle_deg", 164.0}, {"width_in", 5.88}}}}}};
    r.columns = {"clrmin_in", "foomax_lb", "foo_lb", "flag"};
    r.data = {{7.45}, {411.2}, {34.3}, {0.0}};
    r.run_id = {0};
    r.status = {0};
    r.failure_message = {""};
    return r;
}

const std::string one_obstacle_table = " NOHGT\n  1\n NANG\n  1\n NWDTH\n  1\n\n"
                                       " CLRMIN    FOOMAX    FOO       HOVALS    AVALS     WVALS\n"
                                       " INCHES    POUNDS    POUNDS    INCHES    RADIANS   INCHES\n"
                                       "   7.45     411.2      34.3      3.15      2.86      5.88\n";

TEST(TableCli, NrmmTableToStdoutAndToAFile) {
    std::string asked;
    CommandServices services{[&](const fs::path& p) {
        asked = p.string();
        return one_obstacle_results();
    }};
    std::ostringstream out, err;
    EXPECT_EQ(run_nrmm_table({"m151.h5"}, services, out, err), 0);
    EXPECT_EQ(asked, "m151.h5");
    EXPECT_EQ(out.str(), one_obstacle_table);  // M151 row 10 of Appendix D

    TempDir dir;
    const fs::path file = dir.path / "m151.tab";
    // The output is checked (against the results file read) before the results are loaded, and
    // written through the CLI's replacing writer.
    std::vector<std::string> calls;
    services.check_output = [&](const fs::path& o, const std::vector<fs::path>& inputs) {
        calls.push_back("check " + o.string() + " against " + inputs.at(0).string() + (asked.empty() ? " first" : ""));
        return o;
    };
    services.write_output = [&](const fs::path& o, const std::string& text) {
        calls.push_back("write " + o.string());
        std::ofstream(o, std::ios::binary) << text;
    };
    asked.clear();
    std::ostringstream out2, err2;
    EXPECT_EQ(run_nrmm_table({"m151.h5", "-o", file.string()}, services, out2, err2), 0);
    EXPECT_EQ(out2.str(), "");
    EXPECT_EQ(calls, (std::vector<std::string>{"check " + file.string() + " against m151.h5 first", "write " + file.string()}));
    EXPECT_EQ(read(file), one_obstacle_table);

    // ... and interp reads it back at its only node.
    std::ostringstream out3, err3;
    EXPECT_EQ(run_interp({file.string(), "--height", "3.15", "--angle", "163.865", "--width", "5.88"}, out3, err3), 0);
    EXPECT_EQ(out3.str(), "CLRMIN 7.45 in\nFOOMAX 411.2 lb\nFOO 34.3 lb\n");
}

}  // namespace
}  // namespace sweep::models::obstacle::table
