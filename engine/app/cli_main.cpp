#include <algorithm>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>

#include <malloc.h>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "data_dir.hpp"
#include "model_plugins.hpp"
#include "printable.hpp"
#include "sweep/error.hpp"
#include "sweep/input.hpp"
#include "sweep/provenance.hpp"
#include "sweep/validate.hpp"

namespace sweep::cli {
namespace {

std::vector<CLI::App*> commands_of(CLI::App& app) {
    return app.get_subcommands([](CLI::App*) { return true; });
}

CLI::App* command_named(CLI::App& app, const std::string& name) {
    for (auto* command : commands_of(app))
        if (command->check_name(name)) return command;
    return nullptr;
}

std::string suggestion(const std::string& typed, const std::vector<std::string>& names) {
    const auto best = did_you_mean(typed, names);
    return best ? "; did you mean '" + *best + "'?" : "";
}

// The command named first on the command line (before any option), or nullptr.
CLI::App* chosen_command(CLI::App& app, int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.empty() || arg[0] == '-') continue;
        return command_named(app, arg);
    }
    return nullptr;
}

// An option the command does not know, with its nearest known name: "--forse" -> "--force".
std::string unknown_option_hint(CLI::App& command, int argc, char** argv) {
    std::vector<std::string> names;
    for (const auto* option : command.get_options()) {
        for (const auto& l : option->get_lnames()) names.push_back("--" + l);
        for (const auto& s : option->get_snames()) names.push_back("-" + s);
    }
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "--") break;
        if (arg.size() < 2 || arg[0] != '-' || (arg[1] >= '0' && arg[1] <= '9') || arg[1] == '.') continue;
        arg = arg.substr(0, arg.find('='));
        if (std::find(names.begin(), names.end(), arg) != names.end()) continue;
        if (arg.rfind("--", 0) != 0 && arg.size() > 2) continue;  // -j4: a short flag with its value
        // a one-letter option is one edit from every other: no guess
        return "sweep " + command.get_name() + ": unknown option '" + printable(arg) + "'" + (arg.size() > 2 ? suggestion(arg, names) : "");
    }
    return {};
}

// --help and --version print and exit 0; a wrong command or option is bad input, with the nearest
// right one when it is close.
int parse_error_exit(CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    if (auto* command = chosen_command(app, argc, argv)) {
        if (const auto hint = unknown_option_hint(*command, argc, argv); !hint.empty()) {
            std::cerr << hint << " (see sweep " << command->get_name() << " --help)\n";
            return Exit::bad_input;
        }
    }
    std::cerr << "sweep: " << printable(e.what()) << " (see sweep --help)\n";
    return Exit::bad_input;
}

// The first word must be a command: "sweep rn" says which one was probably meant.
int unknown_command_exit(CLI::App& app, const std::string& typed) {
    std::vector<std::string> names;
    for (auto* command : commands_of(app)) names.push_back(command->get_name());
    std::cerr << "sweep: '" << printable(typed) << "' is not a sweep command" << suggestion(typed, names)
              << " (sweep --help lists them)\n";
    return Exit::bad_input;
}

std::string version_text() {
    std::string text = std::string("sweep ") + build::version() + " (commit " + build::git_commit();
    if (build::git_dirty()) text += ", with uncommitted changes";
    text += "; " + std::string(build::build_type()) + " build, " + build::compiler() + ")\n";
    text += std::string("Eigen ") + build::eigen_version() + ", oneTBB " + build::tbb_version() + ", HDF5 " +
            build::hdf5_version() + ", nlohmann-json " + build::nlohmann_json_version() + ", CLI11 " + build::cli11_version();
    text += "\nPython scripts and module (plot.py, sweep_results.py): " + python_dir().string();
    text += "\nModel plug-ins: " + installed_plugin_dir().string() + " and the folders in SWEEP_MODEL_PATH";
    return text;
}

}  // namespace

