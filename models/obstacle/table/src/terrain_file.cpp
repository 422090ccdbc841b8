#include "models/obstacle/table/terrain_file.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "models/common/fortran_cards.hpp"
#include "sweep/error.hpp"
#include "models/common/number_text.hpp"

namespace sweep::models::obstacle::table {

using models::general;

namespace {

// The listing's end-of-file test: IF(OBH.GE.99999.99) (OCR-garbled in the listing).
constexpr double end_of_file_height = 99999.99;
constexpr int lsig_single = 2;
constexpr int lsig_sequence = 3;
constexpr int lsig_profile = 1;
constexpr const char* terrain_data_note =
    "rolling resistance (RTOW) and friction (FMU) per assembly are not in a terrain file: OBS78B reads them from "
    "its control input, set terrain.rolling_resistance and terrain.friction";

std::string columns(int first, int width) {
    return "columns " + std::to_string(first) + "-" + std::to_string(first + width - 1);
}

struct LineReader {
    const std::vector<std::string>& lines;
    const std::string& file;

    const std::string& line(std::size_t index, const std::string& expected) const {
        if (index >= lines.size()) {
            throw FileInputError(file, "line " + std::to_string(index + 1), "end of file (expected " + expected + ")");
        }
        return lines[index];
    }

    double real(std::size_t index, int first, int width, int decimals, const std::string& expected) const {
        const std::string_view field = models::fortran::field(line(index, expected), first, width);
        if (const auto v = models::fortran::read_real(field, decimals)) return *v;
        throw FileInputError(file, "line " + std::to_string(index + 1),
                             columns(first, width) + " '" + std::string(field) + "' is not a number (expected " +
                                 expected + ")");
    }

