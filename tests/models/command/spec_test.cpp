// `base.command` read through the model's declarations: defaults from there, every declared field
// read, and the messages of a bad value.
#include <gtest/gtest.h>

#include "declarations.hpp"
#include "spec.hpp"
#include "sweep/error.hpp"
#include "sweep/input_declarations.hpp"

namespace {

using nlohmann::json;
using namespace sweep::models::command;

json study_base() {
    return {{"command",
             {{"argv", {"./sim", "{input_file}"}},
              {"input", {{"json", "input.json"}}},
              {"outputs", {{"json", "out.json"}}},
              {"env", {{"OMP_NUM_THREADS", "1"}}},
              {"declare", {{"outputs", {{{"name", "y"}, {"unit", "m"}}}}}}}},
            {"x", 1.0}};
}

std::string error_of(const json& base) {
    try {
        parse_spec(command_view(base));
    } catch (const sweep::InputError& e) {
        return e.what();
    }
    return "accepted";
}

TEST(CommandSpec, DefaultsComeFromTheDeclarations) {
    const CommandSpec spec = parse_spec(command_view(study_base()));
    EXPECT_FALSE(spec.shell);
    EXPECT_EQ(spec.timeout_s, 600.0);
    EXPECT_FALSE(spec.inherit_env);
    EXPECT_EQ(spec.input_file, "input.json");
    EXPECT_EQ(spec.env.at("OMP_NUM_THREADS"), "1");
}

TEST(CommandSpec, BadValuesNameTheField) {
    json base = study_base();
    base["command"]["timeout_s"] = 0;
    EXPECT_EQ(error_of(base), "/command/timeout_s: value 0 out of range (expected a number > 0)");
    base = study_base();
    base["command"]["workdir"] = "shared";
    EXPECT_EQ(error_of(base), "/command/workdir: unknown value \"shared\" (expected one of \"per-run\")");
}

// Every field the model reads is declared (a read of an undeclared one throws std::logic_error),
// and one study base reads every declared field.
TEST(CommandSpec, ReadsEveryDeclaredFieldThroughItsDeclaration) {
    const sweep::InputDeclarations decls(declared_command_parameters(), true);
    const json base = study_base();
    const sweep::InputView command = decls.view(base).object("command");
    parse_spec(command);
    parse_declared_outputs(command);
    EXPECT_EQ(decls.unread(), std::vector<std::string>{});
}

}  // namespace
