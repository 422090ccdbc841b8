// Reading an NRMM obstacle table (the OBS78B LUN1 file, see nrmm_table.hpp) back into a grid.
//
// Accepted: the file sweep's nrmm-table writes and the original program's output. Numbers are read
// as blank-separated words rather than by column, because FORMAT 9073 did not survive the OCR (a
// row is six numbers whatever the exact field widths). The three counts are the first three
// integer lines before the CLRMIN header, in the order OBS78B writes them: NOHGT, NANG, NWDTH.
// Message lines followed by a 4-number identification line (OBH, OBAA deg, OBW, GRADE) mark
// obstacles without a row; a "+ ... EQSOL CANNOT SOLVE ..." line flags the row above it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace sweep::models::obstacle::table {

struct GridNode {
    bool has_value = false;     // false: no row for this obstacle (see `note`)
    double min_clearance_in = 0.0;  // CLRMIN
    double max_force_lb = 0.0;      // FOOMAX
    double mean_force_lb = 0.0;     // FOO
    bool solver_warning = false;    // the row is overprinted with a solver flag (EQSOL CANNOT SOLVE, MOVEB ...)
    std::string flag_text = "EQSOL CANNOT SOLVE FORCE & MOMENT EQS.";  // that overprint
    std::string note;               // the message line(s) of an obstacle without a row
    int line = 0;                   // where in the file (1-based)
};

// The table as a grid with ascending axes; node(ih, ia, iw).
struct LegacyTable {
    std::vector<double> heights_in;    // HOVALS
    std::vector<double> angles_rad;    // AVALS (approach angle OBAA in radians, as printed)
    std::vector<double> widths_in;     // WVALS
    std::vector<GridNode> nodes;       // index ih + nh * (ia + na * iw)

    const GridNode& node(std::size_t ih, std::size_t ia, std::size_t iw) const {
        return nodes[ih + heights_in.size() * (ia + angles_rad.size() * iw)];
    }
};

// Throws FileInputError(file, "line N", message).
LegacyTable parse_nrmm_table(std::string_view text, const std::string& file);

}  // namespace sweep::models::obstacle::table
