// What `sweep info` knows of a results file, or of an unfinished study's journal folder, as one
// JSON document: `--format json` prints it and the text is printed from it, so the two never
// disagree. Numbers are JSON numbers (seconds as seconds); a key is always there, null when the
// file has nothing for it. README, "sweep info" lists the keys.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "sweep/results.hpp"

namespace sweep::cli {

// A complete (or merged) results file: "complete": true. With `failures`, "failures" lists the
// failed and flagged runs grouped by identical reason (the whole table is read); else null.
nlohmann::json results_document(const std::filesystem::path& path, bool failures);

// A journal folder (a study still running or interrupted): "complete": false.
nlohmann::json journal_document(const std::filesystem::path& folder);

// The keys info, export and plan --format json share: {"file", "study" (its name), "study_sha256",
// "model", "model_version", "run_count" (of the study), "rows" (in this file or selection)}.
nlohmann::json identity(const std::filesystem::path& file, const std::string& study, const std::string& sha256, const std::string& model,
                        const std::string& version, std::uint64_t run_count, std::uint64_t rows);

// The columns of /runs, each {"name", "unit", "type" (number, integer, boolean, string), "role"
// (parameter, output or engine), "hdf5_role" (the column's role attribute: parameter, output, id,
// status, timing), "description"}: what info and export --format json list.
nlohmann::json columns_json(const std::vector<ColumnInfo>& columns);

}  // namespace sweep::cli
