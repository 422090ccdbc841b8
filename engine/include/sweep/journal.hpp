// The journal that makes a study crash-safe: finished runs become durable in batch files under
// OUT.h5.partial/ while the study runs (each written under a temporary name, fsynced and renamed, so
// a batch is either whole or absent); the final OUT.h5 is assembled from them at the end. kill -9
// at any moment loses at most the runs not yet in a batch (at most about a second of work).
//
//   OUT.h5.partial/journal.json      the study (inlined), its sha256 and run identity (the input
//                                    files' sha256 too), the model version, the shard
//   OUT.h5.partial/session-N.json    provenance of each `sweep run` / `--resume` that worked on it
//   OUT.h5.partial/batch-N-M.h5      results-format files holding some runs each
// The caller holds the output's lock (sweep/output_lock.hpp) while a Journal exists.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/axes.hpp"
#include "sweep/model.hpp"
#include "sweep/results.hpp"
#include "sweep/study.hpp"

namespace sweep {

class Journal {
public:
    enum class Mode { create, resume };

    static std::filesystem::path folder_for(const std::filesystem::path& out);

    // create: refuses an existing journal unless `force` (then starts over). resume: continues the
    // journal if there is one (refusing one of another run identity, naming what changed: the
    // model, the study's runs, an input file), else starts. The study must have its identity bound.
    Journal(const std::filesystem::path& out, const StudyContext& context, Mode mode, bool force,
            const nlohmann::json& session_provenance);
    Journal(const Journal&) = delete;
    Journal& operator=(const Journal&) = delete;

    const std::filesystem::path& folder() const noexcept { return folder_; }
    const std::vector<bool>& done() const noexcept { return done_; }  // per selection row
    std::uint64_t done_count() const noexcept { return done_count_; }
    std::uint64_t done_failed() const noexcept { return done_failed_; }  // of done_count(), failed in earlier sessions
    std::uint64_t done_flagged() const noexcept { return done_flagged_; }  // of done_count(), flagged in earlier sessions
    std::size_t sessions() const noexcept { return sessions_.size(); }
    const nlohmann::json& session_provenance() const noexcept { return sessions_; }

    void write_batch(std::vector<RunRecord> records);
    std::vector<std::filesystem::path> batches() const;
    void remove();  // after the final file is in place

private:
    void check_resumable(const nlohmann::json& old) const;
    void read_batches();

    std::filesystem::path folder_;
    const Study& study_;
    const Model& model_;
    const RunPlan& plan_;
    Selection selection_;
    std::vector<bool> done_;
    std::uint64_t done_count_ = 0;
    std::uint64_t done_failed_ = 0;
    std::uint64_t done_flagged_ = 0;
    nlohmann::json sessions_ = nlohmann::json::array();
    std::size_t session_ = 0;
    std::size_t next_batch_ = 0;
};

// What `sweep info` says of a journal folder: the study and how many runs are durable.
struct JournalSummary {
    nlohmann::json manifest;
    std::uint64_t durable = 0;
    std::uint64_t failed = 0;
    std::size_t batches = 0;
    std::size_t sessions = 0;
};
JournalSummary read_journal(const std::filesystem::path& folder);

}  // namespace sweep
