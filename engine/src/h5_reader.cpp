// Reading results files back: summaries for `sweep info`, numeric tables for model commands,
// flat CSV for `sweep export`.
#include <algorithm>
#include <cstdio>
#include <map>
#include <ostream>

#include "columns.hpp"
#include "h5.hpp"
#include "layout.hpp"
#include "sweep/results.hpp"
#include "sweep/study_io.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

struct Opened {
    h5::File file;
    h5::Handle runs;
};

Opened open_results(const fs::path& path) {
    Opened o;
    o.file = h5::File::open_read(path.string());
    if (h5::read_attr_string(o.file.id(), "format") != "sweep-results") {
        throw OutputError(path.string() + ": not a sweep results file (no format = \"sweep-results\" attribute on /)");
    }
    if (!h5::exists(o.file.id(), "runs")) throw OutputError(path.string() + ": /runs is missing");
    o.runs = h5::open_group(o.file.id(), "runs", path.string());
    return o;
}

h5::Handle open_dataset(hid_t parent, const std::string& name, const std::string& what) {
    return h5::Handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "opening " + what);
}

constexpr std::uintmax_t table_check_limit_bytes = 32u << 20;

// The damage check's child reads a file the ways the commands do (errors are theirs to report).
void read_like_the_commands(const std::string& path) {
    try { static_cast<void>(read_summary(path)); } catch (const std::exception&) {}
    // read_table holds every numeric column in memory: only for files that make that small (the
    // walk that follows reads every dataset anyway, a slab at a time, as export does).
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (!ec && size < table_check_limit_bytes) {
        try {
            static_cast<void>(read_table(path));
        } catch (const std::exception&) {}
    }
    // study_from_results's HDF5 reads, not its parse: JSON is not HDF5's to crash on, and a design
    // axis's values (laid out by the parse) grow with the runs
    try { static_cast<void>(read_stored_study(path)); } catch (const std::exception&) {}
}
[[maybe_unused]] const bool readers_registered = [] {
    h5::set_damage_check_readers(read_like_the_commands);
    return true;
}();

// /provenance/parts/0, 1, ...: each merged part's provenance, in part order.
json read_parts(hid_t provenance, const std::string& file) {
    h5::Handle group = h5::open_group(provenance, "parts", file);
    std::vector<std::pair<std::uint64_t, std::string>> names;
    for (const auto& name : h5::member_names(group.id(), file)) {
        if (!name.empty() && name.size() < 19 && name.find_first_not_of("0123456789") == std::string::npos) names.emplace_back(std::stoull(name), name);
    }
    std::sort(names.begin(), names.end());
    json parts = json::array();
    for (const auto& [k, name] : names) {
        h5::Handle one = h5::open_group(group.id(), name, file);
        parts.push_back(layout::read_attrs(one.id()));
    }
    return parts;
}

// A block at a time: a 10^7-run file's status column whole would be 80 MB of int64.
void count_statuses(hid_t status, const std::string& what, ResultsSummary& s) {
    const std::uint64_t rows = h5::length(status);
    std::vector<std::int64_t> block;
    for (std::uint64_t first = 0; first < rows; first += 65536) {
        block.resize(std::min<std::uint64_t>(65536, rows - first));
        h5::read_rows(status, h5::Type::i64, first, block.size(), block.data(), what);
        for (auto v : block) {
            if (v == static_cast<std::int64_t>(RunStatus::ok))
                ++s.ok;
            else if (v == static_cast<std::int64_t>(RunStatus::failed))
                ++s.failed;
            else if (v == static_cast<std::int64_t>(RunStatus::flagged))
                ++s.flagged;
            else
                ++s.not_run;
        }
    }
    s.rows = s.ok + s.failed + s.not_run + s.flagged;
}

// A column's values as `info` and `export --format json` name them.
std::string value_type(hid_t dataset) {
    switch (columns::type_of(dataset)) {
    case h5::Type::f64: return "number";
    case h5::Type::str: return "string";
    case h5::Type::b8: return "boolean";
    case h5::Type::i64:
    case h5::Type::u64:
    case h5::Type::i8: return "integer";
    }
    return "number";
}

}  // namespace

void check_not_damaged(const std::vector<fs::path>& files) {
    h5::check_not_damaged(std::vector<std::string>(files.begin(), files.end()));
}

