// Writes a set of finished runs as one results file: a journal batch, or (with fill) a complete file.
#include <algorithm>
#include <limits>
#include <map>

#include "columns.hpp"
#include "layout.hpp"
#include "run_inputs.hpp"
#include "sweep/results.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t chunk_rows = 4096;

// (output, index) -> slot in `values`. Every scalar of every run is looked up (a batch of 4096 train
// runs has 4096 x 94), so by direct indexing: a std::map of pairs was 8 % of write_part's
// instructions. Indices beyond `direct_limit` (none of the models has such) go to a map.
class SlotTable {
public:
    static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
    std::size_t find(std::uint32_t output, std::int32_t index) const {
        if (!direct(index)) {
            const auto it = far_.find({output, index});
            return it == far_.end() ? none : it->second;
        }
        const auto k = static_cast<std::size_t>(index + 1);
        return output < table_.size() && k < table_[output].size() ? table_[output][k] : none;
    }
    void add(std::uint32_t output, std::int32_t index) {
        const std::size_t slot = count_++;
        if (!direct(index)) {
            far_.emplace(std::make_pair(output, index), slot);
            return;
        }
        const auto k = static_cast<std::size_t>(index + 1);
        if (output >= table_.size()) table_.resize(output + 1);
        if (k >= table_[output].size()) table_[output].resize(k + 1, none);
        table_[output][k] = slot;
    }
    std::size_t size() const { return count_; }

private:
    static constexpr std::int32_t direct_limit = 4096;
    static bool direct(std::int32_t index) { return index >= -1 && index <= direct_limit; }
    std::vector<std::vector<std::size_t>> table_;  // [output][index + 1]
    std::map<std::pair<std::uint32_t, std::int32_t>, std::size_t> far_;
    std::size_t count_ = 0;
};

void write_column(hid_t runs, const columns::Spec& spec, const std::vector<RunRecord>& records,
                  const std::vector<std::uint64_t>& ids, const RunPlan& plan, const std::vector<double>* outputs,
                  const std::string& file, bool compress) {
    const auto n = ids.size();
    h5::Handle dataset = h5::create_column(runs, spec.name, spec.type, n, chunk_rows, file, compress);
    columns::write_attrs(dataset.id(), spec);
    const std::string what = file + ": /runs/" + spec.name;
    switch (spec.source) {
    case columns::Source::run_id: {
        std::vector<std::int64_t> v(ids.begin(), ids.end());
        h5::write_rows(dataset.id(), spec.type, 0, n, v.data(), what);
        break;
    }
    case columns::Source::point_hash: {
        std::vector<std::uint64_t> v;
        for (const auto& r : records) v.push_back(r.point_hash);
        h5::write_rows(dataset.id(), spec.type, 0, n, v.data(), what);
        break;
    }
    case columns::Source::status: {
        std::vector<std::int8_t> v;
        for (const auto& r : records) v.push_back(static_cast<std::int8_t>(r.status));
        h5::write_rows(dataset.id(), spec.type, 0, n, v.data(), what);
        break;
    }
    case columns::Source::wall_s: {
        std::vector<double> v;
        for (const auto& r : records) v.push_back(r.wall_s);
        h5::write_rows(dataset.id(), spec.type, 0, n, v.data(), what);
        break;
    }
    case columns::Source::param:
        if (spec.type == h5::Type::str) {
            h5::write_string_rows(dataset.id(), 0, columns::param_strings(spec, plan, ids), what);
        } else if (spec.type == h5::Type::b8) {
            const auto v = columns::param_flags(spec, plan, ids);
            h5::write_rows(dataset.id(), spec.type, 0, n, v.data(), what);
        } else if (spec.type == h5::Type::i64) {
            const auto v = columns::param_integers(spec, plan, ids);
            h5::write_rows(dataset.id(), spec.type, 0, n, v.data(), what);
        } else {
            const auto v = columns::param_numbers(spec, plan, ids);
            h5::write_rows(dataset.id(), spec.type, 0, n, v.data(), what);
        }
        break;
    case columns::Source::case_index: {
        const auto v = columns::case_indices(spec, plan, ids);
        h5::write_rows(dataset.id(), spec.type, 0, n, v.data(), what);
        break;
    }
    case columns::Source::case_label: h5::write_string_rows(dataset.id(), 0, columns::param_strings(spec, plan, ids), what); break;
    case columns::Source::output:
        if (spec.type == h5::Type::i64) {
            const auto v = columns::integers_of(*outputs);
            h5::write_rows(dataset.id(), spec.type, 0, n, v.data(), what);
        } else {
            h5::write_rows(dataset.id(), spec.type, 0, n, outputs->data(), what);
        }
        break;
    }
}

