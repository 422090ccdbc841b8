// A results file's /runs columns read a range of rows at a time, for the commands that stream
// over files of any size (analyze, summarize): memory is the rows asked for, never the file.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "h5.hpp"

namespace sweep {

class RunsReader {
public:
    explicit RunsReader(const std::filesystem::path& path);  // throws OutputError naming the file

    const std::filesystem::path& path() const noexcept { return path_; }
    const nlohmann::json& study() const noexcept { return study_; }
    std::uint64_t run_count() const noexcept { return run_count_; }  // of the study
    std::uint64_t rows() const noexcept { return rows_; }            // in this file
    std::uint64_t shard_count() const noexcept { return shard_count_; }

    struct Column {
        std::string role, units;
        bool is_string = false;
    };
    const std::map<std::string, Column>& columns() const noexcept { return columns_; }
    // Throws InputError (`option` names the command-line option) for a column the file lacks or
    // that is not numeric, listing the numeric columns of `role` ("" for any).
    void require_numeric(const std::string& name, const std::string& option, const std::string& role) const;

    void status(std::uint64_t first, std::uint64_t count, std::vector<std::int8_t>& out) const;
    void numbers(const std::string& column, std::uint64_t first, std::uint64_t count, std::vector<double>& out) const;
    std::vector<std::string> strings(const std::string& column, std::uint64_t first, std::uint64_t count) const;

private:
    std::filesystem::path path_;
    h5::File file_;
    h5::Handle runs_;
    nlohmann::json study_;
    std::uint64_t run_count_ = 0, rows_ = 0, shard_count_ = 1;
    std::map<std::string, Column> columns_;
    mutable std::map<std::string, h5::Handle> open_;  // datasets opened so far

    hid_t dataset(const std::string& column) const;
};

}  // namespace sweep
