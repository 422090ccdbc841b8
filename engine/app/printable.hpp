// Text from studies, files and models on its way to a terminal: control characters (ESC, CR,
// newlines, ...) are shown as escapes so that a hostile name cannot move the cursor, recolour or
// overwrite what sweep prints.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace sweep::cli {

// `keep_newlines`: for sweep's own multi-line messages (a list of cells, say); a newline cannot
// move the cursor back or recolour anything, it only starts a line.
inline std::string printable(std::string_view text, bool keep_newlines = false) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte != 0x7f) {
            out += c;
        } else if (c == '\n' && keep_newlines) {
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else {
            char escape[5];
            std::snprintf(escape, sizeof escape, "\\x%02x", byte);
            out += escape;
        }
    }
    return out;
}

}  // namespace sweep::cli
