// `sweep export`: /runs of a results file as CSV, streamed block by block (memory independent of
// the number of runs), columns in study order, rows filtered by a --where expression.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "sweep/model.hpp"
#include "sweep/registry.hpp"
#include "sweep/results.hpp"

namespace sweep {

struct ExportOptions {
    std::vector<std::string> columns;  // empty: every column, in study order
    std::string where;                 // empty: every row (grammar: engine/src/row_filter.hpp)
    bool skip_not_run = false;         // leave out rows no run filled (an unfinished study's export)
};

struct ExportReport {
    std::uint64_t rows = 0;     // in the file
    std::uint64_t written = 0;  // after the filter
};

// run_id, status, the parameters in axis order, the outputs in the model's declaration order
// (indexed ones by index), then the bookkeeping columns (wall_s, point_hash) and any others.
// Without the model the outputs keep the file's (alphabetical) order.
std::vector<std::string> study_column_order(const ResultsSummary& summary, const Model* model);

// The registry (may be null) gives the file's model for the column order.
ExportReport export_csv(const std::filesystem::path& path, std::ostream& out, const ExportOptions& options, const Registry* registry);

// The shortest text that reads back as the same double ("0.3", "5.88", "1e-07", "nan", "inf").
std::string shortest_text(double value);

}  // namespace sweep
