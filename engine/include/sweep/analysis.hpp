// `sweep analyze`: sensitivity indices of a results file made from a saltelli or morris axis,
// streamed block by block (memory independent of the number of runs), and written back into the
// file under /analysis/<method>/<output>.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sweep/sensitivity.hpp"

namespace sweep {

enum class FailedBlocks { drop, refuse };

struct AnalysisRequest {
    std::filesystem::path results;
    std::string method;                // "sobol" or "morris"
    std::vector<std::string> outputs;  // /runs output columns
    BootstrapSettings bootstrap;
    FailedBlocks failed = FailedBlocks::drop;
};

// Why blocks were left out: a block with one run not clean (failed, flagged, not run) or one
// non-finite value of the output is dropped whole.
struct DroppedBlocks {
    std::uint64_t failed = 0, flagged = 0, not_run = 0, non_finite = 0;
    std::uint64_t total() const { return failed + flagged + not_run + non_finite; }
};

struct OutputAnalysis {
    std::string output;
    SobolIndices sobol;    // method sobol
    MorrisEffects morris;  // method morris
    DroppedBlocks dropped;
    std::uint64_t blocks_used = 0;
};

struct AnalysisReport {
    std::string method, estimator, design_pointer;
    std::vector<std::string> inputs;
    std::uint64_t blocks = 0, runs_per_block = 0;
    bool second_order = false;
    double delta = 0.0;  // morris
    unsigned levels = 0;
    BootstrapSettings bootstrap;
    std::vector<OutputAnalysis> outputs;
};

// Reads and estimates. Throws InputError for a file without a matching design, an unknown output,
// or (FailedBlocks::refuse) any dropped block; OutputError for an unreadable file.
AnalysisReport analyze_results(const AnalysisRequest& request);

// Writes /analysis/<method>/<output> for every output of `report` into `results` (replacing an
// earlier analysis of the same output) through a copy renamed into place, under the output lock.
void write_analysis(const std::filesystem::path& results, const AnalysisReport& report);

// analyze_results, then (with write_back) write_analysis holding the output lock throughout; without
// write_back no lock is taken (a read-only folder can be analysed).
AnalysisReport run_analysis(const AnalysisRequest& request, bool write_back);

}  // namespace sweep
