// Each run's complete input, stored in a complete results file so that a later study can reuse the
// run (`sweep run --reuse`): its identity text is the canonical JSON of the model input, then one
// line per file the run reads ("path size sha256"). The text decides; its hash only finds
// candidates, so two inputs that collide in the hash are still told apart.
//
//   /inputs/hash     u64 per row: FNV-1a 64 of the row's identity text
//   /inputs/offsets  u64, rows + 1: row r's text is text[offsets[r], offsets[r + 1])
//   /inputs/text     the texts end to end (bytes, deflated)
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "h5.hpp"
#include "sweep/identity.hpp"
#include "sweep/results.hpp"

namespace sweep::run_inputs {

// Builds the identity texts of a study's runs; text() may be called from several threads, each
// with its own `work` (RunPlan::fill_input).
class Texts {
public:
    Texts(const Study& study, const Model& model, const RunPlan& plan);
    std::string text(std::uint64_t run_id, json& work) const;
    // The texts of `run_ids`, built on up to `threads` threads (deterministic whatever the count).
    std::vector<std::string> texts(const std::vector<std::uint64_t>& run_ids, unsigned threads) const;

private:
    const RunPlan& plan_;
    RunFileFinder finder_;
    std::map<std::string, InputFile> known_;  // the study's input files, as its identity hashed them
};

std::uint64_t hash(const std::string& text);

// Writes /inputs for every row of the selection (a complete file).
void write(const h5::File& file, const Study& study, const Model& model, const RunPlan& plan, const Selection& selection, unsigned threads);

}  // namespace sweep::run_inputs
