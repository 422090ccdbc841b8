// Combines result parts (journal batches, shard files) into one complete results file, block by
// block in run_id order, with only the parts overlapping the current block open: memory stays flat.
#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <variant>

#include "chunk_compressor.hpp"
#include "columns.hpp"
#include "layout.hpp"
#include "run_inputs.hpp"
#include "sweep/results.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t block_rows = 4096;

struct ColumnSchema {
    std::string name;
    h5::Type type;
    std::string units, role, description;
};

struct Part {
    fs::path path;
    std::vector<std::int64_t> ids;      // rows of the part, ascending
    std::vector<std::int8_t> status;
    std::set<std::string> columns;
    json provenance;
    // open while the assembly passes through its run_ids
    std::optional<h5::File> file;
    std::map<std::string, h5::Handle> datasets;
};

std::string ranges_text(const std::vector<std::uint64_t>& ids, std::size_t limit = 20) {
    std::string out;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < ids.size() && shown < limit; ++shown) {
        std::size_t j = i;
        while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
        out += (out.empty() ? "" : ", ") + std::to_string(ids[i]) + (j > i ? "-" + std::to_string(ids[j]) : "");
        i = j + 1;
    }
    if (shown == limit && !ids.empty()) out += ", ...";
    return out;
}

h5::Handle open_dataset(hid_t parent, const std::string& name, const std::string& what) {
    return h5::Handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "opening " + what);
}

void scan(Part& part, const Study& study, const Model& model, std::map<std::string, ColumnSchema>& schema,
          std::vector<layout::Failure>& failures) {
    const std::string p = part.path.string();
    h5::File file = h5::File::open_read(p);
    if (h5::read_attr_string(file.id(), "format") != "sweep-results") throw InputError("", p + ": not a sweep results file");
    h5::Handle study_group = h5::open_group(file.id(), "study", p);
    const auto sha = h5::read_attr_string(study_group.id(), "sha256");
    // By run identity where both have one: a resumed journal's name or description may have changed.
    const auto run_sha = h5::read_attr_string(study_group.id(), "run_sha256");
    if (!run_sha.empty() && !study.run_sha256.empty() ? run_sha != study.run_sha256 : sha != study.sha256) {
        throw InputError("", p + ": comes from another study (sha256 " + sha.substr(0, 16) + "..., expected " + study.sha256.substr(0, 16) +
                                 "...)");
    }
    const auto version = h5::read_attr_string(study_group.id(), "model_version");
    if (version != model.version()) {
        throw InputError("", p + ": was computed by model version " + version + ", not " + std::string(model.version()));
    }
    if (h5::exists(file.id(), "provenance")) {
        h5::Handle prov = h5::open_group(file.id(), "provenance", p);
        part.provenance = layout::read_attrs(prov.id());
    }
    h5::Handle runs = h5::open_group(file.id(), "runs", p);
    for (const auto& name : h5::member_names(runs.id(), p)) {
        h5::Handle d = open_dataset(runs.id(), name, p + ": /runs/" + name);
        const auto type = columns::type_of(d.id());
        auto it = schema.find(name);
        if (it == schema.end()) {  // the first part to hold a column gives its attributes
            schema.emplace(name, ColumnSchema{name, type, h5::read_attr_string(d.id(), "units"), h5::read_attr_string(d.id(), "role"),
                                              h5::read_attr_string(d.id(), "description")});
        } else if (it->second.type != type) {
            throw InputError("", p + ": /runs/" + name + " has another type than in the other parts");
        }
        part.columns.insert(name);
        if (name == "run_id") part.ids = h5::read_int64(d.id(), p + ": /runs/run_id");
        if (name == "status") {
            for (auto v : h5::read_int64(d.id(), p + ": /runs/status")) part.status.push_back(static_cast<std::int8_t>(v));
        }
    }
    if (part.ids.size() != part.status.size()) throw InputError("", p + ": /runs/run_id and /runs/status differ in length");
    if (!std::is_sorted(part.ids.begin(), part.ids.end())) throw InputError("", p + ": /runs/run_id is not in ascending order");
    if (h5::exists(file.id(), "failures/run_id")) {
        h5::Handle ids = open_dataset(file.id(), "failures/run_id", p);
        h5::Handle outcomes = open_dataset(file.id(), "failures/outcome", p);
        h5::Handle messages = open_dataset(file.id(), "failures/message", p);
        const auto id = h5::read_int64(ids.id(), p);
        const auto outcome = h5::read_strings(outcomes.id(), p);
        const auto message = h5::read_strings(messages.id(), p);
        for (std::size_t i = 0; i < id.size(); ++i) failures.emplace_back(static_cast<std::uint64_t>(id[i]), outcome[i], message[i]);
    }
}

