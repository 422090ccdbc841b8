// sweep plot OUT.h5 [--kind ...] [-o DIR]: renders PNG plots with scripts/plot.py (Debian matplotlib).
#include "cli.hpp"
#include "sweep/error.hpp"

namespace sweep::cli {

void setup_plot(CLI::App& app, Context&) {
    auto* cmd = app.add_subcommand("plot", "plot a results file (PNG) with scripts/plot.py");
    cmd->allow_extras();
    cmd->callback([] { throw InputError("", "sweep plot is not available yet"); });
}

}  // namespace sweep::cli