void report_warnings(const std::vector<ValidationWarning>& warnings, bool strict) {
    if (strict && !warnings.empty()) {
        const auto& w = warnings.front();
        throw FileInputError(w.file, w.pointer, w.message + " (an error under --strict)");
    }
    for (const auto& w : warnings) {
        std::cerr << "sweep: " << printable(w.file) << ": " << printable(w.pointer) << ": warning: " << printable(w.message) << '\n';
    }
}

// The one place an error becomes an exit code. sweep's own errors carry theirs; a file system or
// stream failure is the user's to fix (a missing folder, a full disk, no permission); running out of
// memory ends with the internal code but its own message; anything else (std::logic_error, a JSON
// type error validation let through) is a bug, reported with the version to quote.
int report_failure(const std::exception& e, std::ostream& err) {
    if (const auto* error = dynamic_cast<const Error*>(&e)) {
        err << "sweep: " << printable(e.what(), true) << '\n';
        if (const auto* file_error = dynamic_cast<const FileInputError*>(&e)) {
            for (const auto& other : file_error->also()) err << "sweep: " << printable(other, true) << '\n';
        }
        return error->exit_code();
    }
    if (dynamic_cast<const std::filesystem::filesystem_error*>(&e) || dynamic_cast<const std::ios_base::failure*>(&e)) {
        err << "sweep: " << printable(e.what(), true) << '\n';
        return Exit::bad_input;
    }
    if (dynamic_cast<const std::bad_alloc*>(&e)) {
        err << "sweep: out of memory (fewer threads with -j, or a study split with --shard, need less)\n";
        return Exit::internal;
    }
    err << "sweep: internal error: " << printable(e.what()) << " (sweep " << build::version()
              << "; please report this with the command line and the study file)\n";
    return Exit::internal;
}

namespace {

void setup_commands(CLI::App& app, Context& context) {
    app.require_subcommand(1);
    app.set_version_flag("--version", version_text, "print the version, commit and build, then exit");
    setup_run(app, context);
    setup_plan(app, context);
    setup_validate(app, context);
    setup_models(app, context);
    setup_info(app, context);
    setup_export(app, context);
    setup_import(app, context);
    setup_merge(app, context);
    setup_submit(app, context);
    setup_status(app, context);
    setup_compare(app, context);
    setup_plot(app, context);
    setup_analyze(app, context);
    setup_summarize(app, context);
    setup_model_commands(app, context);
}

}  // namespace

int sweep_main(int argc, char** argv, const std::vector<std::shared_ptr<const Model>>& built_in) {
    // Freed memory stays with malloc for reuse instead of going back to the kernel: every HDF5 file
    // opened callocs a ~0.5 MB metadata cache and every compressed chunk a ~0.25 MB zlib state, and
    // each reuse of returned pages costs a page fault (several µs on a VM): ~900 of them in a
    // 10^4-run study. The peak RSS does not change (the blocks are reused, not added).
    mallopt(M_MMAP_THRESHOLD, 8 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    // Provenance is JSON and HDF5 text: bytes that are not UTF-8 (a path may hold any) become U+FFFD.
    auto utf8 = [](const std::string& s) {
        return nlohmann::json::parse(nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)).get<std::string>();
    };
    std::string command_line;
    for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + utf8(argv[i]);
    if (argc == 1) {
        std::cerr << "sweep: a command is required, e.g. sweep run STUDY.json (sweep --help lists them)\n";
        return Exit::bad_input;
    }

    CLI::App app{"sweep: parallel parametric sweeps of the OBS78B obstacle, DYMOL and train action models"};
    std::optional<Registry> registry;
    std::optional<Context> context;
    try {
        // plug-ins first: their models' commands become subcommands (a broken plug-in is an error naming it)
        registry.emplace(with_plugins(built_in));
        context.emplace(Context{*registry, command_line});
        setup_commands(app, *context);
        if (argv[1][0] != '-' && command_named(app, argv[1]) == nullptr) return unknown_command_exit(app, argv[1]);
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return parse_error_exit(app, e, argc, argv);
    } catch (const std::exception& e) {
        return report_failure(e, std::cerr);
    }
    return context->exit_code;
}

}  // namespace sweep::cli
