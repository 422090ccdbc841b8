#include "layout.hpp"

#include <algorithm>
#include <limits>
#include <fcntl.h>
#include <unistd.h>

#include <hdf5_hl.h>

#include "columns.hpp"
#include "file_anchor.hpp"
#include "sweep/output_path.hpp"
#include "sweep/validate.hpp"

namespace sweep::layout {
namespace fs = std::filesystem;

void write_attrs(hid_t object, const nlohmann::json& attrs) {
    for (const auto& [key, value] : attrs.items()) {
        if (value.is_string()) h5::write_attr(object, key, value.get<std::string>());
        else if (value.is_number_integer() || value.is_boolean()) h5::write_attr(object, key, value.get<std::int64_t>());
        else if (value.is_number()) h5::write_attr(object, key, value.get<double>());
        else h5::write_attr(object, key, canonical_dump(value));
    }
}

nlohmann::json read_attrs(hid_t object) {
    // Names by one iteration: H5Aget_name_by_idx rebuilds the index of a dense attribute table at
    // every call, which made a provenance group of 20 attributes cost 40 such builds.
    std::vector<std::string> names;
    hsize_t position = 0;
    H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &position,
                [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
                    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
                    return 0;
                },
                &names);
    nlohmann::json out = nlohmann::json::object();
    for (const auto& name : names) {
        if (auto number = h5::read_attr_number(object, name)) {
            const double v = *number;
            if (v == static_cast<double>(static_cast<std::int64_t>(v))) out[name] = static_cast<std::int64_t>(v);
            else out[name] = v;
        } else {
            out[name] = h5::read_attr_string(object, name);
        }
    }
    return out;
}

h5::Handle write_header(const h5::File& file, const Study& study, const Model& model, const RunPlan& plan,
                        const Selection& selection, std::uint64_t rows, bool complete, const nlohmann::json& provenance) {
    const hid_t root = file.id();
    h5::write_attr(root, "format", std::string("sweep-results"));
    h5::write_attr(root, "format_version", std::int64_t{1});
    {
        h5::Handle group = h5::create_group(root, "study", file.path());
        h5::write_string_dataset(group.id(), "json", study.document.dump(2), file.path());
        h5::write_string_dataset(group.id(), "source", study.source_text, file.path());
        h5::write_attr(group.id(), "sha256", study.sha256);
        if (!study.run_sha256.empty()) h5::write_attr(group.id(), "run_sha256", study.run_sha256);
        h5::write_attr(group.id(), "name", study.name);
        h5::write_attr(group.id(), "model", std::string(model.name()));
        h5::write_attr(group.id(), "model_version", std::string(model.version()));
        h5::write_attr(group.id(), "run_count", static_cast<std::int64_t>(plan.run_count()));
        h5::write_attr(group.id(), "file", study.file.string());
        // what relative input-file names were taken from (file_anchor.hpp): a merge anchors them alike
        h5::write_attr(group.id(), "folder", file_anchor::folder_of(study.file).string());
    }
    {
        h5::Handle group = h5::create_group(root, "provenance", file.path());
        write_attrs(group.id(), provenance);
        // the files the runs read (path, size, sha256), as JSON text
        if (!study.run_sha256.empty()) h5::write_attr(group.id(), "input_files", canonical_dump(study.input_files));
    }
    h5::Handle runs = h5::create_group(root, "runs", file.path());
    h5::write_attr(runs.id(), "rows", static_cast<std::int64_t>(rows));
    h5::write_attr(runs.id(), "shard_index", static_cast<std::int64_t>(selection.shard_index));
    h5::write_attr(runs.id(), "shard_count", static_cast<std::int64_t>(selection.shard_count));
    // complete = 1: every run of the selection has a row; 0: a journal batch holding some of them
    h5::write_attr(runs.id(), "complete", static_cast<std::int64_t>(complete ? 1 : 0));
    return runs;
}

void write_failures(const h5::File& file, std::vector<Failure> failures) {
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
    h5::write_rows(ids.id(), h5::Type::i64, 0, n, id_data.data(), file.path() + ": /failures/run_id");
    h5::write_string_rows(outcomes.id(), 0, outcome_data, file.path() + ": /failures/outcome");
    h5::write_string_rows(messages.id(), 0, message_data, file.path() + ": /failures/message");
}

