// One word for bash, whatever its bytes: the text between single quotes, each ' written as '\''.
// Inside single quotes bash expands nothing ($, `, \, ! and newlines are literal), so any string
// without NUL (which no argv or path can hold) reads back byte for byte. A carriage return is
// written as '$'\r'' (ANSI-C quoting, bash's own) so the text never holds "\r\n": sbatch refuses a
// script with one ("DOS line breaks").
#pragma once

#include <string>
#include <string_view>

namespace sweep::cli {

std::string shell_quote(std::string_view text);

}  // namespace sweep::cli
