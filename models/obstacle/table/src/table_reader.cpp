#include "models/obstacle/table/table_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <optional>
#include <sstream>

#include "sweep/error.hpp"
#include "sweep/units.hpp"
#include "models/common/fortran_cards.hpp"
#include "models/common/number_text.hpp"

namespace sweep::models::obstacle::table {

using models::fixed;

namespace {

// A "+" overprint line after a row: the listing's EQSOL warning or sweep's solver flags flag the
// row (interp warns); the no-go sentinel row of an abandoned obstacle has no value at all.
void mark_overprint(GridNode& node, const std::string& line) {
    std::string text = line.substr(1);
    text.erase(0, text.find_first_not_of(' '));
    if (text.find("NO-GO") != std::string::npos) {
        node.has_value = false;
        node.note = text;
    } else if (text.find("EQSOL") != std::string::npos || text.find("MOVEB") != std::string::npos ||
               text.find("FORCES") != std::string::npos || text.find("FLAGGED") != std::string::npos) {
        node.solver_warning = true;
        node.flag_text = text;
    }
}

// Printed HOVALS/AVALS/WVALS have 2 decimals, the identification lines 3 (and OBAA in degrees):
// two readings of one grid value differ by at most half a unit in the second decimal.
constexpr double grid_match_tolerance = 0.0051;

std::vector<std::string> words_of(std::string_view line) {
    std::vector<std::string> words;
    std::istringstream in{std::string(line)};
    for (std::string word; in >> word;) words.push_back(word);
    return words;
}

std::optional<double> number_of(const std::string& word) {
    if (word.empty()) return std::nullopt;
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

bool is_asterisks(const std::string& word) {
    return !word.empty() && std::all_of(word.begin(), word.end(), [](char c) { return c == '*'; });
}

std::optional<long long> integer_of(const std::string& word) {
    if (word.empty()) return std::nullopt;
    std::size_t i = (word[0] == '+' || word[0] == '-') ? 1 : 0;
    if (i == word.size()) return std::nullopt;
    for (std::size_t k = i; k < word.size(); ++k) {
        if (word[k] < '0' || word[k] > '9') return std::nullopt;
    }
    return std::stoll(word);
}

bool contains_word(const std::vector<std::string>& words, std::string_view w) {
    return std::find(words.begin(), words.end(), w) != words.end();
}

struct Entry {
    double height_in = 0.0;
    double angle_rad = 0.0;
    double width_in = 0.0;
    GridNode node;
};

// Sorted-ascending axis built from the values per grid index; permutation old index -> new index.
struct SortedAxis {
    std::vector<double> values;
    std::vector<std::size_t> new_index;
};

SortedAxis sort_axis(const std::vector<double>& values, const std::vector<int>& lines, const std::string& file,
                     const char* name, const char* unit, const std::string& order_note) {
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return values[x] < values[y]; });
    SortedAxis axis;
    axis.new_index.resize(values.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (k > 0 && std::fabs(values[order[k]] - values[order[k - 1]]) <= grid_match_tolerance) {
            throw FileInputError(file, "line " + std::to_string(lines[order[k]]),
                                 std::string(name) + " " + fixed(values[order[k]], 2) + " " + unit +
                                     " appears twice on the " + name + " axis" + order_note);
        }
        axis.values.push_back(values[order[k]]);
        axis.new_index[order[k]] = k;
    }
    return axis;
}

std::string where(std::size_t index) { return "line " + std::to_string(index + 1); }

// The grid's shape, read from the integers before the column header.
struct GridCounts {
    std::size_t header = 0;  // index of the header line
    std::size_t nh = 0, na = 0, nw = 0;
};

// Counts and the column header.
GridCounts read_counts(const std::vector<std::string>& lines, const std::string& file) {
    std::vector<long long> counts;
    std::size_t header = lines.size();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const auto words = words_of(lines[i]);
        if (contains_word(words, "CLRMIN")) {
            header = i;
            break;
        }
        for (const auto& word : words) {
            if (const auto n = integer_of(word)) counts.push_back(*n);
        }
    }
    if (header == lines.size()) {
        throw FileInputError(file, "",
                             "no 'CLRMIN FOOMAX FOO HOVALS AVALS WVALS' header line: not an OBS78B obstacle table");
    }
    {
        const auto words = words_of(lines[header]);
        if (!contains_word(words, "HOVALS") || !contains_word(words, "AVALS") || !contains_word(words, "WVALS")) {
            throw FileInputError(file, where(header),
                                 "the header has no HOVALS AVALS WVALS columns: a single-obstacle table (LSIG = 2) "
                                 "has no grid to interpolate in");
        }
    }
    if (counts.size() < 3) {
        throw FileInputError(file, where(header),
                             "expected the counts NOHGT, NANG, NWDTH on the lines before the header, found " +
                                 std::to_string(counts.size()) + " integer(s)");
    }
    for (std::size_t k = 0; k < 3; ++k) {
        if (counts[k] < 1 || counts[k] > 1000) {
            static const char* names[] = {"NOHGT", "NANG", "NWDTH"};
            throw FileInputError(file, where(header),
                                 std::string(names[k]) + " = " + std::to_string(counts[k]) + ": expected 1 to 1000");
        }
    }
    return {header, static_cast<std::size_t>(counts[0]), static_cast<std::size_t>(counts[1]),
            static_cast<std::size_t>(counts[2])};
}

