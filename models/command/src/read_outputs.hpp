// The declared outputs of one finished run, from the file or the stdout line the study names.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "spec.hpp"

namespace sweep::models::command {

struct ReadOutputs {
    std::vector<double> values;  // in the order of `declared`
    std::string problem;         // non-empty: the run failed, this says why
};

ReadOutputs read_outputs(const CommandSpec& spec, const std::vector<OutputDecl>& declared, const std::filesystem::path& workdir,
                         const std::filesystem::path& stdout_file);

// The last `lines` non-empty lines of a file, joined by " | " ("" when absent or empty).
std::string last_lines(const std::filesystem::path& file, std::size_t lines);

}  // namespace sweep::models::command
