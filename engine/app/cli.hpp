// The `sweep` command line: one setup function per subcommand, each registering its options on
// the CLI11 app and a callback that does the work.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sweep/error.hpp"
#include "sweep/registry.hpp"
#include "sweep/validate.hpp"

namespace sweep::cli {

// The exit codes, as sweep::ExitCode names them (README, "Exit codes").
enum Exit : int {
    ok = exit_ok,
    some_failed = exit_some_failed,
    bad_input = exit_bad_input,
    interrupted = exit_interrupted,
    internal = exit_internal,
};

struct Context {
    const Registry& registry;
    std::string command_line;
    int exit_code = Exit::ok;
};

void setup_run(CLI::App& app, Context& context);
void setup_plan(CLI::App& app, Context& context);
void setup_validate(CLI::App& app, Context& context);
void setup_models(CLI::App& app, Context& context);
void setup_info(CLI::App& app, Context& context);
void setup_export(CLI::App& app, Context& context);
void setup_import(CLI::App& app, Context& context);
void setup_merge(CLI::App& app, Context& context);
void setup_submit(CLI::App& app, Context& context);
void setup_status(CLI::App& app, Context& context);
void setup_compare(CLI::App& app, Context& context);
void setup_plot(CLI::App& app, Context& context);
void setup_analyze(CLI::App& app, Context& context);
void setup_summarize(CLI::App& app, Context& context);
void setup_model_commands(CLI::App& app, Context& context);

// The validator's warnings on stderr ("sweep: FILE: POINTER: warning: ..."), whatever --quiet says;
// with `strict` the first one is thrown as an error instead (exit 2).
void report_warnings(const std::vector<ValidationWarning>& warnings, bool strict);

// Prints what `e` says on `err` and returns its exit code: sweep::Error carries its own, a file
// system or stream failure is bad input (2), anything else an internal error (4).
int report_failure(const std::exception& e, std::ostream& err);

// Entry point shared by the `sweep` binary and the test binary (which adds test models): the
// registry is `built_in` plus the model plug-ins found (model_plugins.hpp).
int sweep_main(int argc, char** argv, const std::vector<std::shared_ptr<const Model>>& built_in);

}  // namespace sweep::cli
