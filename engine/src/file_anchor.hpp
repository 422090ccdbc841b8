// Input-file names inside a study are relative to the study file's folder, as a $ref is, not to
// the working directory: the same study run from anywhere reads the same files and has the same
// identity. The model opens a file as its input says; the engine rewrites the input so that it says
// the anchored name (RunPlan::set_input_finish).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "sweep/model.hpp"

namespace sweep::file_anchor {

// One file a run's input names: where (an RFC 6901 pointer into the input), as given, and the
// name the run opens.
struct Named {
    std::string pointer, given;
    std::filesystem::path resolved;
};

// The study's folder, absolute and normal ("" study file: the working directory).
std::filesystem::path folder_of(const std::filesystem::path& study_file);

// For every declared input file (ParameterDecl::is_file) the input names: with a base-directory
// key (file_base_dir), that key becomes the study folder when absent and folder / key when
// relative; without one, a relative name itself becomes folder / name. Idempotent.
std::function<void(nlohmann::json&)> anchor(const Model& model, std::filesystem::path folder);

// The files an input (not anchored) names, each with the name the run will open.
std::vector<Named> named_files(const Model& model, const nlohmann::json& input, const std::filesystem::path& folder);

}  // namespace sweep::file_anchor
