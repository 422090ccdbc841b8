// A results file's rows -> the NRMM table grid (terrain-file order).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "models/obstacle/table/nrmm_table.hpp"
#include "sweep/error.hpp"
#include "models/common/number_text.hpp"

namespace sweep::models::obstacle::table {

using models::general;

namespace {

constexpr const char* height_param = "obstacle.height_in";
constexpr const char* angle_param = "obstacle.approach_angle_deg";
constexpr const char* width_param = "obstacle.width_in";
constexpr const char* grade_param = "grade_percent";

// A parameter per row: its /runs column when swept, else the value in the study's base.
std::vector<double> parameter_values(const ResultsTable& results, const std::string& file, const std::string& path,
                                     std::optional<double> fallback) {
    const std::size_t rows = results.run_id.size();
    if (const auto* column = results.column(path)) return *column;
    std::string pointer = "/base";
    for (std::size_t start = 0; start <= path.size();) {
        const std::size_t dot = std::min(path.find('.', start), path.size());
        pointer += '/';
        pointer += path.substr(start, dot - start);
        start = dot + 1;
    }
    const json::json_pointer where(pointer);
    if (results.study.contains(where)) {
        const json& value = results.study.at(where);
        if (!value.is_number()) {
            throw FileInputError(file, "/study" + pointer, "expected a number, found " + std::string(value.type_name()));
        }
        return std::vector<double>(rows, value.get<double>());
    }
    if (fallback) return std::vector<double>(rows, *fallback);
    throw FileInputError(file, "/study" + pointer,
                         "missing: " + path + " is neither a swept column in /runs nor set in the study's base");
}

const std::vector<double>& output_column(const ResultsTable& results, const std::string& file, const std::string& name) {
    if (const auto* column = results.column(name)) return *column;
    throw FileInputError(file, "/runs/" + name, "column missing (expected the table output " + name + ")");
}

// Distinct values in order of first appearance, and each row's index into them.
struct Axis {
    std::vector<double> values;
    std::vector<std::size_t> index_of_row;
};

Axis axis_of(const std::vector<double>& per_row) {
    Axis axis;
    for (double v : per_row) {
        std::size_t k = 0;
        while (k < axis.values.size() && axis.values[k] != v) ++k;
        if (k == axis.values.size()) axis.values.push_back(v);
        axis.index_of_row.push_back(k);
    }
    return axis;
}

std::string node_text(double h, double a, double w) {
    return "height " + general(h) + " in, angle " + general(a) + " deg, width " + general(w) + " in";
}

std::string one_line(std::string text) {
    for (char& c : text) {
        if (c == '\n' || c == '\r') c = ' ';
    }
    return text;
}

// 962's EQSOL text is the listing's; the others are sweep's, one per flag code of the model.
constexpr const char* eqsol_overprint = " EQSOL CANNOT SOLVE FORCE & MOMENT EQS.";

std::string overprint_of(const std::string& code, const std::string& why) {
    if (code == "solver_failure")
        return why.rfind("MOVEB", 0) == 0 ? " MOVEB STATES DID NOT SETTLE" : eqsol_overprint;
    if (code == "moveb_residual") return " MOVEB RESIDUAL ABOVE TOLERANCE";
    if (code == "forces_residual") return " FORCES (EQSOL) RESIDUAL ABOVE TOLERANCE";
    return " RUN FLAGGED: " + code;
}

// What the row of run `r` becomes: a row (maybe overprinted), the FORMAT 191 pair, a no-go
// sentinel row, or the not-completed pair. `values`: CLRMIN, FOOMAX, FOO.
void mark_entry(TableEntry& entry, const ResultsTable& results, std::size_t r, int flag, std::array<double, 3> values) {
    const int status = r < results.status.size() ? results.status[r] : 0;
    const bool finite = std::isfinite(values[0]) && std::isfinite(values[1]) && std::isfinite(values[2]);
    const std::string code = r < results.failure_code.size() ? results.failure_code[r] : "";
    const std::string why = r < results.failure_message.size() ? one_line(results.failure_message[r]) : "";
    const bool row = flag != static_cast<int>(RowFlag::beyond_vertical) && finite && (status == 0 || status == 3) &&
                     code != "moveb_aborted";
    if (row) {
        entry.min_clearance_in = values[0];
        entry.max_force_lb = values[1];
        entry.mean_force_lb = values[2];
        if (status == 3) entry.overprint = overprint_of(code, why);
        else entry.solver_warning = flag == static_cast<int>(RowFlag::solver_failure);  // results without flagged status
    } else if (flag == static_cast<int>(RowFlag::beyond_vertical)) {
        entry.kind = EntryKind::beyond_vertical;
    } else if (status == 3 && code == "moveb_aborted") {
        entry.kind = EntryKind::no_go;  // the listing wrote no row: never the partial values
        entry.message = why;
    } else {
        entry.kind = EntryKind::not_completed;
        entry.message = !why.empty() ? why : status == 2 ? "not run" : status == 1 ? "run failed" : "output is not a number";
    }
}

const char* status_text(int status) {
    return status == 1 ? "failed" : status == 2 ? "not run" : status == 3 ? "flagged" : "ok";
}

}  // namespace

std::vector<std::string> unreliable_cells(const ResultsTable& results, const std::string& file) {
    const std::vector<double> heights = parameter_values(results, file, height_param, std::nullopt);
    const std::vector<double> angles = parameter_values(results, file, angle_param, std::nullopt);
    const std::vector<double> widths = parameter_values(results, file, width_param, std::nullopt);
    std::vector<std::string> cells;
    for (std::size_t r = 0; r < results.run_id.size(); ++r) {
        const int status = r < results.status.size() ? results.status[r] : 0;
        if (status == 0) continue;
        const std::string code = r < results.failure_code.size() ? results.failure_code[r] : "";
        const std::string why = r < results.failure_message.size() ? one_line(results.failure_message[r]) : "";
        cells.push_back(node_text(heights[r], angles[r], widths[r]) + ": " + status_text(status) +
                        (code.empty() ? "" : " " + code) + (why.empty() ? "" : ": " + why));
    }
    return cells;
}

// Any study whose runs output the three table columns, in NRMM's units, over the obstacle grid
// will do: the obstacle model's, or an external simulator's (a command study declaring them).
void check_table_outputs(const ResultsTable& results, const std::string& file) {
    const std::pair<const char*, const char*> wanted[] = {{"clrmin_in", "in"}, {"foomax_lb", "lb"}, {"foo_lb", "lb"}};
    for (const auto& [name, unit] : wanted) {
        std::size_t c = 0;
        while (c < results.columns.size() && results.columns[c] != name) ++c;
        if (c == results.columns.size()) {
            if (results.model == "obstacle") continue;  // output_column says which is missing
            throw FileInputError(file, "/runs/" + std::string(name),
                                 "results of model '" + results.model + "' have no output " + name +
                                     ": nrmm-table needs runs that output clrmin_in [in], foomax_lb [lb] and foo_lb [lb] over "
                                     "obstacle.height_in, obstacle.approach_angle_deg and obstacle.width_in (the obstacle "
                                     "model's, or a command study that declares them)");
        }
        if (c < results.units.size() && results.units[c] != unit) {
            throw FileInputError(file, "/runs/" + std::string(name),
                                 "unit \"" + results.units[c] + "\", expected \"" + unit + "\" (NRMM's table is in inches and pounds)");
        }
    }
}

NrmmTable table_from_results(const ResultsTable& results, const std::string& file) {
    check_table_outputs(results, file);
    const std::size_t rows = results.run_id.size();
    if (rows == 0) throw FileInputError(file, "/runs", "no runs: nothing to tabulate");

    const std::vector<double> heights = parameter_values(results, file, height_param, std::nullopt);
    const std::vector<double> angles = parameter_values(results, file, angle_param, std::nullopt);
    const std::vector<double> widths = parameter_values(results, file, width_param, std::nullopt);
    const std::vector<double> grades = parameter_values(results, file, grade_param, 0.0);
    const auto& clrmin = output_column(results, file, "clrmin_in");
    const auto& foomax = output_column(results, file, "foomax_lb");
    const auto& foo = output_column(results, file, "foo_lb");
    const std::vector<double>* flags = results.column("flag");

    for (std::size_t r = 1; r < rows; ++r) {
        if (grades[r] != grades[0]) {
            throw FileInputError(file, "/runs/grade_percent",
                                 "the runs have more than one grade (" + general(grades[0]) + " and " +
                                     general(grades[r]) + " %): write one table per grade");
        }
    }

    const Axis h = axis_of(heights), a = axis_of(angles), w = axis_of(widths);
    NrmmTable table;
    table.height_count = static_cast<int>(h.values.size());
    table.angle_count = static_cast<int>(a.values.size());
    table.width_count = static_cast<int>(w.values.size());
    table.grade_percent = grades[0];
    const std::size_t nodes = h.values.size() * a.values.size() * w.values.size();

    std::vector<std::optional<std::size_t>> row_of_node(nodes);
    for (std::size_t r = 0; r < rows; ++r) {
        const std::size_t node =
            h.index_of_row[r] + h.values.size() * (a.index_of_row[r] + a.values.size() * w.index_of_row[r]);
        if (row_of_node[node]) {
            throw FileInputError(file, "/runs",
                                 node_text(heights[r], angles[r], widths[r]) + " appears in runs " +
                                     std::to_string(results.run_id[*row_of_node[node]]) + " and " +
                                     std::to_string(results.run_id[r]) +
                                     ": the study varies more than the obstacle (write one table per vehicle)");
        }
        row_of_node[node] = r;
    }
    for (std::size_t node = 0; node < nodes; ++node) {
        if (row_of_node[node]) continue;
        const std::size_t ih = node % h.values.size();
        const std::size_t ia = (node / h.values.size()) % a.values.size();
        const std::size_t iw = node / (h.values.size() * a.values.size());
        throw FileInputError(file, "/runs",
                             "the runs are not a complete height x angle x width grid (" +
                                 std::to_string(h.values.size()) + " x " + std::to_string(a.values.size()) + " x " +
                                 std::to_string(w.values.size()) + " = " + std::to_string(nodes) +
                                 " nodes, " + std::to_string(rows) + " runs): no run has " +
                                 node_text(h.values[ih], a.values[ia], w.values[iw]));
    }

    table.entries.reserve(nodes);
    for (std::size_t node = 0; node < nodes; ++node) {
        const std::size_t r = *row_of_node[node];
        TableEntry entry;
        entry.height_in = heights[r];
        entry.approach_angle_deg = angles[r];
        entry.width_in = widths[r];
        const double flag_value = flags ? (*flags)[r] : 0.0;
        const int flag = std::isfinite(flag_value) ? static_cast<int>(std::lround(flag_value)) : 0;
        mark_entry(entry, results, r, flag, {clrmin[r], foomax[r], foo[r]});
        table.entries.push_back(std::move(entry));
    }
    return table;
}

}  // namespace sweep::models::obstacle::table
