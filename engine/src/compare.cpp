#include "sweep/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "h5.hpp"
#include "stored_runs.hpp"
#include "sweep/error.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t block_rows = 4096;

struct Side {
    std::string path;
    std::optional<h5::File> file;
    std::optional<InputTexts> inputs;
    std::vector<std::int64_t> run_id, status;
    std::map<std::string, std::string> columns;  // name -> role
};

h5::Handle dataset(const Side& side, const std::string& name) {
    return h5::Handle(H5Dopen2(side.file->id(), name.c_str(), H5P_DEFAULT), H5Dclose, side.path + ": /" + name);
}

void open_side(Side& side, const fs::path& path) {
    side.path = path.string();
    side.file.emplace(h5::File::open_read(side.path));
    if (h5::read_attr_string(side.file->id(), "format") != "sweep-results") {
        throw FileInputError(side.path, "", "not a sweep results file (no format = \"sweep-results\" attribute on /)");
    }
    if (!InputTexts::present(side.file->id())) {
        throw FileInputError(side.path, "",
                             "holds no run inputs (/inputs: written by an older sweep, or not a complete results file): "
                             "its runs cannot be matched by input");
    }
    side.inputs.emplace(side.file->id(), side.path);
    side.run_id = h5::read_int64(dataset(side, "runs/run_id").id(), side.path + ": /runs/run_id");
    side.status = h5::read_int64(dataset(side, "runs/status").id(), side.path + ": /runs/status");
    if (side.run_id.size() != side.inputs->hashes().size() || side.status.size() != side.run_id.size()) {
        throw FileInputError(side.path, "", "/runs and /inputs differ in length");
    }
    h5::Handle runs = h5::open_group(side.file->id(), "runs", side.path);
    for (const auto& name : h5::member_names(runs.id(), side.path)) {
        h5::Handle d = dataset(side, "runs/" + name);
        const auto role = h5::read_attr_string(d.id(), "role");
        side.columns[name] = role == "output" && h5::is_string(d.id()) ? "string output" : role;
    }
}

// Pairs (row in A, row in B) of equal input; duplicates pair up in row order.
std::vector<std::pair<std::uint64_t, std::uint64_t>> match_rows(const Side& a, const Side& b) {
    std::multimap<std::uint64_t, std::uint64_t> by_hash;
    for (std::uint64_t r = 0; r < b.inputs->hashes().size(); ++r) by_hash.emplace(b.inputs->hashes()[r], r);
    std::vector<std::pair<std::uint64_t, std::uint64_t>> pairs;
    std::vector<bool> taken(b.inputs->hashes().size(), false);
    const auto rows = a.inputs->hashes().size();
    for (std::uint64_t first = 0; first < rows; first += block_rows) {
        std::vector<std::uint64_t> a_rows;
        std::set<std::uint64_t> b_rows;
        for (std::uint64_t r = first; r < std::min<std::uint64_t>(rows, first + block_rows); ++r) {
            const auto [lo, hi] = by_hash.equal_range(a.inputs->hashes()[r]);
            if (lo == hi) continue;
            a_rows.push_back(r);
            for (auto it = lo; it != hi; ++it) b_rows.insert(it->second);
        }
        if (a_rows.empty()) continue;
        const auto a_texts = a.inputs->texts(a_rows);
        const auto b_texts = b.inputs->texts({b_rows.begin(), b_rows.end()});
        for (auto r : a_rows) {
            const auto [lo, hi] = by_hash.equal_range(a.inputs->hashes()[r]);
            for (auto it = lo; it != hi; ++it) {
                if (taken[it->second] || b_texts.at(it->second) != a_texts.at(r)) continue;
                taken[it->second] = true;
                pairs.emplace_back(r, it->second);
                break;
            }
        }
    }
    return pairs;
}

std::vector<double> numbers(const Side& side, const std::string& column) {
    return h5::read_doubles(dataset(side, "runs/" + column).id(), side.path + ": /runs/" + column);
}

// "speed_mph=40, crossing.ramp_rise_in=2": the swept parameters of A's row.
std::string where(const Side& a, std::uint64_t row) {
    std::string out;
    for (const auto& [name, role] : a.columns) {
        if (role != "parameter") continue;
        h5::Handle d = dataset(a, "runs/" + name);
        std::string value;
        if (h5::is_string(d.id())) {
            const auto v = h5::read_string_rows(d.id(), row, 1, a.path);
            if (v.empty()) continue;
            value = v.front();
        } else {
            double x = 0;
            h5::read_rows(d.id(), h5::Type::f64, row, 1, &x, a.path);
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.17g", x);
            value = buffer;
        }
        out += (out.empty() ? "" : ", ") + name + "=" + value;
    }
    return out;
}

ColumnDifference difference(const Side& a, const Side& b, const std::string& column,
                            const std::vector<std::pair<std::uint64_t, std::uint64_t>>& pairs) {
    ColumnDifference d{column};
    const auto va = numbers(a, column), vb = numbers(b, column);
    std::int64_t abs_at = -1, rel_at = -1;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const double x = va[pairs[k].first], y = vb[pairs[k].second];
        if (std::isnan(x) && std::isnan(y)) continue;
        double abs = std::abs(x - y), rel = 0.0;
        if (std::isnan(x) || std::isnan(y))
            abs = rel = std::numeric_limits<double>::infinity();
        else if (x != y)
            rel = abs / std::max(std::abs(x), std::abs(y));
        if (x == y) abs = 0.0;  // equal infinities
        if (abs > d.max_abs) d.max_abs = abs, abs_at = static_cast<std::int64_t>(k);
        if (rel > d.max_rel) d.max_rel = rel, rel_at = static_cast<std::int64_t>(k);
    }
    if (abs_at >= 0) {
        const auto [ra, rb] = pairs[static_cast<std::size_t>(abs_at)];
        d.abs_run_a = a.run_id[ra], d.abs_run_b = b.run_id[rb], d.abs_where = where(a, ra);
    }
    if (rel_at >= 0) {
        const auto [ra, rb] = pairs[static_cast<std::size_t>(rel_at)];
        d.rel_run_a = a.run_id[ra], d.rel_run_b = b.run_id[rb], d.rel_where = where(a, ra);
    }
    return d;
}

}  // namespace

Comparison compare_results(const fs::path& path_a, const fs::path& path_b) {
    Side a, b;
    open_side(a, path_a);
    open_side(b, path_b);
    Comparison c;
    c.rows_a = a.run_id.size();
    c.rows_b = b.run_id.size();
    const auto pairs = match_rows(a, b);
    c.common = pairs.size();
    c.only_a = c.rows_a - c.common;
    c.only_b = c.rows_b - c.common;
    for (const auto& [ra, rb] : pairs) c.status_differs += a.status[ra] != b.status[rb] ? 1 : 0;
    for (const auto& [name, role] : a.columns) {
        if (role != "output") continue;
        const auto it = b.columns.find(name);
        if (it == b.columns.end() || it->second != "output")
            c.columns_only_a.push_back(name);
        else
            c.columns.push_back(difference(a, b, name, pairs));
    }
    for (const auto& [name, role] : b.columns) {
        if (role == "output" && (!a.columns.count(name) || a.columns.at(name) != "output")) c.columns_only_b.push_back(name);
    }
    return c;
}

}  // namespace sweep
