// Combines result parts (journal batches, shard files) into one complete results file. Two passes
// (assemble_parts.hpp): the scan opens each part once and spools its cells; the write pass fills
// the new file a window of rows at a time in run_id order. Memory holds one window and a few
// numbers per part, whatever the number of parts and runs; time is linear in the bytes.
#include <algorithm>
#include <optional>
#include <variant>

#include "assemble_parts.hpp"
#include "chunk_compressor.hpp"
#include "sweep/output_path.hpp"
#include "columns.hpp"
#include "layout.hpp"
#include "run_inputs.hpp"
#include "sweep/results.hpp"

namespace sweep {
namespace fs = std::filesystem;
using namespace assembly;

namespace {

constexpr std::uint64_t block_rows = 4096;            // the chunk of a /runs column
constexpr std::uint64_t series_chunk = 65536;         // the chunk of a series' values and offsets
constexpr std::uint64_t window_budget = 24ull << 20;  // bytes of a window's buffers

using Buffer = std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::uint64_t>, std::vector<std::int8_t>,
                            std::vector<std::string>>;

struct Source {  // a row's samples of one series in the spool
    std::uint64_t at = 0, count = 0;
};

struct Window {
    std::uint64_t first = 0, count = 0;  // selection rows
    std::vector<std::uint64_t> ids;
    std::vector<Buffer> buffers;              // per column, in name order
    std::vector<std::vector<Source>> series;  // per series, per row
};

// The write pass's fixed inputs.
struct Pass {
    const Model& model;
    const RunPlan& plan;
    const Selection& selection;
    const std::map<std::string, columns::Spec>& derived;
    const Spool& spool;
    std::vector<const ColumnSchema*> columns;  // name order
    bool series = false;
};

// The value a row has when no part holds it: derived from the plan (ids, parameters), else empty.
// Covered rows are overwritten from the parts: the costly point hash is computed only for the others.
Buffer defaults(const ColumnSchema& column, const Pass& pass, const std::vector<std::uint64_t>& ids, const std::vector<bool>& taken,
                std::uint64_t first) {
    const auto n = ids.size();
    auto spec_it = pass.derived.find(column.name);
    const columns::Spec* spec = spec_it == pass.derived.end() ? nullptr : &spec_it->second;
    switch (column.type) {
    case h5::Type::f64:
        if (spec && spec->source == columns::Source::param) return columns::param_numbers(*spec, pass.plan, ids);
        return std::vector<double>(n, std::numeric_limits<double>::quiet_NaN());
    case h5::Type::i64:
        if (spec && spec->source == columns::Source::case_index) return columns::case_indices(*spec, pass.plan, ids);
        if (spec && spec->source == columns::Source::param) return columns::param_integers(*spec, pass.plan, ids);
        if (column.name == "run_id") return std::vector<std::int64_t>(ids.begin(), ids.end());
        return std::vector<std::int64_t>(n, column.role == "output" ? h5::missing_integer : 0);
    case h5::Type::u64: {
        std::vector<std::uint64_t> v(n, 0);
        if (column.name == "point_hash") {
            for (std::size_t i = 0; i < n; ++i) {
                if (!taken[first + i]) v[i] = pass.plan.point_hash(ids[i]);
            }
        }
        return v;
    }
    case h5::Type::i8: return std::vector<std::int8_t>(n, column.name == "status" ? std::int8_t{2} : std::int8_t{0});
    case h5::Type::b8:
        if (spec && spec->source == columns::Source::param) return columns::param_flags(*spec, pass.plan, ids);
        return std::vector<std::int8_t>(n, 0);
    case h5::Type::str:
        if (spec) return columns::param_strings(*spec, pass.plan, ids);
        return std::vector<std::string>(n);
    }
    return std::vector<double>{};
}

// The part's run_ids from its cursor up to the window's last: ascending, so a prefix.
std::vector<std::int64_t> ids_in_window(const Part& part, std::int64_t last_id, const Scan& scan, const Spool& spool) {
    std::vector<std::int64_t> ids;
    const std::uint64_t at = part.column_at[scan.schema.run_id];
    const double density = static_cast<double>(part.rows) / static_cast<double>(part.last_id - part.first_id + 1);
    std::uint64_t next = part.cursor;
    while (next < part.rows && (ids.empty() || ids.back() <= last_id)) {
        const std::int64_t from = ids.empty() ? part.taken_id : ids.back();
        const auto guess = static_cast<std::uint64_t>(static_cast<double>(std::max<std::int64_t>(last_id - from, 0)) * density) + 64;
        const std::uint64_t count = std::min(guess, part.rows - next);
        ids.resize(ids.size() + count);
        spool.read(at + next * 8, ids.data() + ids.size() - count, count * 8);
        next += count;
    }
    ids.erase(std::upper_bound(ids.begin(), ids.end(), last_id), ids.end());
    return ids;
}

// Copies the part's rows that fall in the window (and count: not "not run") into its buffers.
void take_part(Part& part, Window& window, const Scan& scan, const Pass& pass) {
    if (part.cursor >= part.rows || part.column_at.empty()) return;
    const auto ids = ids_in_window(part, static_cast<std::int64_t>(window.ids.back()), scan, pass.spool);
    const std::uint64_t m = ids.size();
    if (m == 0) return;
    std::vector<std::int8_t> status(m);
    pass.spool.read(part.column_at[scan.schema.status] + part.cursor, status.data(), m);
    std::vector<std::uint64_t> rows;  // in the window; absent for rows that do not count
    for (std::uint64_t i = 0; i < m; ++i) {
        const bool counts = status[i] != static_cast<std::int8_t>(RunStatus::not_run);
        rows.push_back(counts ? pass.selection.row(static_cast<std::uint64_t>(ids[i])) - window.first : absent);
    }
    for (std::size_t c = 0; c < pass.columns.size(); ++c) {
        const ColumnSchema& column = *pass.columns[c];
        if (column.from_plan || column.index >= part.column_at.size() || part.column_at[column.index] == absent) continue;
        const std::uint64_t at = part.column_at[column.index] + part.cursor * element_size(column.type);
        std::visit(
            [&](auto& values) {
                using T = typename std::decay_t<decltype(values)>::value_type;
                if constexpr (!std::is_same_v<T, std::string>) {
                    std::vector<T> read(m);
                    pass.spool.read(at, read.data(), m * sizeof(T));
                    for (std::uint64_t i = 0; i < m; ++i) {
                        if (rows[i] != absent) values[rows[i]] = read[i];
                    }
                }
            },
            window.buffers[c]);
    }
    for (std::size_t k = 0; k < window.series.size(); ++k) {
        if (part.offsets_at[k] == absent) continue;
        std::vector<std::uint64_t> offsets(m + 1);
        pass.spool.read(part.offsets_at[k] + part.cursor * 8, offsets.data(), (m + 1) * 8);
        for (std::uint64_t i = 0; i < m; ++i) {
            if (rows[i] != absent) window.series[k][rows[i]] = {part.values_at[k] + offsets[i] * 8, offsets[i + 1] - offsets[i]};
        }
    }
    part.cursor += m;
    part.taken_id = ids.back();
}

// A series of the new file: samples appended a whole chunk at a time, offsets a window at a time.
class SeriesOut {
public:
    SeriesOut(const h5::File& file, const SeriesDecl& decl, std::uint64_t rows) : where_(file.path() + ": /series/" + decl.name) {
        h5::Handle group = h5::create_group(h5::open_group(file.id(), "series", file.path()).id(), decl.name, file.path());
        h5::write_attr(group.id(), "units", decl.unit);
        h5::write_attr(group.id(), "description", decl.description);
        values_ = h5::create_column(group.id(), "values", h5::Type::f64, std::numeric_limits<std::uint64_t>::max(), series_chunk, file.path());
        h5::write_attr(values_.id(), "units", decl.unit);
        offsets_ = h5::create_column(group.id(), "offsets", h5::Type::u64, rows + 1, series_chunk, file.path());
    }
    void add_row(const Spool& spool, const Source& source) {
        starts_.push_back(total_);
        total_ += source.count;
        for (std::uint64_t done = 0; done < source.count;) {
            const std::uint64_t n = std::min(source.count - done, series_chunk - pending_.size());
            const std::size_t at = pending_.size();
            pending_.resize(at + n);
            spool.read(source.at + done * 8, pending_.data() + at, n * 8);
            done += n;
            if (pending_.size() == series_chunk) flush();
        }
    }
    void end_window(std::uint64_t first_row) {
        h5::write_rows(offsets_.id(), h5::Type::u64, first_row, starts_.size(), starts_.data(), where_ + "/offsets");
        starts_.clear();
    }
    void finish(std::uint64_t rows) {
        flush();
        h5::write_rows(offsets_.id(), h5::Type::u64, rows, 1, &total_, where_ + "/offsets");
        values_.close();
        offsets_.close();
    }

private:
    void flush() {
        h5::append(values_.id(), pending_, written_, where_ + "/values");
        pending_.clear();
    }
    std::string where_;
    h5::Handle values_, offsets_;
    std::vector<double> pending_;
    std::vector<std::uint64_t> starts_;
    std::uint64_t total_ = 0, written_ = 0;
};

std::uint64_t window_rows(const Pass& pass, std::uint64_t rows) {
    std::uint64_t row_bytes = 16 + 16 * (pass.series ? pass.model.series().size() : 0);
    for (const auto* column : pass.columns) row_bytes += column->type == h5::Type::str ? 48 : 2 * element_size(column->type);
    const std::uint64_t fit = std::max<std::uint64_t>(window_budget / row_bytes / block_rows, 1) * block_rows;
    return std::min(fit, std::max<std::uint64_t>(rows, 1));
}

struct Targets {
    std::vector<h5::Handle> columns;  // name order
    std::vector<SeriesOut> series;
    std::optional<h5::ChunkCompressor> compressor;  // after the columns: stopped before they close
};

void write_window(const Window& window, Targets& targets, const Pass& pass, const std::string& where) {
    for (std::size_t c = 0; c < pass.columns.size(); ++c) {
        const ColumnSchema& column = *pass.columns[c];
        const hid_t target = targets.columns[c].id();
        const std::string what = where + ": /runs/" + column.name;
        std::visit(
            [&](const auto& values) {
                using T = typename std::decay_t<decltype(values)>::value_type;
                if constexpr (std::is_same_v<T, std::string>) {
                    h5::write_string_rows(target, window.first, values, what);
                } else {
                    for (std::uint64_t b = 0; b < window.count; b += block_rows) {
                        const std::uint64_t n = std::min(block_rows, window.count - b);
                        if (targets.compressor) targets.compressor->write(target, column.type, window.first + b, n, values.data() + b, what);
                        else h5::write_rows(target, column.type, window.first + b, n, values.data() + b, what);
                    }
                }
            },
            window.buffers[c]);
    }
    for (std::size_t k = 0; k < targets.series.size(); ++k) {
        for (const auto& source : window.series[k]) targets.series[k].add_row(pass.spool, source);
        targets.series[k].end_window(window.first);
    }
}

void write_runs(const h5::File& file, hid_t runs, Scan& scan, const Pass& pass, const AssembleOptions& options) {
    Targets targets;
    for (const auto* column : pass.columns) {
        targets.columns.push_back(h5::create_column(runs, column->name, column->type, pass.selection.rows(), block_rows, file.path()));
        columns::write_attrs(targets.columns.back().id(), column->type, column->units, column->role, column->description);
    }
    if (pass.series) {
        h5::create_group(file.id(), "series", file.path());
        for (const auto& decl : pass.model.series()) targets.series.emplace_back(file, decl, pass.selection.rows());
    }
    if (options.threads > 1) targets.compressor.emplace();
    const std::uint64_t rows = pass.selection.rows(), step = window_rows(pass, rows);
    for (std::uint64_t first = 0; first < rows; first += step) {
        Window window;
        window.first = first;
        window.count = std::min(step, rows - first);
        for (std::uint64_t i = 0; i < window.count; ++i) window.ids.push_back(pass.selection.run_id(first + i));
        for (const auto* column : pass.columns) window.buffers.push_back(defaults(*column, pass, window.ids, scan.taken, first));
        window.series.assign(targets.series.size(), std::vector<Source>(window.count));
        for (auto& part : scan.parts) take_part(part, window, scan, pass);
        write_window(window, targets, pass, file.path());
    }
    for (auto& series : targets.series) series.finish(rows);
    if (targets.compressor) targets.compressor->finish();
}

// Every run of the selection exactly once (rows marked "not run" in a part do not count).
AssembleReport check_coverage(Scan& scan, const Selection& selection, const AssembleOptions& options) {
    AssembleReport report;
    report.rows = selection.rows();
    for (std::uint64_t row = 0; row < selection.rows(); ++row) {
        if (!scan.taken[row]) report.missing.push_back(selection.run_id(row));
    }
    std::sort(scan.duplicate.begin(), scan.duplicate.end());
    report.duplicate = scan.duplicate;
    if (!report.duplicate.empty()) {
        throw InputError("", std::to_string(report.duplicate.size()) + " run_ids appear in more than one part: " +
                                 ranges_text(report.duplicate));
    }
    if (!report.missing.empty() && !options.allow_missing) {
        throw InputError("", std::to_string(report.missing.size()) + " of " + std::to_string(selection.rows()) +
                                 " runs are in no part: run_id " + ranges_text(report.missing));
    }
    report.not_run = report.missing.size();
    return report;
}

}  // namespace

AssembleReport assemble(const std::vector<fs::path>& part_paths, const fs::path& out, const Study& study, const Model& model,
                        const RunPlan& plan, const Selection& selection, const json& provenance, const AssembleOptions& options) {
    std::map<std::string, columns::Spec> derived;
    for (const auto& spec : columns::fixed(model, plan)) derived.emplace(spec.name, spec);
    // The parts hold the same cells uncompressed: their size bounds the new file's.
    std::uint64_t parts_bytes = 0;
    for (const auto& part : part_paths) parts_bytes += fs::file_size(part);
    layout::AtomicFile atomic(out);
    Spool spool(temporary_path(out));
    Scan scan;
    scan.taken.assign(selection.rows(), false);
    AssembleReport report;
    {
        h5::File file = h5::File::create(atomic.temp().string(), parts_bytes < h5::in_memory_limit_bytes ? h5::Build::in_memory
                                                                                                       : h5::Build::on_disk);
        h5::Handle runs = layout::write_header(file, study, model, plan, selection, selection.rows(), true, provenance);
        h5::Handle parts_group;
        if (options.keep_part_provenance) parts_group = h5::create_group(h5::open_group(file.id(), "provenance", file.path()).id(), "parts", file.path());
        const ScanContext context{study, model, selection, derived, spool, parts_group ? parts_group.id() : -1};
        for (std::size_t k = 0; k < part_paths.size(); ++k) scan_part(part_paths[k], k, context, scan);
        parts_group = h5::Handle();
        report = check_coverage(scan, selection, options);
        // Columns: the parts' union, in name order; plan-derived values for rows no part has.
        for (const auto& [name, spec] : derived) {
            if (scan.schema.columns.count(name)) continue;
            const auto index = scan.schema.columns.size();
            scan.schema.columns.emplace(name, ColumnSchema{name, spec.type, spec.units, spec.role, spec.description, index, true});
        }
        Pass pass{model, plan, selection, derived, spool, {}, study.want_series && !model.series().empty()};
        for (const auto& entry : scan.schema.columns) pass.columns.push_back(&entry.second);
        write_runs(file, runs.id(), scan, pass, options);
        std::vector<layout::Failure> failures;
        for (auto& f : scan.failures) {
            const auto id = std::get<0>(f);
            if (id < selection.run_count && scan.taken[selection.row(id)]) failures.push_back(std::move(f));
        }
        layout::write_failures(file, std::move(failures));
        runs.close();
        layout::write_tables(file, model, plan, selection);
        run_inputs::write(file, study, model, plan, selection, options.threads);
        file.close();
    }
    atomic.commit();
    return report;
}

}  // namespace sweep
