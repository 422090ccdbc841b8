// The results writer: buffers finished runs per block of rows and writes a block's columns once
// the block is complete (blocks may complete in any order), so memory stays flat and every chunk
// is compressed once. Series are appended strictly in row order (CSR offsets).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unistd.h>

#include <hdf5_hl.h>

#include "h5.hpp"
#include "sweep/results.hpp"
#include "sweep/validate.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t block_rows = 4096;

enum class Source { run_id, point_hash, status, wall_s, param, case_index, case_label, output };

struct Column {
    std::string name;
    h5::Type type = h5::Type::f64;
    Source source = Source::output;
    std::size_t axis = 0;         // param / case columns
    std::size_t param = 0;        // param columns
    std::size_t output_slot = 0;  // output columns: index into the block's output matrix
    h5::Handle dataset;
};

struct Block {
    std::vector<RunRecord> records;  // by row offset inside the block
    std::vector<bool> filled;
    std::uint64_t count = 0;
};

std::string param_text(const json& value) { return value.is_string() ? value.get<std::string>() : canonical_dump(value); }

}  // namespace

struct ResultsWriter::Impl {
    fs::path final_path;
    fs::path temp_path;
    const Study& study;
    const Model& model;
    const RunPlan& plan;
    Selection selection;
    h5::File file;
    h5::Handle runs_group;
    std::vector<Column> columns;
    // (output, index) -> output slot; slots grow as indexed outputs appear
    std::map<std::pair<std::uint32_t, std::int32_t>, std::size_t> output_slots;
    std::vector<std::size_t> slot_column;  // slot -> column
    std::map<std::uint64_t, Block> open_blocks;
    std::vector<bool> block_done;
    std::vector<std::tuple<std::uint64_t, std::string, std::string>> failures;  // run_id, outcome, message
    bool closed = false;

    // series
    bool series = false;
    std::vector<h5::Handle> series_values;
    std::vector<std::uint64_t> series_length;
    std::vector<std::vector<std::uint64_t>> series_offsets;  // per series, rows + 1
    std::map<std::uint64_t, std::vector<SeriesValue>> pending_series;
    std::vector<bool> row_done;
    std::uint64_t next_series_row = 0;

    Impl(fs::path path, const Study& s, const Model& m, const RunPlan& p, Selection sel)
        : final_path(std::move(path)), study(s), model(m), plan(p), selection(sel) {}

    std::string where(const std::string& object) const { return temp_path.string() + ": " + object; }

    void add_column(Column column, const std::string& units, const std::string& role, const std::string& description) {
        column.dataset = h5::create_column(runs_group.id(), column.name, column.type, selection.rows(), block_rows, file.path());
        h5::write_attr(column.dataset.id(), "units", units);
        h5::write_attr(column.dataset.id(), "role", role);
        h5::write_attr(column.dataset.id(), "description", description);
        columns.push_back(std::move(column));
    }

    std::size_t slot_for(std::uint32_t output, std::int32_t index) {
        auto it = output_slots.find({output, index});
        if (it != output_slots.end()) return it->second;
        const auto& outputs = model.outputs();
        if (output >= outputs.size()) {
            throw OutputError("model " + std::string(model.name()) + " returned output #" + std::to_string(output) +
                              " but declares only " + std::to_string(outputs.size()));
        }
        const auto& decl = outputs[output];
        std::string name = decl.name;
        if (decl.indexed) {
            const auto brace = name.find("{i}");
            const std::string idx = std::to_string(index);
            if (brace != std::string::npos) name.replace(brace, 3, idx);
            else name += "_" + idx;
        }
        const std::size_t slot = slot_column.size();
        Column column{name, h5::Type::f64, Source::output};
        column.output_slot = slot;
        std::string description = decl.description;
        if (decl.indexed) description += " (index " + std::to_string(index) + ")";
        add_column(std::move(column), decl.unit, "output", description);
        slot_column.push_back(columns.size() - 1);
        output_slots.emplace(std::make_pair(output, index), slot);
        return slot;
    }

