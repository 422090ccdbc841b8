// FORTRAN formatted I/O as OBS78B did it: Fw.d / Iw output fields and Fw.d / Iw input fields.
//
// Output (edit descriptor Fw.d): right-justified in w columns, rounded to d decimals; a field that
// does not fit is w asterisks, as FORTRAN prints it. Values with |v| < 1 lose their leading zero
// (".57", "-.73") unless they round to zero ("0.0", "-0.0"): this is what the Appendix D tables show
// (M151 CLRMIN ". 57", "-. 73", "-. 60"; FOO "-0.0" in row 49), see the table README.
//
// Input (Fw.d with BLANK='NULL', the FORTRAN 77 default for files): blanks inside the field are
// ignored, an all-blank field is zero, and digits without a decimal point carry d implied
// decimals ("   315" read as F10.2 is 3.15).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace sweep::obstacle_table {

// Fw.d output of `value` (w >= 1, d >= 0). Non-finite values give w asterisks.
std::string fortran_f(double value, int width, int decimals);

// Iw output.
std::string fortran_i(long long value, int width);

// Columns [first, first + width) of `line` (1-based first column, FORTRAN style); missing columns
// are blanks, as a short record is padded on input.
std::string_view fortran_field(std::string_view line, int first_column, int width);

// Fw.d input; nullopt when the field is not a number.
std::optional<double> read_fortran_real(std::string_view field, int decimals);

// Iw input; nullopt when the field is not an integer.
std::optional<long long> read_fortran_int(std::string_view field);

}  // namespace sweep::obstacle_table
