// `base.command` of a study: which program a run starts and how it talks to it, read once per run
// from the run's input (axes may sweep any of it but the declarations).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sweep/input.hpp"
#include "sweep/model.hpp"

namespace sweep::models::command {

enum class InputKind { none, json_file, template_file };
enum class OutputKind { json_file, key_value_file, stdout_last_line };

struct CommandSpec {
    std::vector<std::string> argv;  // with "shell": true, one element: the /bin/sh -c text
    bool shell = false;
    InputKind input = InputKind::none;
    std::string input_file;     // written in the work folder ("input.json", "sim.in")
    std::string template_name;  // relative to the study folder
    OutputKind output = OutputKind::json_file;
    std::string output_file;  // read from the work folder (empty for stdout)
    double timeout_s = 600.0;
    std::map<std::string, std::string> env;
    bool inherit_env = false;
};

// The "command" object of a model input, read through the model's declarations (pointer "/command").
InputView command_view(const json& input);

// Reads `command` (a command_view); throws InputError naming the field.
CommandSpec parse_spec(const InputView& command);

// `command.declare.outputs`: [{name, unit, description}]; at least one, names unique.
std::vector<OutputDecl> parse_declared_outputs(const InputView& command);

}  // namespace sweep::models::command