    void open(const json& provenance) {
        // A unique temporary name beside the output: the final name only ever holds a complete file.
        temp_path = final_path;
        temp_path += ".tmp-" + std::to_string(::getpid());
        file = h5::File::create(temp_path.string());
        const hid_t root = file.id();
        h5::write_attr(root, "format", std::string("sweep-results"));
        h5::write_attr(root, "format_version", std::int64_t{1});

        h5::Handle study_group = h5::create_group(root, "study", file.path());
        h5::write_string_dataset(study_group.id(), "json", study.document.dump(2), file.path());
        h5::write_string_dataset(study_group.id(), "source", study.source_text, file.path());
        h5::write_attr(study_group.id(), "sha256", study.sha256);
        h5::write_attr(study_group.id(), "name", study.name);
        h5::write_attr(study_group.id(), "model", std::string(model.name()));
        h5::write_attr(study_group.id(), "model_version", std::string(model.version()));
        h5::write_attr(study_group.id(), "run_count", static_cast<std::int64_t>(plan.run_count()));
        h5::write_attr(study_group.id(), "file", study.file.string());

        h5::Handle prov = h5::create_group(root, "provenance", file.path());
        write_attrs(prov.id(), provenance);

        runs_group = h5::create_group(root, "runs", file.path());
        h5::write_attr(runs_group.id(), "rows", static_cast<std::int64_t>(selection.rows()));
        h5::write_attr(runs_group.id(), "shard_index", static_cast<std::int64_t>(selection.shard_index));
        h5::write_attr(runs_group.id(), "shard_count", static_cast<std::int64_t>(selection.shard_count));
        add_column({"run_id", h5::Type::i64, Source::run_id}, "1", "id", "index of the run in the study (first axis slowest)");
        add_column({"point_hash", h5::Type::u64, Source::point_hash}, "1", "id",
                   "FNV-1a 64 of the canonical JSON of the run's swept values");
        add_column({"status", h5::Type::i8, Source::status}, "1", "status", "0 ok, 1 failed (see /failures), 2 not run");
        add_column({"wall_s", h5::Type::f64, Source::wall_s}, "s", "timing", "wall-clock time of the run");

        for (std::size_t a = 0; a < plan.axes().size(); ++a) {
            const auto& axis = plan.axes()[a];
            if (axis.kind == Axis::Kind::cases) {
                Column c{axis.case_column, h5::Type::i64, Source::case_index};
                c.axis = a;
                add_column(std::move(c), "1", "parameter", "index into " + axis.pointer + "/cases");
                if (!axis.case_labels.empty()) {
                    Column l{axis.case_column + "_label", h5::Type::str, Source::case_label};
                    l.axis = a;
                    add_column(std::move(l), "", "parameter", "label of the case (" + axis.pointer + "/labels)");
                }
                continue;
            }
            for (std::size_t p = 0; p < axis.params.size(); ++p) {
                const auto& param = axis.params[p];
                const bool numeric = std::all_of(param.values.begin(), param.values.end(), [](const json& v) { return v.is_number(); });
                const auto* decl = find_declaration(model, param.path);
                Column c{param.path.text(), numeric ? h5::Type::f64 : h5::Type::str, Source::param};
                c.axis = a;
                c.param = p;
                add_column(std::move(c), decl ? decl->unit : "", "parameter",
                           decl ? decl->description : "swept by " + axis.pointer);
            }
        }
        for (std::uint32_t o = 0; o < model.outputs().size(); ++o) {
            if (!model.outputs()[o].indexed) slot_for(o, -1);
        }

        block_done.assign((selection.rows() + block_rows - 1) / block_rows, false);
        series = study.want_series && !model.series().empty();
        if (series) {
            h5::Handle series_group = h5::create_group(root, "series", file.path());
            for (const auto& decl : model.series()) {
                h5::Handle group = h5::create_group(series_group.id(), decl.name, file.path());
                h5::write_attr(group.id(), "units", decl.unit);
                h5::write_attr(group.id(), "description", decl.description);
                series_values.push_back(h5::create_column(group.id(), "values", h5::Type::f64,
                                                          std::numeric_limits<std::uint64_t>::max(), 65536, file.path()));
                h5::write_attr(series_values.back().id(), "units", decl.unit);
                series_length.push_back(0);
                series_offsets.emplace_back(1, 0);
            }
            row_done.assign(selection.rows(), false);
        }
    }

