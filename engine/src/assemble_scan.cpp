// The assembler's first pass: each part opened once, checked, and its cells copied to the spool.
#include <algorithm>

#include "assemble_parts.hpp"
#include "sweep/id_ranges.hpp"

namespace sweep::assembly {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t slab_rows = 65536;  // rows copied at a time

h5::Handle open_dataset(hid_t parent, const std::string& name, const std::string& what) {
    return h5::Handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "opening " + what);
}

void check_study(const h5::File& file, const std::string& p, const Study& study, const Model& model) {
    if (h5::read_attr_string(file.id(), "format") != "sweep-results") throw InputError("", p + ": not a sweep results file");
    h5::Handle group = h5::open_group(file.id(), "study", p);
    const auto sha = h5::read_attr_string(group.id(), "sha256");
    // By run identity where both have one: a resumed journal's name or description may have changed.
    const auto run_sha = h5::read_attr_string(group.id(), "run_sha256");
    if (!run_sha.empty() && !study.run_sha256.empty() ? run_sha != study.run_sha256 : sha != study.sha256) {
        throw InputError("", p + ": comes from another study (sha256 " + sha.substr(0, 16) + "..., expected " + study.sha256.substr(0, 16) +
                                 "...)");
    }
    const auto version = h5::read_attr_string(group.id(), "model_version");
    if (version != model.version()) {
        throw InputError("", p + ": was computed by model version " + version + ", not " + std::string(model.version()));
    }
}

// Copies rows [0, rows) of a numeric dataset to the spool as `type`, a slab at a time. An output
// stored as a double by an older sweep (integer outputs were float64 columns) goes in as int64
// with NaN as missing, and the other way round: one file, one type per column.
std::uint64_t spool_dataset(hid_t dataset, h5::Type stored, h5::Type type, std::uint64_t rows, Spool& spool, const std::string& what) {
    const std::size_t size = element_size(type);
    const bool to_integers = stored == h5::Type::f64 && type == h5::Type::i64;
    std::vector<unsigned char> slab(std::min(rows, slab_rows) * size);
    std::vector<double> reals(to_integers ? std::min(rows, slab_rows) : 0);
    const std::uint64_t at = spool.size();
    for (std::uint64_t first = 0; first < rows; first += slab_rows) {
        const std::uint64_t count = std::min(slab_rows, rows - first);
        if (to_integers) {
            reals.resize(count);
            h5::read_rows(dataset, h5::Type::f64, first, count, reals.data(), what);
            const auto integers = columns::integers_of(reals);
            spool.append(integers.data(), count * size);
            continue;
        }
        h5::read_rows(dataset, type, first, count, slab.data(), what);
        spool.append(slab.data(), count * size);
    }
    return at;
}

// The type a column has in the new file: an output's as the model declares it (a part of an older
// sweep may hold it as float64), any other column's as the first part holds it.
h5::Type wanted_type(h5::Type stored, const std::string& name, const std::string& role, const Model& model) {
    if (role != "output" || (stored != h5::Type::f64 && stored != h5::Type::i64)) return stored;
    const auto which = columns::output_of(model, name);
    return which ? columns::output(model, which->first, which->second).type : stored;
}

bool convertible(h5::Type stored, h5::Type type) {
    return stored == type || (stored == h5::Type::f64 && type == h5::Type::i64) || (stored == h5::Type::i64 && type == h5::Type::f64);
}

// The column in the study's schema (the first part to hold it gives its attributes).
ColumnSchema& schema_column(hid_t dataset, const std::string& name, const std::string& p, const ScanContext& context, Scan& scan) {
    const auto type = columns::type_of(dataset);
    auto& columns = scan.schema.columns;
    auto it = columns.find(name);
    if (it == columns.end()) {
        const auto spec = context.derived.find(name);
        const bool from_plan = spec != context.derived.end() && (spec->second.source == columns::Source::param ||
                                                                 spec->second.source == columns::Source::case_index ||
                                                                 spec->second.source == columns::Source::case_label);
        const auto role = h5::read_attr_string(dataset, "role");
        ColumnSchema column{name,     wanted_type(type, name, role, context.model), h5::read_attr_string(dataset, "units"),
                            role,     h5::read_attr_string(dataset, "description"), columns.size(),
                            from_plan};
        it = columns.emplace(name, std::move(column)).first;
        if (name == "run_id") scan.schema.run_id = it->second.index;
        if (name == "status") scan.schema.status = it->second.index;
    } else if (it->second.type != type && !(it->second.role == "output" && convertible(type, it->second.type))) {
        throw InputError("", p + ": /runs/" + name + " has another type than in the other parts");
    }
    if (type == h5::Type::str && !it->second.from_plan) {
        throw InputError("", p + ": /runs/" + name + " is a text column the study does not define");
    }
    return it->second;
}

// Checks the part's run_ids (ascending, of this selection) and marks the runs it holds.
void cover(hid_t ids_dataset, hid_t status_dataset, Part& part, const Selection& selection, Scan& scan) {
    const std::string p = part.path.string();
    std::vector<std::int64_t> ids;
    std::vector<std::int8_t> status;
    std::int64_t previous = -1;
    for (std::uint64_t first = 0; first < part.rows; first += slab_rows) {
        const std::uint64_t count = std::min(slab_rows, part.rows - first);
        ids.resize(count);
        status.resize(count);
        h5::read_rows(ids_dataset, h5::Type::i64, first, count, ids.data(), p + ": /runs/run_id");
        h5::read_rows(status_dataset, h5::Type::i8, first, count, status.data(), p + ": /runs/status");
        for (std::uint64_t i = 0; i < count; ++i) {
            const auto id = static_cast<std::uint64_t>(ids[i]);
            if (ids[i] <= previous) throw InputError("", p + ": /runs/run_id is not in ascending order");
            previous = ids[i];
            if (id >= selection.run_count || id < selection.shard_index || (id - selection.shard_index) % selection.shard_count != 0) {
                throw InputError("", p + ": run_id " + std::to_string(id) + " is not a run of this " + (selection.whole() ? "study" : "shard"));
            }
            if (status[i] == static_cast<std::int8_t>(RunStatus::not_run)) continue;  // does not count
            const std::uint64_t row = selection.row(id);
            if (scan.taken[row]) scan.duplicate.push_back(id);
            scan.taken[row] = true;
        }
        if (first == 0 && count > 0) part.first_id = ids.front();
        part.last_id = ids.empty() ? part.last_id : ids.back();
    }
}

