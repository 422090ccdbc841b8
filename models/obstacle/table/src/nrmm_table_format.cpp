// FORMAT statements of the OBS78B main program for the NRMM table file (unit LUN1).
#include "models/obstacle/table/nrmm_table.hpp"

#include <cmath>

#include "models/common/number_text.hpp"
#include "sweep/units.hpp"

namespace sweep::models::obstacle::table {

using models::fortran_f;
using models::fortran_i;

namespace {

// 9071: (/1X,6HCLRMIN,4X,6HFOOMAX,4X,3HFOO,7X,6HHOVALS,4X,5HAVALS,5X,5HWVALS)
constexpr const char* column_header = " CLRMIN    FOOMAX    FOO       HOVALS    AVALS     WVALS";
// 9072: (1X,6HINCHES,4X,6HPOUNDS,4X,6HPOUNDS,4X,6HINCHES,4X,7HRADIANS,3X,6HINCHES)
constexpr const char* units_header = " INCHES    POUNDS    POUNDS    INCHES    RADIANS   INCHES";
// 962: (1H+,60X,39H EQSOL CANNOT SOLVE FORCE & MOMENT EQS.)
constexpr const char* eqsol_warning = " EQSOL CANNOT SOLVE FORCE & MOMENT EQS.";
// 191: (50H OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL/4F10.3)
constexpr const char* vertical_message = " OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL";
constexpr int overprint_columns = 60;
// sweep's own, for an obstacle MOVEB abandoned (the listing wrote nothing there)
constexpr const char* no_go_overprint = " MOVEB CANNOT PLACE VEHICLE: NO-GO SENTINEL ROW";

void append_overprint(std::string& out, const std::string& text) {
    out += "+" + std::string(overprint_columns, ' ') + text + "\n";
}

// 9075 (lost in the OCR; reconstructed from Appendix D): identifier / value pairs.
void append_count(std::string& out, const char* name, int count) {
    out += ' ';
    out += name;
    out += "\n ";
    out += fortran_i(count, 2);
    out += '\n';
}

// The 4F10.3 identification line of an obstacle without a row.
std::string identification_line(const TableEntry& entry, double grade_percent) {
    return fortran_f(entry.height_in, 10, 3) + fortran_f(entry.approach_angle_deg, 10, 3) +
           fortran_f(entry.width_in, 10, 3) + fortran_f(grade_percent, 10, 3);
}

}  // namespace

std::string format_table_row(const TableEntry& entry) {
    const double avals_rad = entry.approach_angle_deg * units::deg_to_rad;  // RAD = OBAA*PI/180
    // 9073 (reconstructed): (1X,F6.2,1X,F9.1,1X,F9.1,1X,F9.2,1X,F9.2,1X,F9.2)
    std::string line;
    for (const std::string& field :
         {fortran_f(entry.min_clearance_in, 6, 2), fortran_f(entry.max_force_lb, 9, 1),
          fortran_f(entry.mean_force_lb, 9, 1), fortran_f(std::abs(entry.height_in), 9, 2), fortran_f(avals_rad, 9, 2),
          fortran_f(entry.width_in, 9, 2)}) {
        line += ' ';
        line += field;
    }
    return line;
}

std::string format_nrmm_table(const NrmmTable& table) {
    std::string out;
    append_count(out, "NOHGT", table.height_count);
    append_count(out, "NANG", table.angle_count);
    append_count(out, "NWDTH", table.width_count);
    out += "\n";
    out += column_header;
    out += "\n";
    out += units_header;
    out += "\n";
    for (const TableEntry& entry : table.entries) {
        switch (entry.kind) {
        case EntryKind::row:
            out += format_table_row(entry) + "\n";
            if (!entry.overprint.empty()) append_overprint(out, entry.overprint);
            else if (entry.solver_warning) append_overprint(out, eqsol_warning);
            break;
        case EntryKind::no_go: {
            TableEntry sentinel = entry;
            sentinel.min_clearance_in = no_go_clearance_in;
            sentinel.max_force_lb = sentinel.mean_force_lb = no_go_force_lb;
            out += format_table_row(sentinel) + "\n";
            append_overprint(out, no_go_overprint);
            break;
        }
        case EntryKind::beyond_vertical:
            out += std::string(vertical_message) + "\n" + identification_line(entry, table.grade_percent) + "\n";
            break;
        case EntryKind::not_completed:
            out += " OBSTACLE NOT COMPLETED: " + entry.message + "\n" +
                   identification_line(entry, table.grade_percent) + "\n";
            break;
        }
    }
    return out;
}

}  // namespace sweep::models::obstacle::table
