// sweep export: /runs as CSV, read and written `block_rows` rows at a time in run_id order.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <ostream>

#include "h5.hpp"
#include "row_filter.hpp"
#include "sweep/export.hpp"
#include "sweep/input.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

// 16384 rows of 100 columns of doubles is 13 MB: the export's memory, whatever the runs.
constexpr std::uint64_t block_rows = 16384;

std::string csv_escape(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

// One /runs column, read a block at a time in the form its type calls for.
class ColumnReader {
public:
    enum class Kind { real, signed_int, unsigned_int, boolean, text };

    ColumnReader(hid_t runs, const std::string& name, const std::string& file)
        : name_(name), what_(file + ": /runs/" + name), dataset_(H5Dopen2(runs, name.c_str(), H5P_DEFAULT), H5Dclose, "opening " + what_) {
        h5::Handle type(H5Dget_type(dataset_.id()), H5Tclose, what_ + ": type");
        switch (H5Tget_class(type.id())) {
        case H5T_STRING: kind_ = Kind::text; break;
        case H5T_ENUM:
            kind_ = Kind::boolean;
            memory_type_ = h5::Handle(H5Tget_native_type(type.id(), H5T_DIR_DEFAULT), H5Tclose, what_);
            break;
        case H5T_INTEGER:
            kind_ = H5Tget_sign(type.id()) == H5T_SGN_NONE ? Kind::unsigned_int : Kind::signed_int;
            has_missing_ = kind_ == Kind::signed_int && h5::read_attr_number(dataset_.id(), h5::missing_attr).has_value();
            break;
        default: kind_ = Kind::real;
        }
    }

    Kind kind() const { return kind_; }
    std::uint64_t length() const { return h5::length(dataset_.id()); }

    void read(std::uint64_t first, std::uint64_t count) {
        switch (kind_) {
        case Kind::text: texts_ = h5::read_string_rows(dataset_.id(), first, count, what_); break;
        case Kind::boolean: {
            flags_.resize(count);
            read_raw(memory_type_.id(), first, count, flags_.data());
            break;
        }
        case Kind::unsigned_int:
            uints_.resize(count);
            h5::read_rows(dataset_.id(), h5::Type::u64, first, count, uints_.data(), what_);
            break;
        case Kind::signed_int:
            ints_.resize(count);
            h5::read_rows(dataset_.id(), h5::Type::i64, first, count, ints_.data(), what_);
            break;
        case Kind::real:
            reals_.resize(count);
            h5::read_rows(dataset_.id(), h5::Type::f64, first, count, reals_.data(), what_);
            break;
        }
    }

    void append_cell(std::size_t row, std::string& out) const {
        char buffer[32];
        switch (kind_) {
        case Kind::text: out += csv_escape(texts_[row]); return;
        case Kind::boolean: out += flags_[row] ? "true" : "false"; return;
        case Kind::unsigned_int: out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, uints_[row]).ptr); return;
        case Kind::signed_int:  // an integer output without a value: an empty cell
            if (!missing(ints_[row])) out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, ints_[row]).ptr);
            return;
        case Kind::real: out += shortest_text(reals_[row]); return;
        }
    }

    // The block as the filter reads it: numbers (booleans 0/1) or text.
    void fill(rows::Block& block, std::size_t k) const {
        if (kind_ == Kind::text) {
            block.texts[k] = texts_;
            return;
        }
        auto& v = block.numbers[k];
        switch (kind_) {
        case Kind::boolean: v.assign(flags_.begin(), flags_.end()); break;
        case Kind::unsigned_int: v.assign(uints_.begin(), uints_.end()); break;
        case Kind::signed_int:
            v.resize(ints_.size());
            for (std::size_t i = 0; i < ints_.size(); ++i) v[i] = missing(ints_[i]) ? std::nan("") : static_cast<double>(ints_[i]);
            break;
        default: v = reals_;
        }
    }

