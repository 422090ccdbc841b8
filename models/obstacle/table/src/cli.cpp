#include "models/obstacle/table/cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <sstream>

#include "models/obstacle/table/interpolation.hpp"
#include "models/obstacle/table/nrmm_table.hpp"
#include "models/obstacle/table/table_reader.hpp"
#include "sweep/error.hpp"
#include "models/common/number_text.hpp"

namespace sweep::models::obstacle::table {

using models::fixed;

namespace {

constexpr int exit_ok = 0;
constexpr int exit_usage = 2;

// Parses `args` (the words after the command name); returns an exit code when the command is done.
std::optional<int> parse(CLI::App& app, const std::string& usage, const std::vector<std::string>& args,
                         std::ostream& out, std::ostream& err) {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        out << app.help();
        return exit_ok;
    } catch (const CLI::ParseError& e) {
        err << app.get_name() << ": " << e.what() << "\n"
            << "usage: " << app.get_name() << " " << usage << "\n";
        return exit_usage;
    }
    return std::nullopt;
}

std::string read_text(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw FileInputError(file, "", std::string("cannot open the table file: ") + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// NRMM reads every row as a value: a failed or flagged cell must not reach it unmarked.
void refuse_unreliable(const ResultsTable& results, const std::string& file) {
    const std::vector<std::string> cells = unreliable_cells(results, file);
    if (cells.empty()) return;
    std::string what = std::to_string(cells.size()) + " of " + std::to_string(results.run_id.size()) +
                       " cells are failed or flagged, and NRMM would read them as values (--allow-flagged writes "
                       "them marked):";
    for (const std::string& cell : cells) what += "\n  " + cell;
    throw FileInputError(file, "/runs", what);
}

}  // namespace

int run_nrmm_table(const std::vector<std::string>& args, const CommandServices& services, std::ostream& out,
                   std::ostream& err) {
    CLI::App app{"Write an obstacle study's results as the legacy NRMM/OBS78B table text", "sweep nrmm-table"};
    std::string results_file, output_file;
    app.add_option("OUT.h5", results_file, "results file of an obstacle-table study (the obstacle model, or any study with its three outputs)")->required();
    bool allow_flagged = false;
    app.add_option("-o,--output", output_file, "write the table here (default: standard output)");
    app.add_flag("--allow-flagged", allow_flagged,
                 "write failed and flagged cells, marked (sentinel row or overprint), instead of refusing");
    if (const auto code = parse(app, nrmm_table_usage, args, out, err)) return *code;
    if (!services.load_results) throw std::logic_error("nrmm-table: the CLI gave no load_results service");
    std::filesystem::path target;
    if (!output_file.empty()) {
        if (!services.check_output || !services.write_output) throw std::logic_error("nrmm-table: the CLI gave no output services");
        target = services.check_output(output_file, {results_file});  // before any work
    }

    const ResultsTable results = services.load_results(results_file);
    check_table_outputs(results, results_file);  // before the cells are named by their parameters
    if (!allow_flagged) refuse_unreliable(results, results_file);
    const std::string text = format_nrmm_table(table_from_results(results, results_file));
    if (target.empty()) out << text;
    else services.write_output(target, text);
    return exit_ok;
}

int run_interp(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    CLI::App app{"NRMM's 3-D linear interpolation in an OBS78B obstacle table", "sweep interp"};
    std::string table_file;
    ObstacleQuery query;
    app.add_option("TABLE", table_file, "NRMM obstacle table text (sweep nrmm-table, or OBS78B's own)")->required();
    app.add_option("--height", query.height_in, "obstacle height, in")->required();
    app.add_option("--angle", query.approach_angle_deg, "approach angle OBAA, deg (180 flat, < 180 mound)")->required();
    app.add_option("--width", query.width_in, "obstacle width, in")->required();
    if (const auto code = parse(app, interp_usage, args, out, err)) return *code;

    const LegacyTable table = parse_nrmm_table(read_text(table_file), table_file);
    const InterpolatedValues values = interpolate(table, query, table_file);
    for (const std::string& warning : values.warnings) err << "sweep: warning: " << table_file << ": " << warning << "\n";
    out << "CLRMIN " << fixed(values.min_clearance_in, 2) << " in\n"
        << "FOOMAX " << fixed(values.max_force_lb, 1) << " lb\n"
        << "FOO " << fixed(values.mean_force_lb, 1) << " lb\n";
    return exit_ok;
}

}  // namespace sweep::models::obstacle::table