ResultsSummary read_summary(const fs::path& path) {
    auto o = open_results(path);
    ResultsSummary s;
    s.path = path.string();
    s.format = h5::read_attr_string(o.file.id(), "format");
    s.format_version = static_cast<std::int64_t>(h5::read_attr_number(o.file.id(), "format_version").value_or(0));
    {
        h5::Handle study = h5::open_group(o.file.id(), "study", path.string());
        h5::Handle text = open_dataset(study.id(), "json", path.string() + ": /study/json");
        const auto strings = h5::read_strings(text.id(), path.string() + ": /study/json");
        try {
            s.study = json::parse(strings.empty() ? "{}" : strings.front());
        } catch (const json::exception& e) {
            throw OutputError(path.string() + ": /study/json is not JSON, the file is damaged (" + e.what() + ")");
        }
        s.study_sha256 = h5::read_attr_string(study.id(), "sha256");
        s.model = h5::read_attr_string(study.id(), "model");
        s.model_version = h5::read_attr_string(study.id(), "model_version");
        s.run_count = static_cast<std::uint64_t>(h5::read_attr_number(study.id(), "run_count").value_or(0));
    }
    if (h5::exists(o.file.id(), "provenance")) {
        h5::Handle prov = h5::open_group(o.file.id(), "provenance", path.string());
        s.provenance = layout::read_attrs(prov.id());
        if (h5::exists(prov.id(), "parts")) s.parts = read_parts(prov.id(), path.string());
    }
    for (const auto& name : h5::member_names(o.runs.id(), path.string())) {
        h5::Handle d = open_dataset(o.runs.id(), name, path.string() + ": /runs/" + name);
        s.columns.push_back({name, h5::read_attr_string(d.id(), "units"), h5::read_attr_string(d.id(), "role"),
                             h5::read_attr_string(d.id(), "description"), h5::is_string(d.id()), value_type(d.id())});
        if (name == "status") count_statuses(d.id(), path.string() + ": /runs/status", s);
    }
    return s;
}

ResultsTable read_table(const fs::path& path) {
    const auto summary = read_summary(path);
    auto o = open_results(path);
    ResultsTable t;
    t.study = summary.study;
    t.model = summary.model;
    for (const auto& c : summary.columns) {
        h5::Handle d = open_dataset(o.runs.id(), c.name, path.string() + ": /runs/" + c.name);
        if (c.name == "run_id") t.run_id = h5::read_int64(d.id(), path.string() + ": /runs/run_id");
        if (c.name == "status") {
            for (auto v : h5::read_int64(d.id(), path.string() + ": /runs/status")) t.status.push_back(static_cast<int>(v));
        }
        if (c.is_string) continue;
        t.columns.push_back(c.name);
        t.units.push_back(c.units);
        t.data.push_back(h5::read_doubles(d.id(), path.string() + ": /runs/" + c.name));
    }
    t.failure_message.assign(t.run_id.size(), "");
    t.failure_code.assign(t.run_id.size(), "");
    if (h5::exists(o.file.id(), "failures/run_id")) {
        h5::Handle ids = open_dataset(o.file.id(), "failures/run_id", path.string() + ": /failures/run_id");
        h5::Handle messages = open_dataset(o.file.id(), "failures/message", path.string() + ": /failures/message");
        const auto id = h5::read_int64(ids.id(), path.string() + ": /failures/run_id");
        const auto message = h5::read_strings(messages.id(), path.string() + ": /failures/message");
        std::vector<std::string> code;
        if (h5::exists(o.file.id(), "failures/outcome")) {
            h5::Handle outcomes = open_dataset(o.file.id(), "failures/outcome", path.string() + ": /failures/outcome");
            code = h5::read_strings(outcomes.id(), path.string() + ": /failures/outcome");
        }
        std::map<std::int64_t, std::size_t> row_of;
        for (std::size_t r = 0; r < t.run_id.size(); ++r) row_of[t.run_id[r]] = r;
        for (std::size_t i = 0; i < id.size() && i < message.size(); ++i) {
            auto it = row_of.find(id[i]);
            if (it == row_of.end()) continue;
            t.failure_message[it->second] = message[i];
            if (i < code.size()) t.failure_code[it->second] = code[i];
        }
    }
    return t;
}

std::vector<std::pair<std::int64_t, double>> slowest_runs(const fs::path& path, std::size_t n) {
    auto o = open_results(path);
    std::vector<std::pair<std::int64_t, double>> top;  // kept sorted, slowest first
    if (!h5::exists(o.runs.id(), "wall_s") || !h5::exists(o.runs.id(), "run_id")) return top;
    h5::Handle wall = open_dataset(o.runs.id(), "wall_s", path.string() + ": /runs/wall_s");
    h5::Handle ids = open_dataset(o.runs.id(), "run_id", path.string() + ": /runs/run_id");
    const std::uint64_t rows = std::min(h5::length(wall.id()), h5::length(ids.id()));
    std::vector<double> w;
    std::vector<std::int64_t> id;
    for (std::uint64_t first = 0; first < rows; first += 65536) {
        const auto count = std::min<std::uint64_t>(65536, rows - first);
        w.resize(count);
        id.resize(count);
        h5::read_rows(wall.id(), h5::Type::f64, first, count, w.data(), path.string() + ": /runs/wall_s");
        h5::read_rows(ids.id(), h5::Type::i64, first, count, id.data(), path.string() + ": /runs/run_id");
        for (std::size_t i = 0; i < count; ++i) {
            if (!(w[i] >= 0) || (top.size() == n && w[i] <= top.back().second)) continue;
            auto at = std::find_if(top.begin(), top.end(), [&](const auto& t) { return w[i] > t.second; });
            top.insert(at, {id[i], w[i]});
            if (top.size() > n) top.pop_back();
        }
    }
    return top;
}

}  // namespace sweep
