// The assembler's two passes (assemble.cpp). The scan opens each part once, checks it, copies its
// cells into a spool and notes which runs it holds; the write pass then fills the results file
// window by window from the spool. Memory holds a window of rows and a few numbers per part.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "columns.hpp"
#include "h5.hpp"
#include "layout.hpp"
#include "spool.hpp"
#include "sweep/results.hpp"

namespace sweep::assembly {

inline constexpr std::uint64_t absent = std::numeric_limits<std::uint64_t>::max();

struct ColumnSchema {
    std::string name;
    h5::Type type = h5::Type::f64;
    std::string units, role, description;
    std::size_t index = 0;   // order of first sight: the index into a part's column_at
    bool from_plan = false;  // parameters and case columns: computed from the plan, not copied
};

// One part as the scan left it: where its cells are in the spool.
struct Part {
    std::filesystem::path path;
    std::uint64_t rows = 0;
    std::int64_t first_id = 0, last_id = -1;
    std::vector<std::uint64_t> column_at;  // per ColumnSchema::index: spool offset of the column, or absent
    std::vector<std::uint64_t> offsets_at;  // per series: spool offset of its rows + 1 offsets, or absent
    std::vector<std::uint64_t> values_at;   // per series: spool offset of its samples
    std::uint64_t cursor = 0;               // rows the write pass has consumed
    std::int64_t taken_id = -1;             // the last run_id it consumed
};

struct Schema {
    std::map<std::string, ColumnSchema> columns;  // name order: the order of the file's columns
    std::size_t run_id = 0, status = 0;           // their indices
};

// What the scan learns from all the parts together.
struct Scan {
    Schema schema;
    std::vector<Part> parts;
    std::vector<bool> taken;  // per selection row: some part holds the run
    std::vector<std::uint64_t> duplicate;
    std::vector<layout::Failure> failures;
};

struct ScanContext {
    const Study& study;
    const Model& model;
    const Selection& selection;
    const std::map<std::string, columns::Spec>& derived;  // the columns the plan defines
    Spool& spool;
    hid_t provenance_parts = -1;  // /provenance/parts of the new file, when it keeps them
};

// Opens, checks and spools one part; throws InputError naming it when it is not of this study.
void scan_part(const std::filesystem::path& path, std::size_t k, const ScanContext& context, Scan& scan);

std::string ranges_text(const std::vector<std::uint64_t>& ids, std::size_t limit = 20);

std::size_t element_size(h5::Type type);

}  // namespace sweep::assembly
