// sweep import KIND FILE [-o OUT.json], and every model's own subcommands (e.g. nrmm-table).
#include <filesystem>
#include <iostream>

#include "cli.hpp"
#include "sweep/error.hpp"
#include "sweep/input.hpp"
#include "sweep/output_path.hpp"
#include "sweep/results.hpp"

namespace sweep::cli {
namespace fs = std::filesystem;

void setup_import(CLI::App& app, Context& context) {
    struct Args {
        std::string kind, file, output;
    };
    auto args = std::make_shared<Args>();
    std::string kinds;
    for (const auto& m : context.registry.models()) {
        for (const auto& i : m->importers()) kinds += (kinds.empty() ? "" : ", ") + i.name;
    }
    auto* cmd = app.add_subcommand("import", "read an original card-image input file into JSON (" + kinds + ")");
    cmd->add_option("kind", args->kind, "what the file is: " + kinds)->required();
    cmd->add_option("file", args->file, "the legacy input file")->required();
    cmd->add_option("-o,--output", args->output, "JSON file to write (default: standard output)");
    cmd->callback([args, &context] {
        std::vector<std::string> names;
        for (const auto& m : context.registry.models()) {
            for (const auto& importer : m->importers()) {
                names.push_back(importer.name);
                if (importer.name != args->kind) continue;
                fs::path out;
                if (!args->output.empty()) {
                    out = check_output_path(args->output, {{args->file, "the file being imported"}});
                    remove_stale_temporaries(out);
                }
                const json result = importer.read(args->file);
                if (out.empty()) std::cout << result.dump(2) << '\n';
                else write_file_replacing(out, result.dump(2) + "\n");
                return;
            }
        }
        std::string message = "unknown import kind \"" + args->kind + "\"";
        if (auto guess = did_you_mean(args->kind, names)) message += " (did you mean \"" + *guess + "\"?)";
        throw InputError("", message);
    });
}

void setup_model_commands(CLI::App& app, Context& context) {
    for (const auto& model : context.registry.models()) {
        for (const auto& command : model->commands()) {
            auto* cmd = app.add_subcommand(command.name, command.summary + " [" + std::string(model->name()) + "]");
            cmd->allow_extras();
            cmd->prefix_command();
            cmd->set_help_flag();  // the model command parses its own --help
            auto run = command.run;
            cmd->callback([cmd, run, &context] {
                CommandServices services;
                services.load_results = [](const fs::path& path) { return read_table(path); };
                services.check_output = [](const fs::path& out, const std::vector<fs::path>& inputs) {
                    std::vector<CommandInput> named;
                    for (const auto& input : inputs) named.push_back({input, "an input of this command"});
                    const auto target = check_output_path(out, named);
                    remove_stale_temporaries(target);
                    return target;
                };
                services.write_output = [](const fs::path& out, const std::string& text) { write_file_replacing(out, text); };
                context.exit_code = run(cmd->remaining(), services);
            });
        }
    }
}

}  // namespace sweep::cli
