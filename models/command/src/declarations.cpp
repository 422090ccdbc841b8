#include "declarations.hpp"

#include "sweep/parameter_builder.hpp"

namespace sweep::models::command {

std::vector<ParameterDecl> command_parameters() {
    using namespace sweep::declare;
    std::vector<ParameterDecl> d;
    d.push_back(object("command").doc("the program a run starts and how it talks to it (models/command/README.md)"));
    d.push_back(array("command.argv").doc("the program and its arguments, each a string with {placeholders}; never through a shell"));
    d.push_back(any("command.argv[]").doc("one argument"));
    d.push_back(boolean("command.shell").by_default(false).doc("true: argv is one command line that /bin/sh -c runs"));
    d.push_back(string("command.workdir").by_default("per-run").one_of({"per-run"}).doc("each run in its own new folder"));
    d.push_back(object("command.input").by_default(json::object()).doc("none ({}), {\"json\": FILE} (the run's input as JSON) or {\"template\": T, \"file\": FILE}"));
    d.push_back(object("command.outputs").doc("{\"json\": FILE}, {\"key_value\": FILE} or {\"stdout\": \"last_line\"}"));
    d.push_back(number("command.timeout_s", "s").by_default(600.0).above(0).doc("the program's time limit (its process group is killed)"));
    d.push_back(object("command.env").by_default(json::object()).doc("environment variables added to PATH, HOME and LANG (values may hold {placeholders})"));
    d.push_back(boolean("command.inherit_env").by_default(false).doc("true: the child gets sweep's whole environment too"));
    d.push_back(object("command.declare").doc("{\"outputs\": [{\"name\", \"unit\", \"description\"}, ...]}: the columns of /runs"));
    return d;
}

const std::vector<ParameterDecl>& declared_command_parameters() {
    static const std::vector<ParameterDecl> decls = command_parameters();
    return decls;
}

std::vector<ParameterDecl> study_parameters(const json& base) {
    using namespace sweep::declare;
    auto d = command_parameters();
    for (const auto& [key, value] : base.items()) {
        if (key != "command") d.push_back(any(key).doc("model input passed to the program"));
    }
    return d;
}

}  // namespace sweep::models::command
