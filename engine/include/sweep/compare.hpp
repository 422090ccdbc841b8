// `sweep compare A.h5 B.h5`: two results files' runs matched by their inputs (the stored identity
// texts of /inputs, not the run_ids), and for every output column both hold the largest absolute
// and relative difference over the runs in both, with where it occurs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sweep {

struct ColumnDifference {
    std::string column;
    double max_abs = 0.0, max_rel = 0.0;          // rel: |a - b| / max(|a|, |b|); one NaN: infinite
    std::int64_t abs_run_a = -1, abs_run_b = -1;  // run_ids where the largest difference is (-1: none)
    std::int64_t rel_run_a = -1, rel_run_b = -1;
    std::string abs_where, rel_where;  // the run's swept parameters in A: "speed_mph=40, crossing.ramp_rise_in=2"
};

struct Comparison {
    std::uint64_t rows_a = 0, rows_b = 0, common = 0, only_a = 0, only_b = 0;
    std::uint64_t status_differs = 0;       // of the common runs
    std::vector<ColumnDifference> columns;  // output columns in both, by name
    std::vector<std::string> columns_only_a, columns_only_b;
};

// Throws FileInputError for a file that is no results file or stores no run inputs.
Comparison compare_results(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace sweep