// One printed row of six numbers: the values (or asterisks) and the grid point.
Entry value_row(const std::vector<std::string>& words, const std::vector<std::optional<double>>& values,
                const std::string& file, std::size_t i) {
    if (!values[3] || !values[4] || !values[5]) {
        throw FileInputError(file, where(i), "HOVALS, AVALS and WVALS must be numbers (found '" + words[3] + " " +
                                                 words[4] + " " + words[5] + "')");
    }
    Entry entry;
    entry.node.line = static_cast<int>(i + 1);
    entry.height_in = *values[3];
    entry.angle_rad = *values[4];
    entry.width_in = *values[5];
    if (values[0] && values[1] && values[2]) {
        entry.node.has_value = true;
        entry.node.min_clearance_in = *values[0];
        entry.node.max_force_lb = *values[1];
        entry.node.mean_force_lb = *values[2];
    } else {
        entry.node.note = "a value too wide for its field (printed as asterisks)";
    }
    return entry;
}

// Rows, flagged rows and message lines.
std::vector<Entry> read_entries(const std::vector<std::string>& lines, std::size_t header, const std::string& file) {
    std::vector<Entry> entries;
    std::string pending_message;
    int pending_line = 0;
    for (std::size_t i = header + 1; i < lines.size(); ++i) {
        const std::string line(models::fortran::trimmed(lines[i]));
        if (line.empty()) continue;
        if (line[0] == '+') {  // overprint: carriage control '+' continues the previous line
            if (!entries.empty() && entries.back().node.has_value) mark_overprint(entries.back().node, line);
            continue;
        }
        const auto words = words_of(line);
        const bool numeric = std::all_of(words.begin(), words.end(), [](const std::string& w) {
            return number_of(w).has_value() || is_asterisks(w);
        });
        if (!numeric) {
            if (contains_word(words, "INCHES") && contains_word(words, "POUNDS")) continue;  // units line
            pending_message = pending_message.empty() ? line : pending_message + " " + line;
            if (pending_line == 0) pending_line = static_cast<int>(i + 1);
            continue;
        }
        std::vector<std::optional<double>> values;
        for (const auto& w : words) values.push_back(number_of(w));
        if (words.size() == 6 && !pending_message.empty()) {
            throw FileInputError(file, where(i),
                                 "expected the identification line (OBH OBAA OBW GRADE) after '" + pending_message +
                                     "', found 6 numbers");
        }
        if (words.size() == 6) {
            entries.push_back(value_row(words, values, file, i));
        } else if (words.size() == 4 && !pending_message.empty()) {
            if (!values[0] || !values[1] || !values[2]) {
                throw FileInputError(file, where(i), "expected OBH OBAA OBW GRADE as numbers after '" +
                                                         pending_message + "'");
            }
            Entry entry;
            entry.height_in = std::fabs(*values[0]);
            entry.angle_rad = *values[1] * units::deg_to_rad;
            entry.width_in = *values[2];
            entry.node.note = pending_message;
            entry.node.line = pending_line;
            pending_message.clear();
            pending_line = 0;
            entries.push_back(std::move(entry));
        } else {
            throw FileInputError(file, where(i),
                                 "expected 6 numbers (CLRMIN FOOMAX FOO HOVALS AVALS WVALS), found " +
                                     std::to_string(words.size()) + " word(s): '" + line + "'");
        }
    }
    if (!pending_message.empty()) {
        throw FileInputError(file, "line " + std::to_string(pending_line),
                             "'" + pending_message + "' is not followed by an identification line (OBH OBAA OBW GRADE)");
    }
    return entries;
}

// The grid value of each index, taken from the first printed row at it (a row with a value or
// asterisks first, a message row only where no such row exists), with the line it came from.
struct GridValues {
    std::vector<std::optional<double>> hv, av, wv;
    std::vector<int> hl, al, wl;
};