namespace {

constexpr std::uint64_t table_block_rows = 65536;

// The table's C order is the run order, so a run of `count` indices along dimension `d`, with the
// dimensions before it fixed and those after it whole, is `count * stride[d]` consecutive rows.
// The tables are written in such slabs of at most about table_block_rows rows: memory stays flat.
struct Slab {
    std::uint64_t first_row, rows;
    std::vector<hsize_t> start, count;
};

std::vector<Slab> slabs(const std::vector<hsize_t>& dims) {
    const std::size_t n = dims.size();
    std::vector<std::uint64_t> stride(n, 1);
    for (std::size_t d = n - 1; d-- > 0;) stride[d] = stride[d + 1] * dims[d + 1];
    std::size_t cut = 0;  // the first dimension whose stride fits a block
    while (cut + 1 < n && stride[cut] > table_block_rows) ++cut;
    const std::uint64_t per_index = stride[cut];
    const std::uint64_t step = std::max<std::uint64_t>(1, table_block_rows / per_index);
    const std::uint64_t total = stride[0] * dims[0];
    std::vector<Slab> out;
    for (std::uint64_t row = 0; row < total;) {
        Slab slab{row, 0, std::vector<hsize_t>(n, 0), std::vector<hsize_t>(dims)};
        for (std::size_t d = 0; d < cut; ++d) {
            slab.start[d] = row / stride[d] % dims[d];
            slab.count[d] = 1;
        }
        slab.start[cut] = row / per_index % dims[cut];
        slab.count[cut] = std::min<std::uint64_t>(step, dims[cut] - slab.start[cut]);
        slab.rows = slab.count[cut] * per_index;
        row += slab.rows;
        out.push_back(std::move(slab));
    }
    return out;
}

// Chunks of whole trailing dimensions (about 16384 values), shuffled and deflated like /runs; NaN
// (an integer output: h5::missing_integer) where no run wrote, as the description says.
h5::Handle table_creation(const std::vector<hsize_t>& dims, bool integer) {
    const std::size_t n = dims.size();
    std::vector<hsize_t> chunk(dims);
    std::uint64_t elements = 1;
    for (std::size_t d = n; d-- > 0;) {
        chunk[d] = std::max<hsize_t>(1, std::min<hsize_t>(dims[d], 16384 / elements));
        elements *= chunk[d];
    }
    h5::Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "table creation list");
    h5::check(H5Pset_chunk(dcpl.id(), static_cast<int>(n), chunk.data()), "table chunks");
    h5::check(H5Pset_shuffle(dcpl.id()), "table shuffle filter");
    h5::check(H5Pset_deflate(dcpl.id(), h5::deflate_level), "table deflate filter");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::int64_t missing = h5::missing_integer;
    h5::check(integer ? H5Pset_fill_value(dcpl.id(), H5T_NATIVE_INT64, &missing) : H5Pset_fill_value(dcpl.id(), H5T_NATIVE_DOUBLE, &nan),
              "table fill value");
    return dcpl;
}

struct Grid {
    const std::vector<hsize_t>& dims;
    const std::vector<Slab>& pieces;
    const std::vector<h5::Handle>& scales;
    std::string where;
};

// One output's /runs column as an N-D dataset, a slab at a time: an int64 column (an integer
// output) as int64 with its missing_value, any other as double.
void write_grid(hid_t group, hid_t runs, const OutputDecl& decl, const std::string& grid_name, const Grid& grid) {
    const std::string& where = grid.where;
    h5::Handle column(H5Dopen2(runs, decl.name.c_str(), H5P_DEFAULT), H5Dclose, where + ": opening /runs/" + decl.name);
    const bool integer = columns::type_of(column.id()) == h5::Type::i64;
    const auto type = integer ? h5::Type::i64 : h5::Type::f64;
    const auto& dims = grid.dims;
    h5::Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose, "table space");
    const h5::Handle dcpl = table_creation(dims, integer);
    h5::Handle dataset(H5Dcreate2(group, grid_name.c_str(), h5::native(type), space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT), H5Dclose,
                       where + ": creating " + grid_name);
    std::vector<std::uint64_t> data;  // 8-byte cells of either type
    for (const auto& slab : grid.pieces) {
        data.resize(slab.rows);
        h5::read_rows(column.id(), type, slab.first_row, slab.rows, data.data(), where + ": reading /runs/" + decl.name);
        h5::check(H5Sselect_hyperslab(space.id(), H5S_SELECT_SET, slab.start.data(), nullptr, slab.count.data(), nullptr),
                  where + ": selecting a slab of " + grid_name);
        const hsize_t n[1] = {slab.rows};
        h5::Handle memory(H5Screate_simple(1, n, nullptr), H5Sclose, "memory space");
        h5::check(H5Dwrite(dataset.id(), h5::native(type), memory.id(), space.id(), H5P_DEFAULT, data.data()), where + ": writing");
    }
    h5::write_attr(dataset.id(), "units", decl.unit);
    h5::write_attr(dataset.id(), "description", decl.description + (integer ? " (failed runs: missing_value)" : " (failed runs: NaN)"));
    if (integer) h5::write_attr(dataset.id(), h5::missing_attr, h5::missing_integer);
    for (unsigned d = 0; d < grid.scales.size(); ++d) {
        h5::check(H5DSattach_scale(dataset.id(), grid.scales[d].id(), d), where + ": attaching a dimension scale");
    }
}

}  // namespace

