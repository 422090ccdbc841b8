// The study a results file was made from, read back (for merge and submit of existing results).
#pragma once

#include <filesystem>

#include "sweep/study.hpp"

namespace sweep {

// Re-parses /study/json (every $ref already inlined) and restores /study/source; the sha256 is
// checked against /study's attribute.
Study study_from_results(const std::filesystem::path& results_file);

}  // namespace sweep
