#include <iostream>

#include "cli.hpp"
#include "sweep/error.hpp"

namespace sweep::cli {

int sweep_main(int argc, char** argv, const Registry& registry) {
    Context context{registry, {}};
    for (int i = 0; i < argc; ++i) context.command_line += (i ? " " : "") + std::string(argv[i]);

    CLI::App app{"sweep: parallel parametric sweeps of the OBS78B obstacle, DYMOL and train action models"};
    app.require_subcommand(1);
    setup_run(app, context);
    setup_plan(app, context);
    setup_validate(app, context);
    setup_models(app, context);
    setup_info(app, context);
    setup_export(app, context);
    setup_import(app, context);
    setup_merge(app, context);
    setup_submit(app, context);
    setup_plot(app, context);
    setup_model_commands(app, context);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "sweep: " << e.what() << " (see sweep --help)\n";
        return Exit::bad_input;
    } catch (const FileInputError& e) {
        std::cerr << "sweep: " << e.what() << '\n';
        return Exit::bad_input;
    } catch (const InputError& e) {
        std::cerr << "sweep: " << e.what() << '\n';
        return Exit::bad_input;
    } catch (const OutputError& e) {
        std::cerr << "sweep: " << e.what() << '\n';
        return Exit::bad_input;
    } catch (const std::exception& e) {
        std::cerr << "sweep: " << e.what() << '\n';
        return Exit::bad_input;
    }
    return context.exit_code;
}

}  // namespace sweep::cli