    static void write_attrs(hid_t object, const json& attrs) {
        for (const auto& [key, value] : attrs.items()) {
            if (value.is_string()) h5::write_attr(object, key, value.get<std::string>());
            else if (value.is_number_integer() || value.is_boolean()) h5::write_attr(object, key, value.get<std::int64_t>());
            else if (value.is_number()) h5::write_attr(object, key, value.get<double>());
            else h5::write_attr(object, key, canonical_dump(value));
        }
    }

    void add(RunRecord&& record) {
        const std::uint64_t row = selection.row(record.run_id);
        if (record.status == RunStatus::failed) {
            failures.emplace_back(record.run_id, std::string(to_string(record.result.outcome)), record.result.message);
        }
        for (const auto& s : record.result.scalars) slot_for(s.output, s.index);  // create columns first
        if (series) {
            pending_series[row] = std::move(record.result.series);
            row_done[row] = true;
            drain_series(false);
        }
        const std::uint64_t b = row / block_rows;
        Block& block = open_blocks[b];
        const std::uint64_t first = b * block_rows;
        const std::uint64_t length = std::min(block_rows, selection.rows() - first);
        if (block.records.empty()) {
            block.records.resize(length);
            block.filled.assign(length, false);
        }
        const std::uint64_t offset = row - first;
        if (block.filled[offset]) throw OutputError(where("run " + std::to_string(record.run_id) + " added twice"));
        block.records[offset] = std::move(record);
        block.filled[offset] = true;
        if (++block.count == length) {
            flush_block(b, block);
            open_blocks.erase(b);
        }
    }

    void drain_series(bool all) {
        while (next_series_row < selection.rows() && (all || row_done[next_series_row])) {
            auto it = pending_series.find(next_series_row);
            std::vector<SeriesValue> values;
            if (it != pending_series.end()) {
                values = std::move(it->second);
                pending_series.erase(it);
            }
            for (auto& v : values) {
                if (v.series < series_values.size()) {
                    h5::append(series_values[v.series].id(), v.values, series_length[v.series], where("series values"));
                }
            }
            for (std::size_t s = 0; s < series_values.size(); ++s) series_offsets[s].push_back(series_length[s]);
            ++next_series_row;
        }
    }

