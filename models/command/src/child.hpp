// The program, arguments and environment of one run's child process, from the study's spec.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render.hpp"
#include "spec.hpp"

namespace sweep::models::command {

// NAME=value strings: PATH, HOME and LANG (sweep's whole environment with inherit_env), then `env`
// with its values rendered.
std::vector<std::string> child_environment(const CommandSpec& spec, const Lookup& lookup);

// The file to execute: a name with a "/" relative to the study folder, else the first match on the
// child's PATH. Throws std::invalid_argument when there is none.
std::string resolve_program(const std::string& name, const std::vector<std::string>& environment, const std::filesystem::path& study_dir);

// argv rendered; with "shell": true, {"/bin/sh", "-c", text}.
std::vector<std::string> child_argv(const CommandSpec& spec, const Lookup& lookup);

}  // namespace sweep::models::command
