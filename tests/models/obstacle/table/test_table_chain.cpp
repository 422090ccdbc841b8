// The three tools together: a terrain file's axes, expanded in C order as the engine does, give
// runs whose results nrmm-table writes in the terrain file's own order, and interp reads back the
// node values. The "physics" here is a stand-in (CLRMIN = h - 10, FOOMAX = 10 a + w, FOO = w / 10).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "models/obstacle/table/interpolation.hpp"
#include "models/obstacle/table/nrmm_table.hpp"
#include "models/obstacle/table/table_reader.hpp"
#include "models/obstacle/table/terrain_file.hpp"
#include "sweep/units.hpp"

namespace sweep::models::obstacle::table {
namespace {

TEST(TableChain, TerrainFileToTableToInterpolation) {
    const std::string path = std::string(SWEEP_TEST_DATA_DIR) + "/obstacle/table/terrain_sample.dat";
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    const TerrainFile terrain = parse_terrain_file(text.str(), path);
    const json study = terrain_study_fragment(terrain, path);

    // Engine-style expansion: first axis slowest.
    ResultsTable results;
    results.model = "obstacle";
    results.study = study;
    results.columns = {"obstacle.width_in", "obstacle.approach_angle_deg", "obstacle.height_in",
                       "clrmin_in", "foomax_lb", "foo_lb"};
    results.data.assign(6, {});
    for (double w : study["axes"][0]["values"]) for (double a : study["axes"][1]["values"]) for (double h : study["axes"][2]["values"]) {
        results.run_id.push_back(static_cast<std::int64_t>(results.run_id.size()));
        results.status.push_back(0);
        results.failure_message.push_back("");
        for (std::size_t c = 0; c < 6; ++c) {
            const double v[] = {w, a, h, h - 10, 10 * a + w, w / 10};
            results.data[c].push_back(v[c]);
        }
    }
    const NrmmTable table = table_from_results(results, "out.h5");
    ASSERT_EQ(table.entries.size(), terrain.obstacles.size());
    for (std::size_t k = 0; k < table.entries.size(); ++k) {  // the terrain file's order, row for row
        EXPECT_EQ(table.entries[k].height_in, terrain.obstacles[k].height_in) << k;
        EXPECT_EQ(table.entries[k].approach_angle_deg, terrain.obstacles[k].approach_angle_deg) << k;
        EXPECT_EQ(table.entries[k].width_in, terrain.obstacles[k].width_in) << k;
    }

    const LegacyTable back = parse_nrmm_table(format_nrmm_table(table), "out.tab");
    for (const TerrainObstacle& o : terrain.obstacles) {
        // Query at the printed AVALS (2 decimals) so the angle is a node.
        const double avals = std::round(o.approach_angle_deg * units::deg_to_rad * 100) / 100;
        const auto v = interpolate(back, {o.height_in, avals * units::rad_to_deg, o.width_in}, "out.tab");
        // The table keeps 2 decimals for CLRMIN and 1 for the forces: compare to that rounding.
        EXPECT_NEAR(v.min_clearance_in, o.height_in - 10, 0.005 + 1e-9);
        EXPECT_NEAR(v.max_force_lb, 10 * o.approach_angle_deg + o.width_in, 0.05 + 1e-9);
        EXPECT_NEAR(v.mean_force_lb, o.width_in / 10, 0.05 + 1e-9);
        EXPECT_TRUE(v.warnings.empty());
    }
}

}  // namespace
}  // namespace sweep::models::obstacle::table