    void flush_block(std::uint64_t b, Block& block) {
        const std::uint64_t first = b * block_rows;
        const std::uint64_t length = std::min(block_rows, selection.rows() - first);
        if (block.records.empty()) {
            block.records.resize(length);
            block.filled.assign(length, false);
        }
        // rows nobody ran: their id, hash and "not run"
        for (std::uint64_t i = 0; i < length; ++i) {
            if (block.filled[i]) continue;
            auto& r = block.records[i];
            r.run_id = selection.run_id(first + i);
            r.point_hash = plan.point_hash(r.run_id);
            r.status = RunStatus::not_run;
            r.wall_s = std::numeric_limits<double>::quiet_NaN();
        }
        std::vector<std::vector<std::size_t>> indices(length);
        for (std::uint64_t i = 0; i < length; ++i) indices[i] = plan.indices(block.records[i].run_id);

        const double nan = std::numeric_limits<double>::quiet_NaN();
        std::vector<std::vector<double>> outputs(slot_column.size(), std::vector<double>(length, nan));
        for (std::uint64_t i = 0; i < length; ++i) {
            for (const auto& s : block.records[i].result.scalars) outputs[output_slots.at({s.output, s.index})][i] = s.value;
        }
        for (auto& column : columns) {
            const std::string what = where("/runs/" + column.name);
            switch (column.type) {
            case h5::Type::f64: {
                std::vector<double> data(length);
                for (std::uint64_t i = 0; i < length; ++i) {
                    const auto& r = block.records[i];
                    switch (column.source) {
                    case Source::wall_s: data[i] = r.wall_s; break;
                    case Source::param:
                        data[i] = plan.axes()[column.axis].params[column.param].values[indices[i][column.axis]].get<double>();
                        break;
                    case Source::output: data[i] = outputs[column.output_slot][i]; break;
                    default: break;
                    }
                }
                h5::write_rows(column.dataset.id(), column.type, first, length, data.data(), what);
                break;
            }
            case h5::Type::i64: {
                std::vector<std::int64_t> data(length);
                for (std::uint64_t i = 0; i < length; ++i) {
                    data[i] = column.source == Source::run_id ? static_cast<std::int64_t>(block.records[i].run_id)
                                                              : static_cast<std::int64_t>(indices[i][column.axis]);
                }
                h5::write_rows(column.dataset.id(), column.type, first, length, data.data(), what);
                break;
            }
            case h5::Type::u64: {
                std::vector<std::uint64_t> data(length);
                for (std::uint64_t i = 0; i < length; ++i) data[i] = block.records[i].point_hash;
                h5::write_rows(column.dataset.id(), column.type, first, length, data.data(), what);
                break;
            }
            case h5::Type::i8: {
                std::vector<std::int8_t> data(length);
                for (std::uint64_t i = 0; i < length; ++i) data[i] = static_cast<std::int8_t>(block.records[i].status);
                h5::write_rows(column.dataset.id(), column.type, first, length, data.data(), what);
                break;
            }
            case h5::Type::str: {
                std::vector<std::string> data(length);
                for (std::uint64_t i = 0; i < length; ++i) {
                    const auto& axis = plan.axes()[column.axis];
                    data[i] = column.source == Source::case_label ? axis.case_labels[indices[i][column.axis]]
                                                                  : param_text(axis.params[column.param].values[indices[i][column.axis]]);
                }
                h5::write_string_rows(column.dataset.id(), first, data, what);
                break;
            }
            }
        }
        block_done[b] = true;
    }

    void write_failures() {
        std::sort(failures.begin(), failures.end());
        h5::Handle group = h5::create_group(file.id(), "failures", file.path());
        h5::write_attr(group.id(), "count", static_cast<std::int64_t>(failures.size()));
        const auto n = failures.size();
        h5::Handle ids = h5::create_column(group.id(), "run_id", h5::Type::i64, n, 4096, file.path());
        h5::Handle outcomes = h5::create_column(group.id(), "outcome", h5::Type::str, n, 4096, file.path());
        h5::Handle messages = h5::create_column(group.id(), "message", h5::Type::str, n, 4096, file.path());
        std::vector<std::int64_t> id_data;
        std::vector<std::string> outcome_data, message_data;
        for (const auto& [id, outcome, message] : failures) {
            id_data.push_back(static_cast<std::int64_t>(id));
            outcome_data.push_back(outcome);
            message_data.push_back(message);
        }
        h5::write_rows(ids.id(), h5::Type::i64, 0, n, id_data.data(), where("/failures/run_id"));
        h5::write_string_rows(outcomes.id(), 0, outcome_data, where("/failures/outcome"));
        h5::write_string_rows(messages.id(), 0, message_data, where("/failures/message"));
    }

    void write_series_offsets() {
        if (!series) return;
        drain_series(true);
        for (std::size_t s = 0; s < series_values.size(); ++s) {
            const std::string name = "/series/" + model.series()[s].name;
            h5::Handle group = h5::open_group(file.id(), name, file.path());
            const auto& offsets = series_offsets[s];
            h5::Handle dataset = h5::create_column(group.id(), "offsets", h5::Type::u64, offsets.size(), 65536, file.path());
            h5::write_rows(dataset.id(), h5::Type::u64, 0, offsets.size(), offsets.data(), where(name + "/offsets"));
        }
    }

