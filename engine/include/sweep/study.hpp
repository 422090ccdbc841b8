// A study file: which model, a base input, axes to sweep, where results go.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/axes.hpp"
#include "sweep/overrides.hpp"

namespace sweep {

// Where an inlined $ref came from, so an error inside it can name the right file.
struct RefOrigin {
    std::string pointer;          // pointer in the inlined study where the referenced content sits
    std::filesystem::path file;   // the referenced file
    json overrides;               // keys written beside the $ref: those belong to the citing file
};

struct Study {
    std::filesystem::path file;
    std::string source_text;      // the file as given, verbatim
    json document;                // the study with every $ref inlined
    std::string sha256;           // of the canonical (sorted-key, compact) dump of `document`
    // The run identity (sweep/identity.hpp), set by bind_identity once the model is known: what a
    // resume or a merge compares. Empty until then (and in files of older versions).
    std::string run_sha256;
    json input_files = json::array();  // [{path, size, sha256}] of the files the runs read

    std::string name;
    std::string model;
    std::string description;
    json base = json::object();
    std::vector<Axis> axes;
    bool want_series = false;
    std::optional<std::string> output;     // relative paths are relative to the working directory
    std::optional<double> time_budget_s;   // per run; the model's default otherwise
    std::uint64_t max_runs = 10'000'000;   // "limits": {"max_runs": N}; --force overrides
    std::uint64_t max_output_bytes = 20'000'000'000;  // "limits": {"max_output_bytes": N}; --force overrides

    std::vector<RefOrigin> refs;
    std::vector<OverrideOrigin> override_origins;  // values set by --set / --axis: errors there name the argument

    // The file and the pointer inside it for a pointer into `document` (follows $ref origins).
    std::pair<std::filesystem::path, std::string> locate(const std::string& pointer) const;
};

struct StudyOptions {
    // A $ref may not leave the study file's folder (and its subfolders) unless allowed: a study
    // from elsewhere must not make sweep read arbitrary files.
    bool allow_ref_outside = false;
    StudyOverrides overrides;  // --set / --axis, applied once the $refs are inlined
    // --force: an axis may lay out more values than the study's "max_runs" (up to 1e8).
    bool over_run_limit = false;
};

// Reads and parses a study (JSON syntax, $ref, the study's own structure). Model-specific checks
// are sweep::validate_study's job. Throws FileInputError.
Study load_study(const std::filesystem::path& file, const StudyOptions& options = {});

// Parses a study from text (used by load_study and by tests); `file` names it in errors and is the
// base directory for $ref.
Study parse_study(const std::string& text, const std::filesystem::path& file, const StudyOptions& options = {});

// Canonical JSON text: sorted keys, no spaces, numbers as nlohmann prints them (round-trip exact).
std::string canonical_dump(const json& value);

}  // namespace sweep