GridValues grid_values(const std::vector<Entry>& entries, const GridCounts& c) {
    GridValues g{std::vector<std::optional<double>>(c.nh), std::vector<std::optional<double>>(c.na),
                 std::vector<std::optional<double>>(c.nw), std::vector<int>(c.nh), std::vector<int>(c.na),
                 std::vector<int>(c.nw)};
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t k = 0; k < entries.size(); ++k) {
            const Entry& e = entries[k];
            if (pass == 0 && !e.node.has_value && e.node.note.find("asterisks") == std::string::npos) continue;
            const std::size_t ih = k % c.nh, ia = (k / c.nh) % c.na, iw = k / (c.nh * c.na);
            if (!g.hv[ih]) { g.hv[ih] = e.height_in; g.hl[ih] = e.node.line; }
            if (!g.av[ia]) { g.av[ia] = e.angle_rad; g.al[ia] = e.node.line; }
            if (!g.wv[iw]) { g.wv[iw] = e.width_in; g.wl[iw] = e.node.line; }
        }
    }
    return g;
}

std::string order_note(const GridCounts& c) {
    return " (rows run height fastest, then angle, then width: NOHGT = " + std::to_string(c.nh) +
           ", NANG = " + std::to_string(c.na) + ", NWDTH = " + std::to_string(c.nw) + ")";
}

std::vector<double> plain(const std::vector<std::optional<double>>& v) {
    std::vector<double> out;
    for (const auto& x : v) out.push_back(*x);
    return out;
}

// Every entry must sit on the grid value of its index.
void check_on_grid(const std::vector<Entry>& entries, const GridValues& g, const GridCounts& c,
                   const std::string& file) {
    for (std::size_t k = 0; k < entries.size(); ++k) {
        const Entry& e = entries[k];
        const std::size_t ih = k % c.nh, ia = (k / c.nh) % c.na, iw = k / (c.nh * c.na);
        const std::string at = "line " + std::to_string(e.node.line);
        if (std::fabs(e.height_in - *g.hv[ih]) > grid_match_tolerance) {
            throw FileInputError(file, at, "HOVALS " + fixed(e.height_in, 2) + " is not the grid height " +
                                               fixed(*g.hv[ih], 2) + " in of obstacle " + std::to_string(k + 1) +
                                               order_note(c));
        }
        if (std::fabs(e.angle_rad - *g.av[ia]) > grid_match_tolerance) {
            throw FileInputError(file, at, "AVALS " + fixed(e.angle_rad, 2) + " is not the grid angle " +
                                               fixed(*g.av[ia], 2) + " rad of obstacle " + std::to_string(k + 1) +
                                               order_note(c));
        }
        if (std::fabs(e.width_in - *g.wv[iw]) > grid_match_tolerance) {
            throw FileInputError(file, at, "WVALS " + fixed(e.width_in, 2) + " is not the grid width " +
                                               fixed(*g.wv[iw], 2) + " in of obstacle " + std::to_string(k + 1) +
                                               order_note(c));
        }
    }
}

}  // namespace

LegacyTable parse_nrmm_table(std::string_view text, const std::string& file) {
    const std::vector<std::string> lines = models::fortran::records(text);
    const GridCounts c = read_counts(lines, file);
    std::vector<Entry> entries = read_entries(lines, c.header, file);
    const std::size_t expected = c.nh * c.na * c.nw;
    if (entries.size() != expected) {
        throw FileInputError(file, where(c.header),
                             "NOHGT x NANG x NWDTH = " + std::to_string(c.nh) + " x " + std::to_string(c.na) + " x " +
                                 std::to_string(c.nw) + " = " + std::to_string(expected) +
                                 " obstacles, but the file has " + std::to_string(entries.size()));
    }

    // Grid values per index (from printed rows where possible), then every entry checked against them.
    const GridValues g = grid_values(entries, c);
    const SortedAxis hs = sort_axis(plain(g.hv), g.hl, file, "height", "in", order_note(c));
    const SortedAxis as = sort_axis(plain(g.av), g.al, file, "angle", "rad", order_note(c));
    const SortedAxis ws = sort_axis(plain(g.wv), g.wl, file, "width", "in", order_note(c));
    check_on_grid(entries, g, c, file);

    LegacyTable table;
    table.heights_in = hs.values;
    table.angles_rad = as.values;
    table.widths_in = ws.values;
    table.nodes.resize(expected);
    for (std::size_t k = 0; k < expected; ++k) {
        const std::size_t ih = hs.new_index[k % c.nh], ia = as.new_index[(k / c.nh) % c.na],
                          iw = ws.new_index[k / (c.nh * c.na)];
        table.nodes[ih + c.nh * (ia + c.na * iw)] = std::move(entries[k].node);
    }
    return table;
}

}  // namespace sweep::models::obstacle::table
