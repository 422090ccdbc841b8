// Pieces of the results-file layout (README, "Results files") shared by the part writer and the assembler.
#pragma once

#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "h5.hpp"
#include "sweep/axes.hpp"
#include "sweep/model.hpp"
#include "sweep/results.hpp"
#include "sweep/study.hpp"

namespace sweep::layout {

using Failure = std::tuple<std::uint64_t, std::string, std::string>;  // run_id, outcome, message

// "/" attributes, /study, /provenance (attributes from `provenance`), and /runs with its attributes.
h5::Handle write_header(const h5::File& file, const Study& study, const Model& model, const RunPlan& plan,
                        const Selection& selection, std::uint64_t rows, bool complete, const nlohmann::json& provenance);
void write_attrs(hid_t object, const nlohmann::json& attrs);
// Every attribute of an object: numbers (integral ones as integers) and strings.
nlohmann::json read_attrs(hid_t object);
void write_failures(const h5::File& file, std::vector<Failure> failures);
// N-D views of gridded outputs when the file is a whole study over a pure numeric grid.
void write_tables(const h5::File& file, const Model& model, const RunPlan& plan, const Selection& selection);

// Writes to a temporary name beside `path`; commit() fsyncs and renames it into place.
class AtomicFile {
public:
    explicit AtomicFile(std::filesystem::path path);
    ~AtomicFile();  // removes the temporary file unless committed
    const std::filesystem::path& temp() const noexcept { return temp_; }
    void commit();

private:
    std::filesystem::path path_, temp_;
    bool committed_ = false;
};

void fsync_path(const std::filesystem::path& path);  // a file or a folder

}  // namespace sweep::layout