    long long integer(std::size_t index, int first, int width, const std::string& expected) const {
        const std::string_view field = models::fortran::field(line(index, expected), first, width);
        if (const auto v = models::fortran::read_integer(field)) return *v;
        throw FileInputError(file, "line " + std::to_string(index + 1),
                             columns(first, width) + " '" + std::string(field) + "' is not an integer (expected " +
                                 expected + ")");
    }
};

// Distinct values in order of first appearance.
std::vector<double> distinct(const std::vector<TerrainObstacle>& obstacles, double TerrainObstacle::*member) {
    std::vector<double> values;
    for (const auto& o : obstacles) {
        bool seen = false;
        for (double v : values) seen = seen || v == o.*member;
        if (!seen) values.push_back(o.*member);
    }
    return values;
}

}  // namespace

TerrainFile parse_terrain_file(std::string_view text, const std::string& file) {
    const std::vector<std::string> lines = models::fortran::records(text);
    const LineReader in{lines, file};
    TerrainFile terrain;

    const std::string lsig_expected = "LSIG, FORMAT I2: 2 = one obstacle, 3 = a sequence of obstacles";
    const long long lsig = in.integer(0, 1, 2, lsig_expected);
    if (lsig == lsig_profile) {
        throw FileInputError(file, "line 1",
                             "LSIG = 1 (obstacle profile breakpoints) is not supported: OBS78B stops with \"WRONG DATA "
                             "MODE FOR OBSTACLE DESCRIPTION\" (expected 2 = one obstacle or 3 = a sequence)");
    }
    if (lsig != lsig_single && lsig != lsig_sequence) {
        throw FileInputError(file, "line 1",
                             "LSIG = " + std::to_string(lsig) +
                                 ": OBS78B stops with \"TERRAIN FILE ERROR\" (expected 2 = one obstacle or 3 = a "
                                 "sequence)");
    }
    terrain.lsig = static_cast<int>(lsig);
    terrain.grade_percent = in.real(1, 1, 7, 2, "GRADE, FORMAT F7.2: the topographic slope in percent");

    std::size_t next = 2;
    if (terrain.lsig == lsig_sequence) {
        const std::string counts = "NANG, NOHGT, NWDTH, FORMAT 3(8X,I2): counts in columns 9-10, 19-20, 29-30";
        in.line(next, counts);
        TerrainCounts c;
        c.angles = static_cast<int>(in.integer(next, 9, 2, counts));
        c.heights = static_cast<int>(in.integer(next, 19, 2, counts));
        c.widths = static_cast<int>(in.integer(next, 29, 2, counts));
        terrain.counts = c;
        ++next;
    }

    const std::string obh = "OBH, FORMAT F10.2 in columns 1-10: the obstacle height in inches";
    const std::string obaa = "OBAA, FORMAT F10.2 in columns 11-20: the approach angle in degrees";
    const std::string obw = "OBW, FORMAT F10.2 in columns 21-30: the obstacle width in inches";
    for (;; ++next) {
        if (next >= lines.size() && terrain.lsig == lsig_sequence) {
            throw FileInputError(file, "line " + std::to_string(next + 1),
                                 "end of file before the terminator line (expected OBH = 99999.99 after the last "
                                 "obstacle)");
        }
        TerrainObstacle o;
        o.height_in = in.real(next, 1, 10, 2, obh);
        if (o.height_in >= end_of_file_height) break;
        o.approach_angle_deg = in.real(next, 11, 10, 2, obaa);
        o.width_in = in.real(next, 21, 10, 2, obw);
        o.line = static_cast<int>(next + 1);
        terrain.obstacles.push_back(o);
        if (terrain.lsig == lsig_single) break;  // LSIG = 2: one obstacle, then the program exits
    }
    if (terrain.obstacles.empty()) {
        throw FileInputError(file, "line " + std::to_string(next + 1),
                             "no obstacles before the terminator line (OBH = 99999.99)");
    }
    return terrain;
}

json terrain_study_fragment(const TerrainFile& terrain, const std::string& file) {
    const auto& obs = terrain.obstacles;
    const std::vector<double> heights = distinct(obs, &TerrainObstacle::height_in);
    const std::vector<double> angles = distinct(obs, &TerrainObstacle::approach_angle_deg);
    const std::vector<double> widths = distinct(obs, &TerrainObstacle::width_in);
    const std::size_t nh = heights.size(), na = angles.size(), nw = widths.size();
    bool grid = nh * na * nw == obs.size();
    for (std::size_t k = 0; grid && k < obs.size(); ++k) {
        grid = obs[k].height_in == heights[k % nh] && obs[k].approach_angle_deg == angles[(k / nh) % na] &&
               obs[k].width_in == widths[k / (nh * na)];
    }

    json fragment;
    fragment["model"] = "obstacle";
    std::string description = "obstacle axes imported from the OBS78B terrain file " + file + " (LSIG " +
                              std::to_string(terrain.lsig) + ", GRADE " + general(terrain.grade_percent) + " %, " +
                              std::to_string(obs.size()) + " obstacles";
    if (grid && terrain.counts) {
        const TerrainCounts& c = *terrain.counts;
        if (static_cast<std::size_t>(c.angles) != na || static_cast<std::size_t>(c.heights) != nh ||
            static_cast<std::size_t>(c.widths) != nw) {
            throw FileInputError(file, "line 3",
                                 "NANG, NOHGT, NWDTH = " + std::to_string(c.angles) + ", " + std::to_string(c.heights) +
                                     ", " + std::to_string(c.widths) + " but the obstacles form " + std::to_string(na) +
                                     " angles x " + std::to_string(nh) + " heights x " + std::to_string(nw) +
                                     " widths (OBS78B copies these counts into the NRMM table header)");
        }
    }
    if (grid) {
        description += ": " + std::to_string(nh) + " heights x " + std::to_string(na) + " angles x " +
                       std::to_string(nw) + " widths, height fastest)";
        fragment["axes"] = json::array({
            {{"param", "obstacle.width_in"}, {"values", widths}},
            {{"param", "obstacle.approach_angle_deg"}, {"values", angles}},
            {{"param", "obstacle.height_in"}, {"values", heights}},
        });
    } else {
        description += ", not a height x angle x width grid: one zip axis in file order)";
        std::vector<double> h, a, w;
        for (const auto& o : obs) {
            h.push_back(o.height_in);
            a.push_back(o.approach_angle_deg);
            w.push_back(o.width_in);
        }
        fragment["axes"] = json::array({{{"zip",
                                          {{"obstacle.height_in", h},
                                           {"obstacle.approach_angle_deg", a},
                                           {"obstacle.width_in", w}}}}});
    }
    fragment["description"] = description;
    // GRADE is the model's grade_percent. The file has no terrain/vehicle interaction data: say
    // where it comes from instead, in the model's free-text terrain.description.
    fragment["base"] = {{"grade_percent", terrain.grade_percent},
                        {"terrain", {{"description", description + "; " + terrain_data_note}}}};
    return fragment;
}

json import_terrain_file(const std::filesystem::path& path) {
    const std::string file = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FileInputError(file, "", "cannot open the terrain file");
    std::ostringstream text;
    text << in.rdbuf();
    return terrain_study_fragment(parse_terrain_file(text.str(), file), file);
}

}  // namespace sweep::models::obstacle::table