void spool_runs(const h5::File& file, Part& part, const ScanContext& context, Scan& scan) {
    const std::string p = part.path.string();
    h5::Handle runs = h5::open_group(file.id(), "runs", p);
    const auto names = h5::member_names(runs.id(), p);
    if (std::find(names.begin(), names.end(), "run_id") == names.end() || std::find(names.begin(), names.end(), "status") == names.end()) {
        throw InputError("", p + ": /runs has no run_id or no status column");
    }
    h5::Handle ids = open_dataset(runs.id(), "run_id", p + ": /runs/run_id");
    part.rows = h5::length(ids.id());
    for (const auto& name : names) {
        h5::Handle d = open_dataset(runs.id(), name, p + ": /runs/" + name);
        const ColumnSchema& column = schema_column(d.id(), name, p, context, scan);
        if (h5::length(d.id()) != part.rows) throw InputError("", p + ": /runs/run_id and /runs/" + name + " differ in length");
        if (part.column_at.size() < scan.schema.columns.size()) part.column_at.resize(scan.schema.columns.size(), absent);
        if (column.from_plan) continue;
        part.column_at[column.index] =
            spool_dataset(d.id(), columns::type_of(d.id()), column.type, part.rows, context.spool, p + ": /runs/" + name);
    }
    h5::Handle status = open_dataset(runs.id(), "status", p + ": /runs/status");
    cover(ids.id(), status.id(), part, context.selection, scan);
}

void spool_series(const h5::File& file, Part& part, const ScanContext& context) {
    const std::string p = part.path.string();
    const auto& decls = context.model.series();
    part.offsets_at.assign(decls.size(), absent);
    part.values_at.assign(decls.size(), absent);
    if (!context.study.want_series) return;
    for (std::size_t k = 0; k < decls.size(); ++k) {
        const std::string name = "series/" + decls[k].name;
        if (!h5::exists(file.id(), name + "/offsets")) continue;
        h5::Handle offsets = open_dataset(file.id(), name + "/offsets", p + ": /" + name + "/offsets");
        h5::Handle values = open_dataset(file.id(), name + "/values", p + ": /" + name + "/values");
        if (h5::length(offsets.id()) != part.rows + 1) throw InputError("", p + ": /" + name + "/offsets is not one longer than /runs/run_id");
        std::uint64_t last = 0;
        h5::read_rows(offsets.id(), h5::Type::u64, part.rows, 1, &last, p + ": /" + name + "/offsets");
        if (last != h5::length(values.id())) throw InputError("", p + ": /" + name + "/offsets does not end at the length of its values");
        part.offsets_at[k] =
            spool_dataset(offsets.id(), h5::Type::u64, h5::Type::u64, part.rows + 1, context.spool, p + ": /" + name + "/offsets");
        part.values_at[k] = spool_dataset(values.id(), h5::Type::f64, h5::Type::f64, last, context.spool, p + ": /" + name + "/values");
    }
}

void read_failures(const h5::File& file, const std::string& p, Scan& scan) {
    if (!h5::exists(file.id(), "failures/run_id")) return;
    h5::Handle ids = open_dataset(file.id(), "failures/run_id", p);
    h5::Handle outcomes = open_dataset(file.id(), "failures/outcome", p);
    h5::Handle messages = open_dataset(file.id(), "failures/message", p);
    const auto id = h5::read_int64(ids.id(), p);
    const auto outcome = h5::read_strings(outcomes.id(), p);
    const auto message = h5::read_strings(messages.id(), p);
    if (outcome.size() != id.size() || message.size() != id.size()) throw InputError("", p + ": /failures columns differ in length");
    for (std::size_t i = 0; i < id.size(); ++i) scan.failures.emplace_back(static_cast<std::uint64_t>(id[i]), outcome[i], message[i]);
}

}  // namespace

std::size_t element_size(h5::Type type) {
    switch (type) {
    case h5::Type::i8: return 1;
    case h5::Type::str: return 0;
    default: return 8;
    }
}

std::string ranges_text(const std::vector<std::uint64_t>& ids, std::size_t limit) { return id_ranges(ids, ", ", limit); }

void scan_part(const fs::path& path, std::size_t k, const ScanContext& context, Scan& scan) {
    const std::string p = path.string();
    Part part;
    part.path = path;
    h5::File file = h5::File::open_read(p);
    check_study(file, p, context.study, context.model);
    spool_runs(file, part, context, scan);
    spool_series(file, part, context);
    read_failures(file, p, scan);
    if (context.provenance_parts >= 0) {
        // written now, not kept: the memory of a merge does not grow with its parts' provenance
        h5::Handle one = h5::create_group(context.provenance_parts, std::to_string(k), "the merged file");
        h5::write_attr(one.id(), "file", p);
        if (h5::exists(file.id(), "provenance")) {
            h5::Handle prov = h5::open_group(file.id(), "provenance", p);
            layout::write_attrs(one.id(), layout::read_attrs(prov.id()));
        }
    }
    scan.parts.push_back(std::move(part));
}

}  // namespace sweep::assembly
