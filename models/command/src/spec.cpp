#include "spec.hpp"

#include <set>

#include "declarations.hpp"
#include "sweep/input_declarations.hpp"

namespace sweep::models::command {
namespace {

std::string string_element(const InputView& element) {
    if (!element.json().is_string()) element.fail("expected a string, got " + json_type_name(element.json()));
    return element.json().get<std::string>();
}

// A file name inside the work folder: relative, no "..", not empty.
std::string local_file(const InputView& in, std::string_view key) {
    const std::string name = in.string(key);
    const std::filesystem::path path(name);
    bool climbs = false;
    for (const auto& part : path) climbs = climbs || part == "..";
    if (name.empty() || path.is_absolute() || climbs) {
        in.fail(key, "expected a file name inside the run's work folder (relative, without \"..\"), got \"" + name + "\"");
    }
    return name;
}

void read_input(const InputView& command, CommandSpec& spec) {
    const InputView input = command.object("input");  // declared {} by default
    if (input.json().empty()) return;  // {}: the program reads no input file
    input.only({"json", "template", "file"});
    if (input.has("json") == input.has("template")) input.fail("expected exactly one of \"json\" or \"template\"");
    if (input.has("json")) {
        spec.input = InputKind::json_file;
        spec.input_file = local_file(input, "json");
    } else {
        spec.input = InputKind::template_file;
        spec.template_name = input.string("template");
        spec.input_file =
            input.has("file") ? local_file(input, "file") : std::filesystem::path(spec.template_name).filename().string() + ".in";
    }
}

void read_outputs(const InputView& command, CommandSpec& spec) {
    const InputView outputs = command.object("outputs");
    outputs.only({"json", "key_value", "stdout"});
    if (outputs.json().size() != 1) outputs.fail("expected exactly one of \"json\", \"key_value\" or \"stdout\"");
    if (outputs.has("json")) {
        spec.output = OutputKind::json_file;
        spec.output_file = local_file(outputs, "json");
    } else if (outputs.has("key_value")) {
        spec.output = OutputKind::key_value_file;
        spec.output_file = local_file(outputs, "key_value");
    } else {
        outputs.choice("stdout", {"last_line"});
        spec.output = OutputKind::stdout_last_line;
    }
}

void read_env(const InputView& command, CommandSpec& spec) {
    const InputView env = command.object("env");  // declared {} by default
    for (const auto& [key, value] : env.json().items()) {
        if (key.empty() || key.find('=') != std::string::npos) env.fail(key, "expected an environment variable name without \"=\"");
        spec.env[key] = env.string(key);
    }
}

}  // namespace

InputView command_view(const json& input) { return declarations_of<declared_command_parameters>().view(input).object("command"); }

// The defaults and bounds are the declarations' (declarations.cpp); "input", "outputs", "env" and
// "declare" are open objects, read here field by field.
CommandSpec parse_spec(const InputView& command) {
    command.only();
    CommandSpec spec;
    for (const auto& element : command.array("argv", 1)) spec.argv.push_back(string_element(element));
    spec.shell = command.boolean("shell");
    if (spec.shell && spec.argv.size() != 1) {
        command.fail("argv",
                     "with \"shell\": true, expected one string (the command line /bin/sh runs), got " + std::to_string(spec.argv.size()));
    }
    command.choice("workdir");  // one choice: per-run
    read_input(command, spec);
    read_outputs(command, spec);
    spec.timeout_s = command.number("timeout_s");
    read_env(command, spec);
    spec.inherit_env = command.boolean("inherit_env");
    return spec;
}

std::vector<OutputDecl> parse_declared_outputs(const InputView& command) {
    const InputView declare = command.object("declare");
    declare.only({"outputs"});
    std::vector<OutputDecl> outputs;
    std::set<std::string> seen;
    for (const auto& item : declare.array("outputs", 1)) {
        item.only({"name", "unit", "description"});
        OutputDecl decl;
        decl.name = item.string("name");
        if (decl.name.empty() || decl.name.find_first_of(" \t=/{}") != std::string::npos) {
            item.fail("name", "expected a column name without spaces, \"=\", \"/\" or braces, got \"" + decl.name + "\"");
        }
        if (!seen.insert(decl.name).second) item.fail("name", "output \"" + decl.name + "\" is declared twice");
        decl.unit = item.string_or("unit", "");
        decl.description = item.string_or("description", "");
        outputs.push_back(std::move(decl));
    }
    return outputs;
}

}  // namespace sweep::models::command
