// `sweep summarize`: statistics of outputs grouped by parameters, streamed over a results file
// in chunks of rows. Memory grows with the number of groups, never with the number of runs.
//
// Percentiles use numpy's default definition (linear between the order statistics at q (n - 1)).
// They are exact: a second pass counts each group's values in 2048 bins between its min and max,
// a third collects the values of the bins holding the order statistics needed and sorts them. A
// bin holding more than 2^20 of them (a group of millions piled in 1/2048 of its range) is
// interpolated inside the bin instead, and the report says so (`approximate`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace sweep {

struct SummaryRequest {
    std::filesystem::path results;
    std::vector<std::string> by;     // /runs columns to group by (parameters, case columns; may be empty)
    std::vector<std::string> of;     // numeric output columns
    std::vector<std::string> stats;  // count, min, max, mean, std, pNN (percent, e.g. p05, p50, p99.9)
    bool include_flagged = false;    // flagged runs count with the clean ones
};

struct GroupSummary {
    std::vector<nlohmann::json> key;          // one value per `by` column
    std::vector<std::vector<double>> values;  // [output][stat]
};

struct SummaryReport {
    std::vector<std::string> by, of, stats;
    std::vector<GroupSummary> groups;  // in ascending order of their keys
    std::uint64_t rows = 0, rows_used = 0;
    bool approximate = false;  // some percentile was interpolated inside a crowded bin
};

inline constexpr std::size_t max_summary_groups = 100'000;

// Throws FileInputError naming the option for an unknown column or statistic.
SummaryReport summarize_results(const SummaryRequest& request);

}  // namespace sweep
