// A small NRMM table written by hand for the reader, interpolation and CLI tests:
// heights 10, 20 in x AVALS 2.00, 3.00 rad x widths 0, 100 in, rows height fastest.
//   CLRMIN = (1 or 2) * (1 or 4) * (1 or 16): powers of two per corner, so the trilinear value
//            factorises and can be computed by hand;
//   FOOMAX = 100 + 10 h + 50 a + 2 w: linear, so trilinear interpolation reproduces it exactly;
//   FOO    = 7.
#pragma once

#include <cstdio>
#include <string>

namespace sweep::models::obstacle::table::test {

inline std::string row_text(double clrmin, double foomax, double foo, double h, double a, double w) {
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, " %6.2f %9.1f %9.1f %9.2f %9.2f %9.2f\n", clrmin, foomax, foo, h, a, w);
    return buffer;
}

inline std::string small_table(bool with_vertical_gap = false, bool with_eqsol = false) {
    std::string text = " NOHGT\n  2\n NANG\n  2\n NWDTH\n  2\n\n"
                       " CLRMIN    FOOMAX    FOO       HOVALS    AVALS     WVALS\n"
                       " INCHES    POUNDS    POUNDS    INCHES    RADIANS   INCHES\n";
    for (int iw = 0; iw < 2; ++iw) {
        for (int ia = 0; ia < 2; ++ia) {
            for (int ih = 0; ih < 2; ++ih) {
                const double h = ih ? 20.0 : 10.0, a = ia ? 3.0 : 2.0, w = iw ? 100.0 : 0.0;
                const double clrmin = (ih ? 2.0 : 1.0) * (ia ? 4.0 : 1.0) * (iw ? 16.0 : 1.0);
                if (with_vertical_gap && ih == 1 && ia == 1 && iw == 1) {
                    // 3.00 rad = 171.887 deg; the identification line carries OBAA in degrees
                    text += " OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL\n    20.000   171.887   100.000     0.000\n";
                    continue;
                }
                text += row_text(clrmin, 100 + 10 * h + 50 * a + 2 * w, 7.0, h, a, w);
                if (with_eqsol && ih == 0 && ia == 0 && iw == 0) {
                    text += "+" + std::string(60, ' ') + " EQSOL CANNOT SOLVE FORCE & MOMENT EQS.\n";
                }
            }
        }
    }
    return text;
}

}  // namespace sweep::models::obstacle::table::test
