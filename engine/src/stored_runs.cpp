#include "stored_runs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "columns.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t span_gap = 64;

h5::Handle open_dataset(hid_t parent, const std::string& name, const std::string& what) {
    return h5::Handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, what);
}

template <typename T>
std::vector<T> read_span(hid_t dataset, h5::Type type, std::uint64_t first, std::uint64_t count, const std::string& what) {
    std::vector<T> out(count);
    h5::read_rows(dataset, type, first, count, out.data(), what);
    return out;
}

Outcome outcome_named(const std::string& name) {
    for (auto o : {Outcome::not_converged, Outcome::step_underflow, Outcome::diverged, Outcome::invalid_input, Outcome::timeout}) {
        if (to_string(o) == name) return o;
    }
    return Outcome::error;
}

}  // namespace

std::vector<std::pair<std::uint64_t, std::uint64_t>> spans(const std::vector<std::uint64_t>& sorted_rows, std::uint64_t gap) {
    std::vector<std::pair<std::uint64_t, std::uint64_t>> out;
    for (auto row : sorted_rows) {
        if (!out.empty() && row <= out.back().second + gap)
            out.back().second = std::max(out.back().second, row);
        else
            out.emplace_back(row, row);
    }
    return out;
}

StoredRuns::StoredRuns(const fs::path& path, const Model& model, bool want_series, bool reuse_failed, bool strict) : path_(path) {
    const std::string p = path.string();
    file_.emplace(h5::File::open_read(p));
    const hid_t root = file_->id();
    if (h5::read_attr_string(root, "format") != "sweep-results") {
        if (strict)
            throw FileInputError(p, "", "not a sweep results file (no format = \"sweep-results\" attribute on /): cannot reuse its runs");
        note_ = "not a sweep results file";
        return;
    }
    h5::Handle study = h5::open_group(root, "study", p);
    const auto name = h5::read_attr_string(study.id(), "model"), version = h5::read_attr_string(study.id(), "model_version");
    if (name != model.name() || version != model.version()) {
        note_ = "written by model " + name + " " + version + ", this study runs model " + std::string(model.name()) + " " +
                std::string(model.version());
        return;
    }
    if (!InputTexts::present(root)) {
        note_ = "holds no run inputs (/inputs: written by an older sweep, or not a complete results file)";
        return;
    }
    const bool series = want_series && !model.series().empty();
    if (series && !h5::exists(root, "series")) {
        note_ = "holds no series, which this study stores (\"outputs\": {\"series\": true})";
        return;
    }
    h5::Handle runs = h5::open_group(root, "runs", p);
    status_ = open_dataset(runs.id(), "status", p + ": /runs/status");
    wall_ = open_dataset(runs.id(), "wall_s", p + ": /runs/wall_s");
    const auto status = h5::read_int64(status_.id(), p + ": /runs/status");
    run_ids_ = h5::read_int64(open_dataset(runs.id(), "run_id", p + ": /runs/run_id").id(), p + ": /runs/run_id");
    inputs_.emplace(root, p);
    const auto& hash = inputs_->hashes();
    const auto n = status.size();
    if (hash.size() != n || run_ids_.size() != n) throw OutputError(p + ": /inputs/hash and /runs differ in length");
    for (std::size_t r = 0; r < n; ++r) {
        const auto s = static_cast<RunStatus>(status[r]);
        if (s == RunStatus::ok || (reuse_failed && (s == RunStatus::failed || s == RunStatus::flagged))) index_.emplace_back(hash[r], r);
    }
    std::sort(index_.begin(), index_.end());
    open_columns(model, series);
    usable_ = true;
}

void StoredRuns::open_columns(const Model& model, bool series) {
    const std::string p = path_.string();
    const hid_t root = file_->id();
    h5::Handle runs = h5::open_group(root, "runs", p);
    for (const auto& name : h5::member_names(runs.id(), p)) {
        h5::Handle d = open_dataset(runs.id(), name, p + ": /runs/" + name);
        if (h5::read_attr_string(d.id(), "role") != "output") continue;
        if (const auto which = columns::output_of(model, name)) outputs_.push_back({std::move(d), which->first, which->second});
    }
    if (series) {
        for (std::uint32_t s = 0; s < model.series().size(); ++s) {
            const std::string base = "series/" + model.series()[s].name;
            if (!h5::exists(root, base + "/offsets")) continue;
            series_.push_back({s, open_dataset(root, base + "/offsets", p + ": /" + base + "/offsets"),
                               open_dataset(root, base + "/values", p + ": /" + base + "/values")});
        }
    }
    if (h5::exists(root, "failures/run_id")) {
        const auto ids = h5::read_int64(open_dataset(root, "failures/run_id", p).id(), p + ": /failures/run_id");
        const auto outcome = h5::read_strings(open_dataset(root, "failures/outcome", p).id(), p + ": /failures/outcome");
        const auto message = h5::read_strings(open_dataset(root, "failures/message", p).id(), p + ": /failures/message");
        for (std::size_t i = 0; i < ids.size() && i < outcome.size() && i < message.size(); ++i)
            reasons_[ids[i]] = {outcome[i], message[i]};
    }
}

std::vector<std::uint64_t> StoredRuns::candidates(std::uint64_t hash, std::size_t limit) const {
    std::vector<std::uint64_t> rows;
    auto it = std::lower_bound(index_.begin(), index_.end(), std::make_pair(hash, std::uint64_t{0}));
    for (; it != index_.end() && it->first == hash && rows.size() < limit; ++it) rows.push_back(it->second);
    return rows;
}

