// The OBS78B terrain file (NRMM User's Guide Vol. II, Table III.B.1; sample in Appendix C;
// main program READ(LUN2,...) statements, listing lines L2166-2185):
//
//   line 1     LSIG              I2      2 = one obstacle, 3 = a sequence (1: profile, rejected)
//   line 2     GRADE             F7.2    topographic slope, percent (the manual: enter 0)
//   line 3     NANG NOHGT NWDTH  3(8X,I2) LSIG = 3 only: counts, copied into the NRMM table header
//   line 4...  OBH OBAA OBW      3F10.2  height in, approach angle deg, width in; one obstacle per line
//   last       99999.99 ...              LSIG = 3: OBH >= 99999.99 ends the file (listing test)
//
// The file carries no terrain/vehicle interaction data: friction (2F7.2) and rolling resistance
// (3F7.2) per assembly are read from the control input (unit LUN4, Sec. III.C), not from here.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/model.hpp"

namespace sweep::models::obstacle::table {

struct TerrainObstacle {
    double height_in = 0.0;           // OBH
    double approach_angle_deg = 0.0;  // OBAA
    double width_in = 0.0;            // OBW
    int line = 0;
};

struct TerrainCounts {
    int angles = 0;   // NANG
    int heights = 0;  // NOHGT
    int widths = 0;   // NWDTH
};

struct TerrainFile {
    int lsig = 3;                         // LSIG: 2 one obstacle, 3 a sequence
    double grade_percent = 0.0;           // GRADE
    std::optional<TerrainCounts> counts;  // LSIG = 3
    std::vector<TerrainObstacle> obstacles;
};

// Throws FileInputError(file, "line N", message).
TerrainFile parse_terrain_file(std::string_view text, const std::string& file);

// The obstacle axes as a study fragment:
//   {"model": "obstacle", "description": ..., "axes": [...],
//    "base": {"grade_percent": GRADE, "terrain": {"description": where it came from, and that the
//             rolling resistance and friction are not in this file}}}
// A full grid in terrain-file order (height fastest, then angle, then width) becomes three "values"
// axes, width first (C order: first axis slowest), so the study's run order is the file's order.
// Any other sequence becomes one "zip" axis holding the three columns in file order.
// Throws FileInputError(file, "line 3", ...) when NANG/NOHGT/NWDTH disagree with a full grid.
json terrain_study_fragment(const TerrainFile& terrain, const std::string& file);

// The importer's read(): the file's text -> terrain_study_fragment.
json import_terrain_file(const std::filesystem::path& path);

}  // namespace sweep::models::obstacle::table
