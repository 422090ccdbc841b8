// The NRMM obstacle table: OBS78B's "basic output" file (unit LUN1), which the NRMM Areal Module
// reads as part of the vehicle data file.
//
// Layout (NRMM User's Guide Vol. II, Sec. III.D.2 and the Appendix A main program, WRITE(LUN1,...)
// statements 9075/9071/9072/9073/962/191; Appendix D samples):
//   six count lines       NOHGT / n / NANG / n / NWDTH / n            (FORMAT 9075, reconstructed)
//   a blank line          the "/" that opens FORMAT 9071
//   column header         " CLRMIN    FOOMAX    FOO       HOVALS    AVALS     WVALS"
//   units                 " INCHES    POUNDS    POUNDS    INCHES    RADIANS   INCHES"
//   one row per obstacle  (1X,F6.2,1X,F9.1,1X,F9.1,1X,F9.2,1X,F9.2,1X,F9.2)  (9073, reconstructed)
//                         CLRMIN in, FOOMAX lb, FOO lb, HOVALS = |OBH| in, AVALS = OBAA in rad, WVALS in
// in terrain-file order: height fastest, then approach angle, then width.
// Obstacles that produced no row, as the listing writes them into the same file:
//   beyond vertical       " OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL" / 4F10.3 OBH,OBAA,OBW,GRADE
//   solver failure        the row, then "+" 60X " EQSOL CANNOT SOLVE FORCE & MOMENT EQS." (overprint)
//   run not completed     " OBSTACLE NOT COMPLETED: <why>" / 4F10.3 OBH,OBAA,OBW,GRADE  (sweep's own)
//   MOVEB aborted         a no-go sentinel row (CLRMIN -99.99, FOOMAX = FOO = 9999999.9 with the
//                         obstacle's HOVALS, AVALS, WVALS), then "+" 60X " MOVEB CANNOT PLACE VEHICLE:
//                         NO-GO SENTINEL ROW" (sweep's own: the listing wrote nothing, see README)
//   a flagged solve       the row, then "+" 60X " MOVEB RESIDUAL ABOVE TOLERANCE" (or FORCES ...)
#pragma once

#include <string>
#include <vector>

#include "sweep/model.hpp"

namespace sweep::models::obstacle::table {

// The obstacle model's per-run flag output (`flag`).
enum class RowFlag : int {
    normal = 0,
    flat_ground = 1,      // OBAA = 180 deg: the listing divides by zero; the model handles it
    beyond_vertical = 2,  // |slope| + |180 - OBAA| >= 90 deg: OBS78B skips the obstacle
    solver_failure = 3,   // EQSOL residual above its limit: OBS78B writes the row and a warning
};

enum class EntryKind {
    row,              // a data row (possibly with the EQSOL warning)
    beyond_vertical,  // message + identification line instead of a row
    not_completed,    // message + identification line instead of a row
    no_go,            // MOVEB abandoned the obstacle: sentinel row + overprint
};

// The no-go sentinel row's values: deep interference and a force no vehicle has, so a reader that
// takes them as numbers sees an impassable obstacle, never an easy one.
inline constexpr double no_go_clearance_in = -99.99;  // the most negative F6.2
inline constexpr double no_go_force_lb = 9999999.9;   // the largest F9.1

struct TableEntry {
    // Grid coordinates of the obstacle, as the terrain file gives them.
    double height_in = 0.0;           // OBH (always positive; the ditch sign is in the angle)
    double approach_angle_deg = 0.0;  // OBAA
    double width_in = 0.0;            // OBW
    EntryKind kind = EntryKind::row;
    double min_clearance_in = 0.0;    // CLRMIN (negative: interference)
    double max_force_lb = 0.0;        // FOOMAX
    double mean_force_lb = 0.0;       // FOO
    bool solver_warning = false;      // EQSOL could not solve at the last position (flag 3)
    std::string overprint;            // the "+" line after the row (empty: none); set for flagged runs
    std::string message;              // why an obstacle was not completed
};

struct NrmmTable {
    int height_count = 0;  // NOHGT
    int angle_count = 0;   // NANG
    int width_count = 0;   // NWDTH
    double grade_percent = 0.0;       // GRADE, echoed on the identification lines
    std::vector<TableEntry> entries;  // terrain-file order
};

// Rows in, text out: the table exactly as OBS78B wrote it (lines end in '\n').
std::string format_nrmm_table(const NrmmTable& table);

// One data row (no trailing newline), FORMAT 9073.
std::string format_table_row(const TableEntry& entry);

// The obstacle study in `results` as a table: one entry per (height, angle, width) node, in
// terrain-file order (each axis in the order its values first appear in run order). Parameters not
// swept are taken from the study's "base". `file` names the results file in error messages.
// Throws FileInputError(file, pointer, message) when the results are not one complete grid.
NrmmTable table_from_results(const ResultsTable& results, const std::string& file);
// Refuses a study whose runs lack clrmin_in [in], foomax_lb [lb] or foo_lb [lb], naming what is
// needed (any model's study with the three will do, the obstacle model's or an external program's).
void check_table_outputs(const ResultsTable& results, const std::string& file);

// The cells an NRMM table must not carry as plain values: one line per failed, not-run or flagged
// run, "height H in, angle A deg, width W in: <status> <code>: <reason>" (terrain order).
std::vector<std::string> unreliable_cells(const ResultsTable& results, const std::string& file);

}  // namespace sweep::models::obstacle::table