InputTexts::InputTexts(hid_t file, const std::string& path) : path_(path) {
    h5::Handle hashes = open_dataset(file, "inputs/hash", path + ": /inputs/hash");
    const auto n = h5::length(hashes.id());
    hashes_.resize(n);
    h5::read_rows(hashes.id(), h5::Type::u64, 0, n, hashes_.data(), path + ": /inputs/hash");
    h5::Handle offsets = open_dataset(file, "inputs/offsets", path + ": /inputs/offsets");
    if (h5::length(offsets.id()) != n + 1) throw OutputError(path + ": /inputs/offsets does not have one row more than /inputs/hash");
    offsets_.resize(n + 1);
    h5::read_rows(offsets.id(), h5::Type::u64, 0, n + 1, offsets_.data(), path + ": /inputs/offsets");
    for (std::size_t r = 0; r < n; ++r) {
        if (offsets_[r + 1] < offsets_[r]) throw OutputError(path + ": /inputs/offsets are not ascending");
    }
    text_ = open_dataset(file, "inputs/text", path + ": /inputs/text");
    if (h5::length(text_.id()) < offsets_.back()) throw OutputError(path + ": /inputs/text is shorter than its offsets say");
}

bool InputTexts::present(hid_t file) {
    return h5::exists(file, "inputs/hash") && h5::exists(file, "inputs/offsets") && h5::exists(file, "inputs/text");
}

std::map<std::uint64_t, std::string> InputTexts::texts(const std::vector<std::uint64_t>& rows) const {
    std::map<std::uint64_t, std::string> out;
    const std::string what = path_ + ": /inputs/text";
    for (const auto& [lo, hi] : spans(rows, span_gap)) {
        const std::uint64_t begin = offsets_[lo], end = offsets_[hi + 1];
        std::string bytes(end - begin, '\0');
        h5::read_rows(text_.id(), h5::Type::i8, begin, end - begin, bytes.data(), what);
        for (auto it = std::lower_bound(rows.begin(), rows.end(), lo); it != rows.end() && *it <= hi; ++it) {
            out[*it] = bytes.substr(offsets_[*it] - begin, offsets_[*it + 1] - offsets_[*it]);
        }
    }
    return out;
}

std::vector<RunRecord> StoredRuns::records(const std::vector<std::uint64_t>& rows) {
    std::vector<RunRecord> out;
    out.reserve(rows.size());
    for (const auto& [lo, hi] : spans(rows, span_gap)) {
        const auto first = static_cast<std::size_t>(std::lower_bound(rows.begin(), rows.end(), lo) - rows.begin());
        fill_block(lo, hi, rows, first, out);
    }
    return out;
}

// The records of rows[first...] that lie in [lo, hi], read as one span of every column.
void StoredRuns::fill_block(std::uint64_t lo, std::uint64_t hi, const std::vector<std::uint64_t>& rows, std::size_t first,
                            std::vector<RunRecord>& out) {
    const std::string p = path_.string();
    const std::uint64_t n = hi - lo + 1;
    const auto status = read_span<std::int8_t>(status_.id(), h5::Type::i8, lo, n, p + ": /runs/status");
    const auto wall = read_span<double>(wall_.id(), h5::Type::f64, lo, n, p + ": /runs/wall_s");
    std::vector<std::vector<double>> values;
    for (const auto& c : outputs_) values.push_back(read_span<double>(c.dataset.id(), h5::Type::f64, lo, n, p + ": /runs"));
    std::vector<std::vector<std::uint64_t>> series_offsets;
    std::vector<std::vector<double>> series_values;
    for (const auto& s : series_) {
        series_offsets.push_back(read_span<std::uint64_t>(s.offsets.id(), h5::Type::u64, lo, n + 1, p + ": series offsets"));
        const auto& o = series_offsets.back();
        series_values.push_back(read_span<double>(s.values.id(), h5::Type::f64, o.front(), o.back() - o.front(), p + ": series values"));
    }
    for (std::size_t k = first; k < rows.size() && rows[k] <= hi; ++k) {
        const std::uint64_t i = rows[k] - lo;
        RunRecord r;
        r.status = static_cast<RunStatus>(status[i]);
        r.wall_s = wall[i];
        // An indexed output (e.g. coupler 3) was emitted when any output of that index has a number.
        std::set<std::int32_t> emitted;
        for (std::size_t c = 0; c < outputs_.size(); ++c) {
            if (outputs_[c].index >= 0 && !std::isnan(values[c][i])) emitted.insert(outputs_[c].index);
        }
        for (std::size_t c = 0; c < outputs_.size(); ++c) {
            const bool keep = outputs_[c].index < 0 ? !std::isnan(values[c][i]) : emitted.count(outputs_[c].index) > 0;
            if (keep) r.result.scalars.push_back({outputs_[c].output, outputs_[c].index, values[c][i]});
        }
        for (std::size_t s = 0; s < series_.size(); ++s) {
            const auto& o = series_offsets[s];
            const auto begin = series_values[s].begin() + static_cast<std::ptrdiff_t>(o[i] - o.front());
            const auto end = series_values[s].begin() + static_cast<std::ptrdiff_t>(o[i + 1] - o.front());
            if (begin != end) r.result.series.push_back({series_[s].series, std::vector<double>(begin, end)});
        }
        if (r.status == RunStatus::failed || r.status == RunStatus::flagged) {
            const auto reason = reasons_.find(run_ids_[rows[k]]);
            const std::string code = reason == reasons_.end() ? "" : reason->second.first;
            r.result.message = reason == reasons_.end() ? "" : reason->second.second;
            if (r.status == RunStatus::failed)
                r.result.outcome = outcome_named(code);
            else
                r.result.flag_code = code;
        }
        out.push_back(std::move(r));
    }
}

}  // namespace sweep