private:
    bool missing(std::int64_t v) const { return has_missing_ && v == h5::missing_integer; }

    void read_raw(hid_t memory_type, std::uint64_t first, std::uint64_t count, void* out) {
        if (count == 0) return;
        h5::Handle file_space(H5Dget_space(dataset_.id()), H5Sclose, what_ + ": space");
        const hsize_t start[1] = {first}, n[1] = {count};
        h5::check(H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start, nullptr, n, nullptr), what_ + ": selecting rows");
        h5::Handle memory(H5Screate_simple(1, n, nullptr), H5Sclose, "memory space");
        h5::check(H5Dread(dataset_.id(), memory_type, memory.id(), file_space.id(), H5P_DEFAULT, out), "reading " + what_);
    }

    std::string name_, what_;
    h5::Handle dataset_;
    h5::Handle memory_type_;
    Kind kind_ = Kind::real;
    bool has_missing_ = false;  // an integer output: missing_value cells have no value
    std::vector<double> reals_;
    std::vector<std::int64_t> ints_;
    std::vector<std::uint64_t> uints_;
    std::vector<std::int8_t> flags_;
    std::vector<std::string> texts_;
};

std::vector<std::string> chosen_columns(const ResultsSummary& summary, const ExportOptions& options, const Model* model) {
    if (options.columns.empty()) return study_column_order(summary, model);
    std::vector<std::string> names;
    for (const auto& c : summary.columns) names.push_back(c.name);
    for (const auto& name : options.columns) {
        if (std::find(names.begin(), names.end(), name) != names.end()) continue;
        const auto guess = did_you_mean(name, names);
        throw InputError("--columns", "no column \"" + name + "\" in " + summary.path +
                                          (guess ? " (did you mean \"" + *guess + "\"?)" : std::string(" (sweep info lists the columns)")));
    }
    return options.columns;
}

}  // namespace

std::string shortest_text(double value) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

ExportReport export_csv(const fs::path& path, std::ostream& out, const ExportOptions& options, const Registry* registry) {
    const ResultsSummary summary = read_summary(path);
    const auto model = registry ? registry->find(summary.model) : nullptr;
    std::vector<std::string> names;
    std::vector<bool> is_text;
    for (const auto& c : summary.columns) {
        names.push_back(c.name);
        is_text.push_back(c.is_string);
    }
    const std::vector<std::string> chosen = chosen_columns(summary, options, model.get());
    std::string where = options.where;
    if (options.skip_not_run) where = where.empty() ? "status != not_run" : "status != not_run and (" + where + ")";
    std::optional<rows::Filter> filter;
    if (!where.empty()) filter.emplace(where, names, is_text);

    h5::File file = h5::File::open_read(path.string());
    h5::Handle runs = h5::open_group(file.id(), "runs", path.string());
    std::vector<ColumnReader> readers, tested;
    for (const auto& name : chosen) readers.emplace_back(runs.id(), name, path.string());
    if (filter)
        for (const auto& name : filter->columns()) tested.emplace_back(runs.id(), name, path.string());

    ExportReport report;
    report.rows = summary.rows;
    std::string text;
    for (std::size_t c = 0; c < chosen.size(); ++c) text += (c ? "," : "") + csv_escape(chosen[c]);
    text += '\n';
    out << text;
    rows::Block block;
    block.numbers.resize(tested.size());
    block.texts.resize(tested.size());
    for (std::uint64_t first = 0; first < summary.rows; first += block_rows) {
        const std::uint64_t count = std::min(block_rows, summary.rows - first);
        for (auto& r : readers) r.read(first, count);
        for (std::size_t k = 0; k < tested.size(); ++k) {
            tested[k].read(first, count);
            tested[k].fill(block, k);
        }
        text.clear();
        for (std::size_t row = 0; row < count; ++row) {
            if (filter && !filter->keep(block, row)) continue;
            for (std::size_t c = 0; c < readers.size(); ++c) {
                if (c) text += ',';
                readers[c].append_cell(row, text);
            }
            text += '\n';
            ++report.written;
        }
        out << text;
        if (!out) throw OutputError("writing the CSV failed (is the disk full?)");
    }
    return report;
}

}  // namespace sweep
