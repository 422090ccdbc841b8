// Results files (README, "Results file layout"): writing parts, assembling them into complete files, and reading
// them back for `info`, `export`, `merge` and model commands. One thread at a time uses HDF5.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/axes.hpp"
#include "sweep/model.hpp"
#include "sweep/study.hpp"

namespace sweep {

// flagged: completed, numbers stored as the original program would print them, but the model (or
// a non-finite output) says they are not reliable; the reason is in /failures beside failures'.
enum class RunStatus : std::int8_t { ok = 0, failed = 1, not_run = 2, flagged = 3 };
inline std::string_view to_string(RunStatus status) {
    switch (status) {
    case RunStatus::ok: return "ok";
    case RunStatus::failed: return "failed";
    case RunStatus::not_run: return "not run";
    case RunStatus::flagged: return "flagged";
    }
    return "unknown";
}

// Which runs a file holds: run_id = shard_index + row * shard_count (round-robin shards).
struct Selection {
    std::uint64_t run_count = 0;  // of the whole study
    std::uint64_t shard_index = 0;
    std::uint64_t shard_count = 1;

    std::uint64_t rows() const {
        return run_count > shard_index ? (run_count - shard_index + shard_count - 1) / shard_count : 0;
    }
    std::uint64_t run_id(std::uint64_t row) const { return shard_index + row * shard_count; }
    std::uint64_t row(std::uint64_t run_id) const { return (run_id - shard_index) / shard_count; }
    bool whole() const { return shard_count == 1; }
};

// One study as this process runs it: the study, its model, the validated plan and the selection of
// its runs. What the journal, the part writer and the run pipeline share.
struct StudyContext {
    const Study& study;
    const Model& model;
    const RunPlan& plan;
    Selection selection;
};

struct RunRecord {
    std::uint64_t run_id = 0;
    std::uint64_t point_hash = 0;
    RunStatus status = RunStatus::ok;
    double wall_s = 0.0;
    RunResult result;
};

// Writes finished runs as one results file, atomically (temporary name, fsync, rename). With
// `fill_selection`, every run of the selection gets a row (absent ones as not run) and the file is
// complete; without, it is a journal batch holding just these runs.
void write_part(const std::filesystem::path& path, const StudyContext& context, std::vector<RunRecord> records,
                const nlohmann::json& provenance, bool fill_selection);

struct AssembleOptions {
    bool allow_missing = false;         // runs in no part become "not run" rows instead of an error
    bool keep_part_provenance = false;  // /provenance/parts/<k>: each part's provenance (merge)
    unsigned threads = 1;               // >= 2: the columns' chunks are compressed on a second thread
};

struct AssembleReport {
    std::uint64_t rows = 0;
    std::uint64_t not_run = 0;
    std::vector<std::uint64_t> missing;    // run_ids in no part
    std::vector<std::uint64_t> duplicate;  // run_ids in more than one part
};

// Combines parts (journal batches, shard files) of one study into a complete file for `selection`.
// Refuses parts of another study (sha256) or model version, and duplicate run_ids; missing run_ids
// too unless allowed. Streams block by block: memory stays flat.
AssembleReport assemble(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& out, const Study& study,
                        const Model& model, const RunPlan& plan, const Selection& selection,
                        const nlohmann::json& provenance, const AssembleOptions& options);

// A column of /runs with its attributes.
struct ColumnInfo {
    std::string name;
    std::string units;
    std::string role;
    std::string description;
    bool is_string = false;
    // As stored: "number" (float64), "integer" (int64; an output's missing cells hold
    // `missing_value`), "unsigned" (point_hash), "boolean", "code" (status, int8) or "text".
    std::string type;
};

struct ResultsSummary {
    std::string path;
    std::string format;
    std::int64_t format_version = 0;
    nlohmann::json study;             // /study/json parsed
    std::string study_sha256;
    std::string model;
    std::string model_version;
    std::uint64_t run_count = 0;      // of the study
    std::uint64_t rows = 0;           // in this file
    nlohmann::json provenance;        // every /provenance attribute
    nlohmann::json parts = nlohmann::json::array();  // a merged file's /provenance/parts/<k> attributes, k = 0, 1, ...
    std::vector<ColumnInfo> columns;
    std::uint64_t ok = 0, failed = 0, not_run = 0, flagged = 0;
};

ResultsSummary read_summary(const std::filesystem::path& path);
// The damaged-file check every read makes (README, reliability), for many files by one reading
// process: a merge's parts are checked with one fork, not one each. Throws naming the first damaged.
void check_not_damaged(const std::vector<std::filesystem::path>& files);
ResultsTable read_table(const std::filesystem::path& path);  // numeric columns + failures
// The `n` runs with the largest wall_s, slowest first, as (run_id, wall_s); read a block of rows at
// a time, so a 10^7-run file costs no more memory than a small one. Empty without wall_s.
std::vector<std::pair<std::int64_t, double>> slowest_runs(const std::filesystem::path& path, std::size_t n);

}  // namespace sweep
