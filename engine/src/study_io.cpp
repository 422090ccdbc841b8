#include "sweep/study_io.hpp"

#include "h5.hpp"
#include "sweep/error.hpp"

namespace sweep {

StoredStudy read_stored_study(const std::filesystem::path& results_file) {
    const std::string p = results_file.string();
    h5::File file = h5::File::open_read(p);
    if (h5::read_attr_string(file.id(), "format") != "sweep-results") {
        throw OutputError(p + ": not a sweep results file (no format = \"sweep-results\" attribute on /)");
    }
    h5::Handle group = h5::open_group(file.id(), "study", p);
    auto text = [&](const char* name) {
        h5::Handle d(H5Dopen2(group.id(), name, H5P_DEFAULT), H5Dclose, p + ": /study/" + name);
        const auto strings = h5::read_strings(d.id(), p + ": /study/" + name);
        return strings.empty() ? std::string() : strings.front();
    };
    StoredStudy s;
    s.file = h5::read_attr_string(group.id(), "file");
    s.folder = h5::read_attr_string(group.id(), "folder");
    s.json = text("json");
    s.source = text("source");
    s.sha256 = h5::read_attr_string(group.id(), "sha256");
    s.run_sha256 = h5::read_attr_string(group.id(), "run_sha256");
    if (!s.run_sha256.empty() && h5::exists(file.id(), "provenance")) {
        h5::Handle provenance = h5::open_group(file.id(), "provenance", p);
        s.input_files = h5::read_attr_string(provenance.id(), "input_files");
    }
    return s;
}

Study study_from_results(const std::filesystem::path& results_file) {
    const std::string p = results_file.string();
    const StoredStudy stored = read_stored_study(results_file);
    // Where the runs took relative input-file names from (file_anchor.hpp): the study file's folder
    // then, whatever the working directory now. A file of an older sweep has no "folder": its runs
    // took them from the working directory, as they are taken again.
    std::filesystem::path study_file = stored.file.empty() ? results_file : std::filesystem::path(stored.file);
    if (!stored.folder.empty())
        study_file = std::filesystem::path(stored.folder) / study_file.filename();
    else if (!stored.file.empty())
        study_file = std::filesystem::current_path() / study_file.filename();
    // (a study that ran with --force may have axes past its own limit)
    Study study = parse_study(stored.json, study_file, {.over_run_limit = true});
    study.source_text = stored.source;
    if (stored.sha256 != study.sha256) throw OutputError(p + ": /study/json does not match its sha256 attribute (damaged file?)");
    // the run identity as recorded: the input files it names need not be at hand any more
    study.run_sha256 = stored.run_sha256;
    if (stored.input_files) {
        study.input_files = nlohmann::json::parse(*stored.input_files, nullptr, false);
        if (!study.input_files.is_array()) throw OutputError(p + ": /provenance input_files is not a JSON array (damaged file?)");
    }
    return study;
}

}  // namespace sweep
