// `sweep run` as the engine does it: one study file from load to results file. Load, validate,
// bind the run identity, lock the output, settle an existing output, open the journal, run, assemble
// the results file and write its provenance. The caller parses options, prints and owns signals.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sweep/registry.hpp"
#include "sweep/overrides.hpp"
#include "sweep/reuse.hpp"
#include "sweep/runner.hpp"
#include "sweep/validate.hpp"

namespace sweep {

struct StudyRunRequest {
    std::filesystem::path study;
    std::string output;  // empty: the study's "output", else STUDY.h5 (a shard's name added)
    std::string shard;   // "K/N", empty for the whole study
    unsigned threads = 0;  // 0: every core
    bool force = false;
    bool resume = false;
    bool fail_fast = false;
    bool no_journal = false;
    bool allow_ref_outside = false;
    std::optional<double> time_budget_s;  // per run; else the study's, else the model's
    std::vector<std::filesystem::path> reuse;  // results files (or folders of them) whose equal runs are copied
    bool reuse_failed = false;                 // copy their failed and flagged runs too
    StudyOverrides overrides;                  // --set / --axis
    std::string command_line;             // recorded in /provenance
    const std::atomic<bool>* interrupt = nullptr;  // set (by SIGINT) to stop taking new runs
};

// Called on the calling thread, in this order.
struct StudyRunHooks {
    std::function<void(const std::vector<ValidationWarning>&)> on_warnings;  // may throw (--strict)
    std::function<void(std::uint64_t done, std::uint64_t rows)> on_resume;    // a journal holds runs done
    std::function<void(const ReuseReport&, std::uint64_t rows)> on_reused;    // --reuse: what this session copies
    std::function<void(const Progress&)> on_progress;
    std::function<void()> on_runs_finished;  // the runner returned, before the results file is written
};

struct StudyRunOutcome {
    enum class End {
        finished,          // the results file is written (interrupted too when there was no journal)
        suspended,         // interrupted: the finished runs are safe in the journal, resumable
        complete_already,  // --resume of a complete results file of this run identity: nothing done
    };
    End end = End::finished;
    bool interrupted = false;
    std::string study_name;
    std::filesystem::path output;
    std::filesystem::path journal_folder;  // suspended
    std::uint64_t rows = 0;
    std::uint64_t ok = 0;
    std::uint64_t flagged = 0;  // in this and earlier sessions
    std::uint64_t failed = 0;   // in this and earlier sessions
    std::uint64_t not_run = 0;
    std::uint64_t safe = 0;  // suspended: runs durable in the journal
    std::uint64_t computed = 0;       // runs the model ran, in this and earlier sessions
    std::vector<ReuseSource> reused;  // per file, runs copied in this and earlier sessions
    unsigned threads = 1;
    double load_s = 0.0;
    double validate_s = 0.0;
    double wall_s = 0.0;
    double assembly_s = 0.0;
};

// Bad input (the study, --shard, an output that exists without --force, a journal or file of
// another run identity) throws InputError/FileInputError before any run starts.
StudyRunOutcome run_study_file(const StudyRunRequest& request, const Registry& registry, const StudyRunHooks& hooks);

}  // namespace sweep