void write_tables(const h5::File& file, const Model& model, const RunPlan& plan, const Selection& selection) {
    if (!selection.whole() || plan.axes().empty()) return;
    for (const auto& axis : plan.axes()) if (!axis.numeric_single_param()) return;
    // Every scalar output, under its grid name where the model gives one (else its column name).
    std::vector<std::pair<const OutputDecl*, std::string>> gridded;
    for (const auto& decl : model.outputs()) {
        if (decl.indexed) continue;
        const std::string name = decl.grid_name.empty() ? decl.name : decl.grid_name;
        const bool taken =
            std::any_of(gridded.begin(), gridded.end(), [&](const auto& g) { return g.second == name; }) ||
            std::any_of(plan.axes().begin(), plan.axes().end(), [&](const Axis& a) { return a.params.front().path.text() == name; });
        if (!taken) gridded.emplace_back(&decl, name);
    }
    if (gridded.empty() || plan.run_count() > 100'000'000) return;
    const std::string where = file.path() + ": /tables";

    h5::Handle tables = h5::create_group(file.id(), "tables", file.path());
    h5::Handle group = h5::create_group(tables.id(), std::string(model.name()), file.path());
    std::vector<hsize_t> dims;
    std::vector<h5::Handle> scales;
    for (const auto& axis : plan.axes()) {
        const auto& param = axis.params.front();
        dims.push_back(param.values.size());
        h5::Handle scale = h5::create_column(group.id(), param.path.text(), h5::Type::f64, param.values.size(),
                                             std::min<std::uint64_t>(param.values.size(), 4096), file.path());
        std::vector<double> values;
        for (std::uint64_t first = 0; first < param.values.size(); first += table_block_rows) {
            const auto count = std::min<std::uint64_t>(table_block_rows, param.values.size() - first);
            values.resize(count);
            for (std::uint64_t k = 0; k < count; ++k) values[k] = param.values[first + k].get<double>();
            h5::write_rows(scale.id(), h5::Type::f64, first, count, values.data(), where);
        }
        const auto* decl = find_declaration(model, param.path);
        h5::write_attr(scale.id(), "units", decl ? decl->unit : std::string());
        h5::check(H5DSset_scale(scale.id(), param.path.text().c_str()), where + ": dimension scale " + param.path.text());
        scales.push_back(std::move(scale));
    }
    const auto pieces = slabs(dims);
    h5::Handle runs = h5::open_group(file.id(), "runs", file.path());
    const Grid grid{dims, pieces, scales, where};
    for (const auto& [decl, grid_name] : gridded) write_grid(group.id(), runs.id(), *decl, grid_name, grid);
}

AtomicFile::AtomicFile(fs::path path) : path_(std::move(path)), temp_(temporary_path(path_)) {}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        std::error_code ec;
        fs::remove(temp_, ec);
    }
}

void fsync_path(const fs::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

void AtomicFile::commit() {
    fsync_path(temp_);
    std::error_code ec;
    fs::rename(temp_, path_, ec);
    if (ec) throw OutputError(path_.string() + ": cannot move the finished file into place: " + ec.message());
    fsync_path(path_.has_parent_path() ? path_.parent_path() : fs::path("."));
    committed_ = true;
    h5::trust_written_file(path_.string());  // written whole by this process: reading it back needs no damage check
}

}  // namespace sweep::layout
