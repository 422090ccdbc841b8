// Reusing finished runs (`sweep run STUDY --reuse OLD.h5`): a run of the study whose complete model
// input (the canonical JSON, every $ref inlined, and the size and sha256 of every file it reads) and
// model name and version equal a run stored in a results file is copied from there (outputs,
// series, status, reason, wall_s) instead of being computed. Equality is decided on the stored
// input text; the stored hash only finds the candidates.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/results.hpp"

namespace sweep {

struct ReuseSource {
    std::filesystem::path path;
    std::uint64_t runs = 0;  // reused from it
    std::string note;        // why none of its runs could be (another model version, no stored inputs, ...)
};

struct ReuseReport {
    std::vector<ReuseSource> sources;
    std::uint64_t reused = 0, failed = 0, flagged = 0;  // failed and flagged: of `reused`
    bool interrupted = false;
};

struct ReuseRequest {
    std::vector<std::filesystem::path> paths;  // results files, or folders of them (their *.h5, by name)
    bool reuse_failed = false;                 // failed and flagged runs too
    unsigned threads = 0;                      // for building the identity texts; 0: every core
    const std::atomic<bool>* interrupt = nullptr;
};

// The results files named: folders expanded to their *.h5 files by name, each file once. Throws
// InputError ("--reuse") for a path that does not exist.
std::vector<std::filesystem::path> reuse_files(const std::vector<std::filesystem::path>& given);

// For every selection row not yet `done`: the first stored run (files in order, rows ascending)
// of equal identity. Each is handed to `sink` as a finished record of this study (run_id order)
// and marked done.
ReuseReport reuse_runs(const StudyContext& context, const ReuseRequest& request, std::vector<bool>& done,
                       const std::function<void(RunRecord&&)>& sink);

// The provenance of reuse, as /provenance stores it: reused_from = [{"file": F, "runs": N}, ...].
std::string reuse_provenance(const std::vector<ReuseSource>& sources);
// Sums the parts' computed, reused and reused_from (per file) into a merge's provenance; adds
// nothing when no part reused a run.
void sum_reuse_provenance(nlohmann::json& merged, const std::vector<nlohmann::json>& part_provenances);

}  // namespace sweep
