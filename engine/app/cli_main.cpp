#include <iostream>

#include <malloc.h>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "printable.hpp"
#include "sweep/error.hpp"
#include "sweep/validate.hpp"

namespace sweep::cli {

void report_warnings(const std::vector<ValidationWarning>& warnings, bool strict) {
    if (strict && !warnings.empty()) {
        const auto& w = warnings.front();
        throw FileInputError(w.file, w.pointer, w.message + " (an error under --strict)");
    }
    for (const auto& w : warnings) {
        std::cerr << "sweep: " << printable(w.file) << ": " << printable(w.pointer) << ": warning: " << printable(w.message) << '\n';
    }
}

int sweep_main(int argc, char** argv, const Registry& registry) {
    // Freed memory stays with malloc for reuse instead of going back to the kernel: every HDF5 file
    // opened callocs a ~0.5 MB metadata cache and every compressed chunk a ~0.25 MB zlib state, and
    // each reuse of returned pages costs a page fault (several µs on a VM): ~900 of them in a
    // 10^4-run study. The peak RSS does not change (the blocks are reused, not added).
    mallopt(M_MMAP_THRESHOLD, 8 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    Context context{registry, {}};
    // Provenance is JSON and HDF5 text: bytes that are not UTF-8 (a path may hold any) become U+FFFD.
    auto utf8 = [](const std::string& s) {
        return nlohmann::json::parse(nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)).get<std::string>();
    };
    for (int i = 0; i < argc; ++i) context.command_line += (i ? " " : "") + utf8(argv[i]);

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
        std::cerr << "sweep: " << printable(e.what()) << " (see sweep --help)\n";
        return Exit::bad_input;
    } catch (const FileInputError& e) {
        std::cerr << "sweep: " << printable(e.what(), true) << '\n';
        return Exit::bad_input;
    } catch (const InputError& e) {
        std::cerr << "sweep: " << printable(e.what(), true) << '\n';
        return Exit::bad_input;
    } catch (const OutputError& e) {
        std::cerr << "sweep: " << printable(e.what(), true) << '\n';
        return Exit::bad_input;
    } catch (const std::exception& e) {
        std::cerr << "sweep: " << printable(e.what(), true) << '\n';
        return Exit::bad_input;
    }
    return context.exit_code;
}

}  // namespace sweep::cli