using Buffer = std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::uint64_t>, std::vector<std::int8_t>,
                            std::vector<std::string>>;

// The value a row has when no part holds it: derived from the plan (ids, parameters), else empty.
// `covered` rows are overwritten from the parts: the costly point hash is computed only for the others.
Buffer defaults(const ColumnSchema& column, const std::map<std::string, columns::Spec>& derived, const RunPlan& plan,
                const std::vector<std::uint64_t>& ids, const std::vector<bool>& covered) {
    const auto n = ids.size();
    auto spec_it = derived.find(column.name);
    const columns::Spec* spec = spec_it == derived.end() ? nullptr : &spec_it->second;
    switch (column.type) {
    case h5::Type::f64:
        if (spec && spec->source == columns::Source::param) return columns::param_numbers(*spec, plan, ids);
        return std::vector<double>(n, std::numeric_limits<double>::quiet_NaN());
    case h5::Type::i64:
        if (spec && spec->source == columns::Source::case_index) return columns::case_indices(*spec, plan, ids);
        if (spec && spec->source == columns::Source::param) return columns::param_integers(*spec, plan, ids);
        if (column.name == "run_id") return std::vector<std::int64_t>(ids.begin(), ids.end());
        return std::vector<std::int64_t>(n, 0);
    case h5::Type::u64: {
        std::vector<std::uint64_t> v(n, 0);
        if (column.name == "point_hash") {
            for (std::size_t i = 0; i < n; ++i) {
                if (!covered[i]) v[i] = plan.point_hash(ids[i]);
            }
        }
        return v;
    }
    case h5::Type::i8: return std::vector<std::int8_t>(n, column.name == "status" ? std::int8_t{2} : std::int8_t{0});
    case h5::Type::b8:
        if (spec && spec->source == columns::Source::param) return columns::param_flags(*spec, plan, ids);
        return std::vector<std::int8_t>(n, 0);
    case h5::Type::str:
        if (spec) return columns::param_strings(*spec, plan, ids);
        return std::vector<std::string>(n);
    }
    return std::vector<double>{};
}

}  // namespace

