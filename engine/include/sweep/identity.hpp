// A study's run identity: what decides its runs' results, so that --resume and merge combine only
// runs of one study. It is the study with every $ref inlined but without the fields that decide no
// run (name, description, output, limits), the model's name and version, and every file the runs
// read (the parameters a model declares is_file) with its size and sha256. Its sha256 is stored
// beside the whole-document one (/study run_sha256; the files in /provenance input_files).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/axes.hpp"
#include "sweep/model.hpp"
#include "sweep/study.hpp"

namespace sweep {

inline constexpr std::array<std::string_view, 4> fields_deciding_no_run = {"name", "description", "output", "limits"};

struct InputFile {
    std::string path;        // as the model opens it (relative: from the working directory)
    std::int64_t size = -1;  // -1: it could not be read
    std::string sha256;      // "" when it could not be read
    friend bool operator==(const InputFile&, const InputFile&) = default;
};

struct RunIdentity {
    json study;  // the study document without fields_deciding_no_run
    std::string model, model_version;
    std::vector<InputFile> inputs;  // each file once, by path
    std::uint64_t shard_index = 0, shard_count = 1;  // of a stored file or journal (not hashed)

    std::string sha256() const;
    json inputs_json() const;
};

json run_deciding_part(const json& study_document);

// The files one run's input names (the model's is_file parameters), as the model opens them.
class RunFileFinder {
public:
    explicit RunFileFinder(const Model& model);
    ~RunFileFinder();
    RunFileFinder(const RunFileFinder&) = delete;
    RunFileFinder& operator=(const RunFileFinder&) = delete;
    bool any() const noexcept;                                // whether the model declares file parameters at all
    std::vector<std::string> files(const json& input) const;  // sorted, each once

private:
    struct Params;
    std::unique_ptr<Params> params_;
};
// Reads and hashes one file (size -1 and no sha256 when it cannot be read).
InputFile hash_input_file(const std::string& path);
std::vector<InputFile> input_files_from_json(const json& list);  // [{path, size, sha256}]

// This study's identity: reads and hashes each distinct declared input file of every run once.
RunIdentity run_identity(const Study& study, const Model& model, const RunPlan& plan);
// Records it in the study, for the results files and journals written from it.
void bind_identity(Study& study, const RunIdentity& identity);
// The identity bound to a study (its input files as recorded, not read again).
RunIdentity bound_identity(const Study& study, const Model& model);

// The identity a results file records (files of older versions: the input files are unknown).
RunIdentity stored_identity(const std::filesystem::path& results_file);

// How two identities differ, the first difference found: model, then study, then input files.
struct IdentityDifference {
    enum class Kind { model, study, input_file } kind;
    std::string detail;  // model: "NAME VERSION" of `before`; study: the JSON patch ("replace /base/x, ...")
    std::string path;    // input_file: which
    std::optional<InputFile> before, after;  // input_file: empty on the side that does not read it
};
std::optional<IdentityDifference> identity_difference(const RunIdentity& before, const RunIdentity& after);
// "1234 bytes, sha256 0123456789abcdef", "unreadable" or "not read"
std::string describe_input(const std::optional<InputFile>& file);
// The operations of the JSON patch from one document to another, at most 8: "replace /axes/0/values/2, add /base/modes"
std::string patch_summary(const json& before, const json& after);

}  // namespace sweep
