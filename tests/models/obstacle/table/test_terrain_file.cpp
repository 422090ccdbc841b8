// The OBS78B terrain file (Table III.B.1) -> the obstacle axes of a study.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "models/obstacle/table/terrain_file.hpp"
#include "sweep/error.hpp"

namespace sweep::models::obstacle::table {
namespace {

const std::string sample_path = std::string(SWEEP_TEST_DATA_DIR) + "/obstacle/table/terrain_sample.dat";

std::string sample_text() {
    std::ifstream in(sample_path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(TerrainFile, ReadsTheAppendixCSample) {
    const TerrainFile t = parse_terrain_file(sample_text(), "terrain_sample.dat");
    EXPECT_EQ(t.lsig, 3);
    EXPECT_EQ(t.grade_percent, 0.0);
    ASSERT_TRUE(t.counts);
    EXPECT_EQ(t.counts->angles, 8);
    EXPECT_EQ(t.counts->heights, 3);
    EXPECT_EQ(t.counts->widths, 3);
    ASSERT_EQ(t.obstacles.size(), 72u);
    EXPECT_EQ(t.obstacles[0].height_in, 3.15);
    EXPECT_EQ(t.obstacles[0].line, 4);
    EXPECT_EQ(t.obstacles[15].approach_angle_deg, 206.0);  // row 16: the OCR's "240.40" (DATA_REPORT §2)
    EXPECT_EQ(t.obstacles[71].width_in, 141.6);
}

// Runs of a study's axes in C order (first axis slowest), as the engine expands them.
std::vector<std::array<double, 3>> expand(const json& axes) {
    std::vector<std::array<double, 3>> runs{{0, 0, 0}};
    for (const json& axis : axes) {
        const std::string p = axis.at("param");
        const std::size_t slot = p == "obstacle.height_in" ? 0 : p == "obstacle.approach_angle_deg" ? 1 : 2;
        std::vector<std::array<double, 3>> next;
        for (const auto& run : runs) {
            for (double v : axis.at("values")) {
                auto r = run;
                r[slot] = v;
                next.push_back(r);
            }
        }
        runs = next;
    }
    return runs;
}

TEST(TerrainFile, AxesReproduceTheFileOrderUnderCOrderExpansion) {
    const TerrainFile t = parse_terrain_file(sample_text(), "terrain_sample.dat");
    const json fragment = terrain_study_fragment(t, "terrain_sample.dat");
    EXPECT_EQ(fragment.at("model"), "obstacle");
    EXPECT_EQ(fragment.at("base").at("grade_percent"), 0.0);
    EXPECT_EQ(fragment.at("base").at("terrain").at("description"),
              "obstacle axes imported from the OBS78B terrain file terrain_sample.dat (LSIG 3, GRADE 0 %, 72 obstacles: "
              "3 heights x 8 angles x 3 widths, height fastest); rolling resistance (RTOW) and friction (FMU) per "
              "assembly are not in a terrain file: OBS78B reads them from its control input, set "
              "terrain.rolling_resistance and terrain.friction");
    EXPECT_EQ(fragment.at("base").size(), 2u);
    const json& axes = fragment.at("axes");
    ASSERT_EQ(axes.size(), 3u);
    EXPECT_EQ(axes[0].at("param"), "obstacle.width_in");
    EXPECT_EQ(axes[0].at("values"), json({5.88, 29.88, 141.6}));
    EXPECT_EQ(axes[1].at("param"), "obstacle.approach_angle_deg");
    EXPECT_EQ(axes[1].at("values"), json({112.0, 142.0, 154.0, 164.0, 196.0, 206.0, 218.0, 248.0}));
    EXPECT_EQ(axes[2].at("param"), "obstacle.height_in");
    EXPECT_EQ(axes[2].at("values"), json({3.15, 15.75, 33.46}));
    const auto runs = expand(axes);
    ASSERT_EQ(runs.size(), t.obstacles.size());
    for (std::size_t k = 0; k < runs.size(); ++k) {
        EXPECT_EQ(runs[k][0], t.obstacles[k].height_in) << "run " << k;
        EXPECT_EQ(runs[k][1], t.obstacles[k].approach_angle_deg) << "run " << k;
        EXPECT_EQ(runs[k][2], t.obstacles[k].width_in) << "run " << k;
    }
    EXPECT_EQ(fragment.at("description"),
              "obstacle axes imported from the OBS78B terrain file terrain_sample.dat (LSIG 3, GRADE 0 %, 72 obstacles: "
              "3 heights x 8 angles x 3 widths, height fastest)");
}

TEST(TerrainFile, SingleObstacleAndImpliedDecimals) {
    // LSIG = 2: no count line, one obstacle, no terminator. "  1575" in F10.2 is 15.75.
    const TerrainFile t = parse_terrain_file(" 2\n   2.50\n      1575    164.00     29.88\n", "one.dat");
    ASSERT_EQ(t.obstacles.size(), 1u);
    EXPECT_EQ(t.obstacles[0].height_in, 15.75);
    EXPECT_EQ(t.grade_percent, 2.5);
    const json fragment = terrain_study_fragment(t, "one.dat");
    EXPECT_EQ(fragment.at("axes")[2].at("values"), json({15.75}));
    EXPECT_EQ(fragment.at("base").at("grade_percent"), 2.5);
}

TEST(TerrainFile, ANonGridSequenceBecomesOneZipAxis) {
    const std::string text = " 3\n   0.00\n         2         2         1\n"
                             "      3.15    112.00      5.88\n     15.75    164.00     29.88\n"
                             "  99999.99  99999.99  99999.99\n";
    const json fragment = terrain_study_fragment(parse_terrain_file(text, "z.dat"), "z.dat");
    ASSERT_EQ(fragment.at("axes").size(), 1u);
    const json& zip = fragment.at("axes")[0].at("zip");
    EXPECT_EQ(zip.at("obstacle.height_in"), json({3.15, 15.75}));
    EXPECT_EQ(zip.at("obstacle.approach_angle_deg"), json({112.0, 164.0}));
    EXPECT_EQ(zip.at("obstacle.width_in"), json({5.88, 29.88}));
}

std::string error_of(const std::string& text) {
    try {
        terrain_study_fragment(parse_terrain_file(text, "t.dat"), "t.dat");
    } catch (const FileInputError& e) {
        EXPECT_EQ(e.file(), "t.dat");
        return e.what();
    }
    return "(no error)";
}

TEST(TerrainFile, BadFilesSayWhereAndWhat) {
    EXPECT_EQ(error_of(""), "t.dat: line 1: end of file (expected LSIG, FORMAT I2: 2 = one obstacle, 3 = a sequence of obstacles)");
    EXPECT_EQ(error_of(" x\n"), "t.dat: line 1: columns 1-2 ' x' is not an integer (expected LSIG, FORMAT I2: 2 = one "
                                "obstacle, 3 = a sequence of obstacles)");
    EXPECT_EQ(error_of(" 1\n   0.00\n"),
              "t.dat: line 1: LSIG = 1 (obstacle profile breakpoints) is not supported: OBS78B stops with \"WRONG DATA "
              "MODE FOR OBSTACLE DESCRIPTION\" (expected 2 = one obstacle or 3 = a sequence)");
    EXPECT_EQ(error_of(" 5\n"), "t.dat: line 1: LSIG = 5: OBS78B stops with \"TERRAIN FILE ERROR\" (expected 2 = one "
                                "obstacle or 3 = a sequence)");
    EXPECT_EQ(error_of(" 3\n  0,00\n"), "t.dat: line 2: columns 1-7 '  0,00' is not a number (expected GRADE, FORMAT "
                                        "F7.2: the topographic slope in percent)");
    EXPECT_EQ(error_of(" 3\n   0.00\n"), "t.dat: line 3: end of file (expected NANG, NOHGT, NWDTH, FORMAT 3(8X,I2): "
                                          "counts in columns 9-10, 19-20, 29-30)");
    // Free-format numbers do not fit the F10.2 columns.
    EXPECT_EQ(error_of(" 3\n   0.00\n         1         1         1\n3.15 112.00 5.88\n"),
              "t.dat: line 4: columns 1-10 '3.15 112.0' is not a number (expected OBH, FORMAT F10.2 in columns 1-10: "
              "the obstacle height in inches)");
    EXPECT_EQ(error_of(" 3\n   0.00\n         1         1         1\n      3.15    112.00      5.88\n"),
              "t.dat: line 5: end of file before the terminator line (expected OBH = 99999.99 after the last obstacle)");
    EXPECT_EQ(error_of(" 3\n   0.00\n         1         1         1\n  99999.99\n"),
              "t.dat: line 4: no obstacles before the terminator line (OBH = 99999.99)");
    EXPECT_EQ(error_of(" 3\n   0.00\n         8         3         2\n      3.15    112.00      5.88\n  99999.99\n"),
              "t.dat: line 3: NANG, NOHGT, NWDTH = 8, 3, 2 but the obstacles form 1 angles x 1 heights x 1 widths "
              "(OBS78B copies these counts into the NRMM table header)");
}

TEST(TerrainFile, UnreadableFile) {
    try {
        import_terrain_file("/nonexistent/terrain.dat");
        FAIL() << "expected an error";
    } catch (const FileInputError& e) {
        EXPECT_STREQ(e.what(), "/nonexistent/terrain.dat: cannot open the terrain file");
    }
}

}  // namespace
}  // namespace sweep::models::obstacle::table
