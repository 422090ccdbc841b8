#include "shell_quote.hpp"

namespace sweep::cli {

std::string shell_quote(std::string_view text) {
    std::string quoted;
    quoted.reserve(text.size() + 2);
    quoted += '\'';
    for (const char c : text) {
        if (c == '\'') {
            quoted += "'\\''";  // close the quotes, an escaped quote, reopen
        } else if (c == '\r') {
            quoted += "'$'\\r''";  // close, a CR in ANSI-C quotes, reopen
        } else {
            quoted += c;
        }
    }
    quoted += '\'';
    return quoted;
}

}  // namespace sweep::cli