// Every run of the selection, in run_id order: the ones not in `records` as not run rows.
std::vector<RunRecord> with_not_run_rows(std::vector<RunRecord> records, const Selection& selection, const RunPlan& plan) {
    std::vector<RunRecord> all;
    all.reserve(selection.rows());
    std::size_t next = 0;
    for (std::uint64_t row = 0; row < selection.rows(); ++row) {
        const std::uint64_t id = selection.run_id(row);
        if (next < records.size() && records[next].run_id == id) {
            all.push_back(std::move(records[next++]));
            continue;
        }
        RunRecord missing;
        missing.run_id = id;
        missing.point_hash = plan.point_hash(id);
        missing.status = RunStatus::not_run;
        missing.wall_s = std::numeric_limits<double>::quiet_NaN();
        all.push_back(std::move(missing));
    }
    return all;
}

// /series/<name>/values and offsets: each run's samples end to end, in row order.
void write_series(const h5::File& file, const Model& model, const std::vector<RunRecord>& records) {
    h5::Handle group = h5::create_group(file.id(), "series", file.path());
    for (std::uint32_t s = 0; s < model.series().size(); ++s) {
        const auto& decl = model.series()[s];
        h5::Handle one = h5::create_group(group.id(), decl.name, file.path());
        h5::write_attr(one.id(), "units", decl.unit);
        h5::write_attr(one.id(), "description", decl.description);
        std::vector<double> data;
        std::vector<std::uint64_t> offsets{0};
        for (const auto& r : records) {
            for (const auto& sv : r.result.series) {
                if (sv.series == s) data.insert(data.end(), sv.values.begin(), sv.values.end());
            }
            offsets.push_back(data.size());
        }
        h5::Handle v = h5::create_column(one.id(), "values", h5::Type::f64, data.size(), 65536, file.path());
        h5::write_attr(v.id(), "units", decl.unit);
        h5::write_rows(v.id(), h5::Type::f64, 0, data.size(), data.data(), file.path() + ": series values");
        h5::Handle o = h5::create_column(one.id(), "offsets", h5::Type::u64, offsets.size(), 65536, file.path());
        h5::write_rows(o.id(), h5::Type::u64, 0, offsets.size(), offsets.data(), file.path() + ": series offsets");
    }
}

}  // namespace

void write_part(const fs::path& path, const StudyContext& context, std::vector<RunRecord> records, const json& provenance,
                bool fill_selection) {
    const Study& study = context.study;
    const Model& model = context.model;
    const RunPlan& plan = context.plan;
    const Selection& selection = context.selection;
    std::sort(records.begin(), records.end(), [](const RunRecord& a, const RunRecord& b) { return a.run_id < b.run_id; });
    if (fill_selection) records = with_not_run_rows(std::move(records), selection, plan);
    std::vector<std::uint64_t> ids;
    ids.reserve(records.size());
    for (const auto& r : records) ids.push_back(r.run_id);
    const auto n = records.size();

    // Output columns: every declared scalar plus each indexed one any run produced.
    std::vector<columns::Spec> specs = columns::fixed(model, plan);
    SlotTable slot;
    for (const auto& s : specs) {
        if (s.source == columns::Source::output && slot.find(s.output, s.index) == SlotTable::none) slot.add(s.output, s.index);
    }
    for (const auto& r : records) {
        for (const auto& s : r.result.scalars) {
            if (slot.find(s.output, s.index) == SlotTable::none) {
                specs.push_back(columns::output(model, s.output, s.index));
                slot.add(s.output, s.index);
            }
        }
    }
    std::vector<std::vector<double>> values(slot.size(), std::vector<double>(n, std::numeric_limits<double>::quiet_NaN()));
    std::vector<layout::Failure> failures;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& r = records[i];
        for (const auto& s : r.result.scalars) values[slot.find(s.output, s.index)][i] = s.value;
        if (r.status == RunStatus::failed) failures.emplace_back(r.run_id, std::string(to_string(r.result.outcome)), r.result.message);
        if (r.status == RunStatus::flagged) failures.emplace_back(r.run_id, r.result.flag_code, r.result.message);
    }

    std::uint64_t cells_bytes = static_cast<std::uint64_t>(n) * specs.size() * sizeof(double);
    for (const auto& r : records)
        for (const auto& s : r.result.series) cells_bytes += s.values.size() * sizeof(double);
    layout::AtomicFile atomic(path);
    {
        h5::File file = h5::File::create(atomic.temp().string(), cells_bytes < h5::in_memory_limit_bytes ? h5::Build::in_memory
                                                                                                       : h5::Build::on_disk);
        h5::Handle runs = layout::write_header(file, study, model, plan, selection, n, fill_selection, provenance);
        for (const auto& spec : specs) {
            const std::vector<double>* out = spec.source == columns::Source::output ? &values[slot.find(spec.output, spec.index)] : nullptr;
            write_column(runs.id(), spec, records, ids, plan, out, file.path(), fill_selection);
        }
        layout::write_failures(file, std::move(failures));
        if (study.want_series && !model.series().empty()) write_series(file, model, records);
        runs.close();
        if (fill_selection) layout::write_tables(file, model, plan, selection);
        if (fill_selection) run_inputs::write(file, study, model, plan, selection, 1);
        file.close();
    }
    atomic.commit();
}

}  // namespace sweep