    // A pure grid of numeric axes gets its gridded outputs as N-D datasets with dimension scales.
    void write_tables() {
        if (!selection.whole() || plan.axes().empty()) return;
        for (const auto& axis : plan.axes()) if (!axis.numeric_single_param()) return;
        bool any = false;
        for (const auto& decl : model.outputs()) any = any || (!decl.grid_name.empty() && !decl.indexed);
        if (!any || plan.run_count() > 100'000'000) return;

        h5::Handle tables = h5::create_group(file.id(), "tables", file.path());
        h5::Handle group = h5::create_group(tables.id(), std::string(model.name()), file.path());
        std::vector<hsize_t> dims;
        std::vector<h5::Handle> scales;
        for (const auto& axis : plan.axes()) {
            const auto& param = axis.params.front();
            dims.push_back(param.values.size());
            std::vector<double> values;
            for (const auto& v : param.values) values.push_back(v.get<double>());
            h5::Handle scale = h5::create_column(group.id(), param.path.text(), h5::Type::f64, values.size(), values.size(), file.path());
            h5::write_rows(scale.id(), h5::Type::f64, 0, values.size(), values.data(), where("/tables scale"));
            const auto* decl = find_declaration(model, param.path);
            h5::write_attr(scale.id(), "units", decl ? decl->unit : std::string());
            h5::check(H5DSset_scale(scale.id(), param.path.text().c_str()), where("dimension scale " + param.path.text()));
            scales.push_back(std::move(scale));
        }
        for (std::uint32_t o = 0; o < model.outputs().size(); ++o) {
            const auto& decl = model.outputs()[o];
            if (decl.grid_name.empty() || decl.indexed) continue;
            const auto& column = columns[slot_column[output_slots.at({o, -1})]];
            const std::vector<double> data = h5::read_doubles(column.dataset.id(), where("/runs/" + column.name));
            h5::Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose, "table space");
            h5::Handle dataset(H5Dcreate2(group.id(), decl.grid_name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT,
                                          H5P_DEFAULT),
                               H5Dclose, where("creating /tables/" + decl.grid_name));
            h5::check(H5Dwrite(dataset.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), where("writing table"));
            h5::write_attr(dataset.id(), "units", decl.unit);
            h5::write_attr(dataset.id(), "description", decl.description + " (failed runs: NaN)");
            for (unsigned d = 0; d < scales.size(); ++d) {
                h5::check(H5DSattach_scale(dataset.id(), scales[d].id(), d), where("attaching dimension scale"));
            }
        }
    }

    void close(const json& final_provenance) {
        for (std::uint64_t b = 0; b < block_done.size(); ++b) {
            if (block_done[b]) continue;
            auto it = open_blocks.find(b);
            Block empty;
            flush_block(b, it == open_blocks.end() ? empty : it->second);
        }
        open_blocks.clear();
        write_series_offsets();
        write_failures();
        write_tables();
        {
            h5::Handle prov = h5::open_group(file.id(), "provenance", file.path());
            write_attrs(prov.id(), final_provenance);
        }
        columns.clear();
        series_values.clear();
        runs_group.close();
        file.close();
        std::error_code ec;
        fs::rename(temp_path, final_path, ec);
        if (ec) throw OutputError(final_path.string() + ": cannot move the finished file into place: " + ec.message());
        closed = true;
    }
};

ResultsWriter::ResultsWriter(fs::path path, const Study& study, const Model& model, const RunPlan& plan, Selection selection,
                             json provenance)
    : impl_(std::make_unique<Impl>(std::move(path), study, model, plan, selection)) {
    try {
        impl_->open(provenance);
    } catch (...) {
        std::error_code ec;
        impl_->columns.clear();
        impl_->runs_group = {};
        impl_->file = {};
        fs::remove(impl_->temp_path, ec);
        throw;
    }
}

ResultsWriter::~ResultsWriter() {
    if (impl_ && !impl_->closed) {
        impl_->columns.clear();
        impl_->series_values.clear();
        impl_->runs_group = {};
        impl_->file = {};
        std::error_code ec;
        fs::remove(impl_->temp_path, ec);
    }
}

void ResultsWriter::add(RunRecord&& record) { impl_->add(std::move(record)); }

void ResultsWriter::close(const json& final_provenance) { impl_->close(final_provenance); }

}  // namespace sweep
