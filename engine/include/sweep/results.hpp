// Results files (design.md §3): the writer the runner feeds, and the reader `info`, `export` and
// model commands use. The writer is used by exactly one thread.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/axes.hpp"
#include "sweep/model.hpp"
#include "sweep/study.hpp"

namespace sweep {

enum class RunStatus : std::int8_t { ok = 0, failed = 1, not_run = 2 };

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

struct RunRecord {
    std::uint64_t run_id = 0;
    std::uint64_t point_hash = 0;
    RunStatus status = RunStatus::ok;
    double wall_s = 0.0;
    RunResult result;
};

class ResultsWriter {
public:
    // Writes to a temporary file beside `path`; close() renames it into place, so `path` only ever
    // appears complete.
    ResultsWriter(std::filesystem::path path, const Study& study, const Model& model, const RunPlan& plan,
                  Selection selection, nlohmann::json provenance);
    ~ResultsWriter();  // an unclosed writer removes its temporary file
    ResultsWriter(const ResultsWriter&) = delete;
    ResultsWriter& operator=(const ResultsWriter&) = delete;

    void add(RunRecord&& record);
    // Flushes every row (rows never added are stored as not run), writes /failures, /tables and the
    // final provenance attributes, then renames into place.
    void close(const nlohmann::json& final_provenance);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// A column of /runs with its attributes.
struct ColumnInfo {
    std::string name;
    std::string units;
    std::string role;
    std::string description;
    bool is_string = false;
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
    std::vector<ColumnInfo> columns;
    std::uint64_t ok = 0, failed = 0, not_run = 0;
};

ResultsSummary read_summary(const std::filesystem::path& path);
ResultsTable read_table(const std::filesystem::path& path);  // numeric columns + failures
// All /runs columns as text (numbers with %.17g), for export.
void export_csv(const std::filesystem::path& path, std::ostream& out, const std::vector<std::string>& columns);

}  // namespace sweep