AssembleReport assemble(const std::vector<fs::path>& part_paths, const fs::path& out, const Study& study, const Model& model,
                        const RunPlan& plan, const Selection& selection, const json& provenance, const AssembleOptions& options) {
    std::map<std::string, ColumnSchema> schema;
    std::vector<layout::Failure> all_failures;
    std::vector<Part> parts(part_paths.size());
    for (std::size_t k = 0; k < parts.size(); ++k) {
        parts[k].path = part_paths[k];
        scan(parts[k], study, model, schema, all_failures);
    }
    // Every run of the selection exactly once (rows marked "not run" in a part do not count).
    AssembleReport report;
    report.rows = selection.rows();
    std::vector<std::uint8_t> taken(selection.rows(), 0);
    for (const auto& part : parts) {
        for (std::size_t i = 0; i < part.ids.size(); ++i) {
            const auto id = static_cast<std::uint64_t>(part.ids[i]);
            if (id >= selection.run_count || (id - selection.shard_index) % selection.shard_count != 0 || id < selection.shard_index) {
                throw InputError("", part.path.string() + ": run_id " + std::to_string(id) + " is not a run of this " +
                                         (selection.whole() ? "study" : "shard"));
            }
            if (part.status[i] == static_cast<std::int8_t>(RunStatus::not_run)) continue;
            auto& t = taken[selection.row(id)];
            if (t == 1) report.duplicate.push_back(id);
            t = 1;
        }
    }
    for (std::uint64_t row = 0; row < selection.rows(); ++row) {
        if (!taken[row]) report.missing.push_back(selection.run_id(row));
    }
    std::sort(report.duplicate.begin(), report.duplicate.end());
    if (!report.duplicate.empty()) {
        throw InputError("", std::to_string(report.duplicate.size()) + " run_ids appear in more than one part: " +
                                 ranges_text(report.duplicate));
    }
    if (!report.missing.empty() && !options.allow_missing) {
        throw InputError("", std::to_string(report.missing.size()) + " of " + std::to_string(selection.rows()) +
                                 " runs are in no part: run_id " + ranges_text(report.missing));
    }
    report.not_run = report.missing.size();

    // Columns: the parts' union, in name order; plan-derived values for rows no part has.
    std::map<std::string, columns::Spec> derived;
    for (const auto& spec : columns::fixed(model, plan)) derived.emplace(spec.name, spec);
    for (const auto& [name, spec] : derived) {
        if (!schema.count(name)) schema.emplace(name, ColumnSchema{name, spec.type, spec.units, spec.role, spec.description});
    }

    // The parts hold the same cells uncompressed: their size bounds the new file's.
    std::uint64_t parts_bytes = 0;
    for (const auto& part : parts) parts_bytes += fs::file_size(part.path);
    layout::AtomicFile atomic(out);
    {
        h5::File file = h5::File::create(atomic.temp().string(), parts_bytes < h5::in_memory_limit_bytes ? h5::Build::in_memory
                                                                                                       : h5::Build::on_disk);
        const std::string where = file.path();
        h5::Handle runs = layout::write_header(file, study, model, plan, selection, selection.rows(), true, provenance);
        std::map<std::string, h5::Handle> targets;
        std::optional<h5::ChunkCompressor> compressor;  // after targets: stopped before they close
        if (options.threads > 1) compressor.emplace();
        for (const auto& [name, column] : schema) {
            targets[name] = h5::create_column(runs.id(), name, column.type, selection.rows(), block_rows, where);
            h5::write_attr(targets[name].id(), "units", column.units);
            h5::write_attr(targets[name].id(), "role", column.role);
            h5::write_attr(targets[name].id(), "description", column.description);
        }
        const bool series = study.want_series && !model.series().empty();
        std::vector<h5::Handle> series_values;
        std::vector<std::uint64_t> series_length(model.series().size(), 0);
        std::vector<std::vector<std::uint64_t>> series_offsets(model.series().size(), std::vector<std::uint64_t>{0});
        if (series) {
            h5::Handle group = h5::create_group(file.id(), "series", where);
            for (const auto& decl : model.series()) {
                h5::Handle one = h5::create_group(group.id(), decl.name, where);
                h5::write_attr(one.id(), "units", decl.unit);
                h5::write_attr(one.id(), "description", decl.description);
                series_values.push_back(h5::create_column(one.id(), "values", h5::Type::f64, std::numeric_limits<std::uint64_t>::max(),
                                                          65536, where));
                h5::write_attr(series_values.back().id(), "units", decl.unit);
            }
        }

        for (std::uint64_t first = 0; first < selection.rows(); first += block_rows) {
            const std::uint64_t count = std::min(block_rows, selection.rows() - first);
            std::vector<std::uint64_t> ids(count);
            for (std::uint64_t i = 0; i < count; ++i) ids[i] = selection.run_id(first + i);
            const auto lo_id = static_cast<std::int64_t>(ids.front()), hi_id = static_cast<std::int64_t>(ids.back());

            struct Slice { Part* part; std::size_t lo, hi; };
            std::vector<Slice> slices;
            for (auto& part : parts) {
                if (part.ids.empty() || part.ids.back() < lo_id || part.ids.front() > hi_id) continue;
                const auto lo = static_cast<std::size_t>(std::lower_bound(part.ids.begin(), part.ids.end(), lo_id) - part.ids.begin());
                const auto hi = static_cast<std::size_t>(std::upper_bound(part.ids.begin(), part.ids.end(), hi_id) - part.ids.begin());
                if (lo == hi) continue;
                if (!part.file) {
                    part.file = h5::File::open_read(part.path.string());
                    h5::Handle part_runs = h5::open_group(part.file->id(), "runs", part.path.string());
                    for (const auto& name : part.columns) {
                        part.datasets[name] = open_dataset(part_runs.id(), name, part.path.string() + ": /runs/" + name);
                    }
                }
                slices.push_back({&part, lo, hi});
            }
            auto target_row = [&](const Part& part, std::size_t i) { return selection.row(static_cast<std::uint64_t>(part.ids[i])) - first; };
            auto counts = [&](const Part& part, std::size_t i) { return part.status[i] != static_cast<std::int8_t>(RunStatus::not_run); };

            std::vector<bool> covered(count, false);
            for (const auto& s : slices) {
                for (std::size_t i = s.lo; i < s.hi; ++i) {
                    if (counts(*s.part, i)) covered[target_row(*s.part, i)] = true;
                }
            }
            for (const auto& entry : schema) {
                // not a structured binding: clang 14 (the fuzz build) cannot capture those in lambdas
                const auto& name = entry.first;
                const auto& column = entry.second;
                Buffer buffer = defaults(column, derived, plan, ids, covered);
                for (const auto& s : slices) {
                    if (!s.part->columns.count(name)) continue;
                    const hid_t source = s.part->datasets.at(name).id();
                    const std::string what = s.part->path.string() + ": /runs/" + name;
                    std::visit(
                        [&](auto& values) {
                            using T = typename std::decay_t<decltype(values)>::value_type;
                            std::vector<T> read;
                            if constexpr (std::is_same_v<T, std::string>) {
                                read = h5::read_string_rows(source, s.lo, s.hi - s.lo, what);
                            } else {
                                read.resize(s.hi - s.lo);
                                h5::read_rows(source, column.type, s.lo, s.hi - s.lo, read.data(), what);
                            }
                            for (std::size_t i = s.lo; i < s.hi; ++i) {
                                if (counts(*s.part, i)) values[target_row(*s.part, i)] = std::move(read[i - s.lo]);
                            }
                        },
                        buffer);
                }
                const std::string what = where + ": /runs/" + name;
                std::visit(
                    [&](auto& values) {
                        using T = typename std::decay_t<decltype(values)>::value_type;
                        if constexpr (std::is_same_v<T, std::string>) h5::write_string_rows(targets.at(name).id(), first, values, what);
                        else if (compressor) compressor->write(targets.at(name).id(), column.type, first, count, values.data(), what);
                        else h5::write_rows(targets.at(name).id(), column.type, first, count, values.data(), what);
                    },
                    buffer);
            }

            if (series) {
                for (std::size_t k = 0; k < model.series().size(); ++k) {
                    std::vector<std::vector<double>> per_row(count);
                    const std::string name = "series/" + model.series()[k].name;
                    for (const auto& s : slices) {
                        if (!h5::exists(s.part->file->id(), name + "/offsets")) continue;
                        const std::string what = s.part->path.string() + ": /" + name;
                        h5::Handle offsets_ds = open_dataset(s.part->file->id(), name + "/offsets", what);
                        h5::Handle values_ds = open_dataset(s.part->file->id(), name + "/values", what);
                        std::vector<std::uint64_t> offsets(s.hi - s.lo + 1);
                        h5::read_rows(offsets_ds.id(), h5::Type::u64, s.lo, offsets.size(), offsets.data(), what);
                        std::vector<double> values(offsets.back() - offsets.front());
                        h5::read_rows(values_ds.id(), h5::Type::f64, offsets.front(), values.size(), values.data(), what);
                        for (std::size_t i = s.lo; i < s.hi; ++i) {
                            if (!counts(*s.part, i)) continue;
                            const auto begin = values.begin() + static_cast<std::ptrdiff_t>(offsets[i - s.lo] - offsets.front());
                            const auto end = values.begin() + static_cast<std::ptrdiff_t>(offsets[i - s.lo + 1] - offsets.front());
                            per_row[target_row(*s.part, i)].assign(begin, end);
                        }
                    }
                    for (const auto& row_values : per_row) {
                        h5::append(series_values[k].id(), row_values, series_length[k], where + ": /" + name + "/values");
                        series_offsets[k].push_back(series_length[k]);
                    }
                }
            }
            // parts wholly behind us are closed: only the ones straddling the next block stay open
            for (auto& part : parts) {
                if (part.file && part.ids.back() <= hi_id) {
                    part.datasets.clear();
                    part.file.reset();
                }
            }
        }
        for (auto& part : parts) {
            part.datasets.clear();
            part.file.reset();
        }
        if (series) {
            for (std::size_t k = 0; k < model.series().size(); ++k) {
                h5::Handle group = h5::open_group(file.id(), "series/" + model.series()[k].name, where);
                h5::Handle o = h5::create_column(group.id(), "offsets", h5::Type::u64, series_offsets[k].size(), 65536, where);
                h5::write_rows(o.id(), h5::Type::u64, 0, series_offsets[k].size(), series_offsets[k].data(), where + ": series offsets");
            }
            series_values.clear();
        }
        std::vector<layout::Failure> failures;
        for (auto& f : all_failures) {
            const auto id = std::get<0>(f);
            if (id < selection.run_count && taken[selection.row(id)]) failures.push_back(std::move(f));
        }
        layout::write_failures(file, std::move(failures));
        if (options.keep_part_provenance) {
            h5::Handle prov = h5::open_group(file.id(), "provenance", where);
            h5::Handle group = h5::create_group(prov.id(), "parts", where);
            for (std::size_t k = 0; k < parts.size(); ++k) {
                h5::Handle one = h5::create_group(group.id(), std::to_string(k), where);
                h5::write_attr(one.id(), "file", parts[k].path.string());
                layout::write_attrs(one.id(), parts[k].provenance);
            }
        }
        if (compressor) compressor->finish();
        targets.clear();
        runs.close();
        layout::write_tables(file, model, plan, selection);
        run_inputs::write(file, study, model, plan, selection, options.threads);
        file.close();
    }
    atomic.commit();
    return report;
}

}  // namespace sweep
