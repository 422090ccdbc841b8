#include <filesystem>
#include <iostream>
#include <new>

#include <malloc.h>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "printable.hpp"
#include "sweep/error.hpp"
#include "sweep/provenance.hpp"
#include "sweep/validate.hpp"

namespace sweep::cli {
namespace {

// --help and --version print and exit 0; a wrong option is bad input.
int parse_error_exit(const CLI::App& app, const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "sweep: " << printable(e.what()) << " (see sweep --help)\n";
    return Exit::bad_input;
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
    setup_analyze(app, context);
    setup_summarize(app, context);
    setup_model_commands(app, context);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return parse_error_exit(app, e);
    } catch (const std::exception& e) {
        return report_failure(e, std::cerr);
    }
    return context.exit_code;
}

}  // namespace sweep::cli
