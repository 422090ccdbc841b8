// The study a results file was made from, read back (for merge and submit of existing results).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "sweep/study.hpp"

namespace sweep {

// What /study (and /provenance's input_files) of a results file hold, as stored: every HDF5 read
// study_from_results makes, without parsing the study (whose design axes can be large).
struct StoredStudy {
    std::string file, folder;     // /study attributes: the study file as named, its folder
    std::string json, source;     // /study/json (inlined) and /study/source
    std::string sha256, run_sha256;
    std::optional<std::string> input_files;  // /provenance input_files, when the file records a run identity
};
StoredStudy read_stored_study(const std::filesystem::path& results_file);

// Re-parses /study/json (every $ref already inlined) and restores /study/source; the sha256 is
// checked against /study's attribute.
Study study_from_results(const std::filesystem::path& results_file);

}  // namespace sweep
