#include "runs_reader.hpp"

#include "sweep/error.hpp"

namespace sweep {
namespace fs = std::filesystem;

RunsReader::RunsReader(const fs::path& path) : path_(path) {
    const std::string file = path.string();
    file_ = h5::File::open_read(file);
    if (h5::read_attr_string(file_.id(), "format") != "sweep-results") {
        throw OutputError(file + ": not a sweep results file (no format = \"sweep-results\" attribute on /)");
    }
    if (!h5::exists(file_.id(), "runs") || !h5::exists(file_.id(), "study/json"))
        throw OutputError(file + ": /runs or /study/json is missing");
    runs_ = h5::open_group(file_.id(), "runs", file);
    {
        h5::Handle study = h5::open_group(file_.id(), "study", file);
        h5::Handle text(H5Dopen2(study.id(), "json", H5P_DEFAULT), H5Dclose, file + ": /study/json");
        const auto strings = h5::read_strings(text.id(), file + ": /study/json");
        try {
            study_ = nlohmann::json::parse(strings.empty() ? "{}" : strings.front());
        } catch (const nlohmann::json::exception& e) {
            throw OutputError(file + ": /study/json is not JSON, the file is damaged (" + e.what() + ")");
        }
        run_count_ = static_cast<std::uint64_t>(h5::read_attr_number(study.id(), "run_count").value_or(0));
    }
    shard_count_ = static_cast<std::uint64_t>(h5::read_attr_number(runs_.id(), "shard_count").value_or(1));
    for (const auto& name : h5::member_names(runs_.id(), file)) {
        const hid_t d = dataset(name);
        columns_[name] = {h5::read_attr_string(d, "role"), h5::read_attr_string(d, "units"), h5::is_string(d)};
    }
    if (!columns_.count("status")) throw OutputError(file + ": /runs/status is missing");
    rows_ = h5::length(dataset("status"));
}

hid_t RunsReader::dataset(const std::string& column) const {
    auto it = open_.find(column);
    if (it == open_.end()) {
        h5::Handle d(H5Dopen2(runs_.id(), column.c_str(), H5P_DEFAULT), H5Dclose, path_.string() + ": opening /runs/" + column);
        it = open_.emplace(column, std::move(d)).first;
    }
    return it->second.id();
}

void RunsReader::require_numeric(const std::string& name, const std::string& option, const std::string& role) const {
    const auto it = columns_.find(name);
    if (it != columns_.end() && !it->second.is_string && (role.empty() || it->second.role == role)) return;
    std::string known;
    for (const auto& [column, info] : columns_) {
        if (!info.is_string && (role.empty() || info.role == role)) known += (known.empty() ? "" : ", ") + column;
    }
    const std::string what = role.empty() ? "numeric column" : "numeric " + role + " column";
    const std::string is = it == columns_.end()   ? "no such column"
                           : it->second.is_string ? "a text column"
                                                  : "a " + it->second.role + " column";
    throw FileInputError(path_.string(), "", option + " \"" + name + "\": " + is + " (expected a " + what + ": " + known + ")");
}

void RunsReader::status(std::uint64_t first, std::uint64_t count, std::vector<std::int8_t>& out) const {
    out.resize(count);
    h5::read_rows(dataset("status"), h5::Type::i8, first, count, out.data(), path_.string() + ": /runs/status");
}

void RunsReader::numbers(const std::string& column, std::uint64_t first, std::uint64_t count, std::vector<double>& out) const {
    out.resize(count);
    h5::read_rows(dataset(column), h5::Type::f64, first, count, out.data(), path_.string() + ": /runs/" + column);
}

std::vector<std::string> RunsReader::strings(const std::string& column, std::uint64_t first, std::uint64_t count) const {
    return h5::read_string_rows(dataset(column), first, count, path_.string() + ": /runs/" + column);
}

}  // namespace sweep
