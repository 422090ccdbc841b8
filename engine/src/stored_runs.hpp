// One results file offered for reuse (`sweep run --reuse FILE`): its runs' identity hashes, texts and
// results, read as finished run records. Internal to reuse.cpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "h5.hpp"
#include "sweep/results.hpp"

namespace sweep {

// A results file's /inputs: each row's identity hash, and its text read on demand.
class InputTexts {
public:
    InputTexts(hid_t file, const std::string& path);  // throws OutputError when /inputs is damaged
    static bool present(hid_t file);
    const std::vector<std::uint64_t>& hashes() const noexcept { return hashes_; }
    // The identity texts of `rows` (ascending), read span by span.
    std::map<std::uint64_t, std::string> texts(const std::vector<std::uint64_t>& rows) const;

private:
    std::string path_;
    std::vector<std::uint64_t> hashes_, offsets_;
    h5::Handle text_;
};

class StoredRuns {
public:
    // `strict`: a file that is no results file is an error (else, for a folder's members, a note).
    // A file of another model or version, without run inputs or without the series the study stores
    // is usable() == false with a note saying why.
    StoredRuns(const std::filesystem::path& path, const Model& model, bool want_series, bool reuse_failed, bool strict);

    const std::filesystem::path& path() const noexcept { return path_; }
    bool usable() const noexcept { return usable_; }
    const std::string& note() const noexcept { return note_; }

    // Rows whose identity hash is `hash` (and whose status may be reused), ascending, at most `limit`.
    std::vector<std::uint64_t> candidates(std::uint64_t hash, std::size_t limit) const;
    // The identity texts of `rows` (ascending).
    std::map<std::uint64_t, std::string> texts(const std::vector<std::uint64_t>& rows) const { return inputs_->texts(rows); }
    // The finished runs stored in `rows` (ascending): status, wall_s, outputs, series, reason.
    std::vector<RunRecord> records(const std::vector<std::uint64_t>& rows);

private:
    struct OutputColumn {
        h5::Handle dataset;
        std::uint32_t output = 0;
        std::int32_t index = -1;
    };
    struct SeriesColumns {
        std::uint32_t series = 0;
        h5::Handle offsets, values;
    };
    void open_columns(const Model& model, bool want_series);
    void fill_block(std::uint64_t lo, std::uint64_t hi, const std::vector<std::uint64_t>& rows, std::size_t first,
                    std::vector<RunRecord>& out);

    std::filesystem::path path_;
    bool usable_ = false;
    std::string note_;
    std::optional<h5::File> file_;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> index_;  // (hash, row), sorted
    std::optional<InputTexts> inputs_;
    std::vector<std::int64_t> run_ids_;
    h5::Handle status_, wall_;
    std::vector<OutputColumn> outputs_;
    std::vector<SeriesColumns> series_;
    std::map<std::int64_t, std::pair<std::string, std::string>> reasons_;  // run_id -> (outcome or flag code, message)
};

// Consecutive runs of sorted rows whose gaps are at most `gap`: [first, last] pairs, read as one span each.
std::vector<std::pair<std::uint64_t, std::uint64_t>> spans(const std::vector<std::uint64_t>& sorted_rows, std::uint64_t gap);

}  // namespace sweep
