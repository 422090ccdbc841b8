// Numbers as text, for legacy output tables and for the values quoted in messages.
//
// fortran_f is the Fw.d output edit descriptor: right-justified in w columns, rounded to d
// decimals; a field that does not fit, or a non-finite value, is w asterisks. Values with |v| < 1
// lose their leading zero (".57", "-.73") unless they round to zero ("0.0", "-0.0"), as the OBS78B
// tables of Appendix D show.
#pragma once

#include <string>

namespace sweep::models {

// Fw.d output of `value` (w >= 1, d >= 0).
std::string fortran_f(double value, int width, int decimals);
// Iw output.
std::string fortran_i(long long value, int width);
// printf "%.*f": `decimals` digits after the point.
std::string fixed(double value, int decimals);
// printf "%.*g" (what an ostream with precision(significant) writes): 2, 0.005, -1.5e-07.
std::string general(double value, int significant = 6);

}  // namespace sweep::models
