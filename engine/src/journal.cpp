#include "sweep/journal.hpp"

#include <algorithm>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/file.h>
#include <unistd.h>

#include "h5.hpp"
#include "layout.hpp"
#include "sweep/error.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

constexpr const char* manifest_name = "journal.json";

void write_json_atomically(const fs::path& path, const json& value) {
    layout::AtomicFile atomic(path);
    {
        std::ofstream out(atomic.temp());
        out << value.dump(2) << '\n';
        if (!out) throw OutputError(path.string() + ": cannot write");
    }
    atomic.commit();
}

json read_json(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw OutputError(path.string() + ": cannot read");
    std::ostringstream text;
    text << in.rdbuf();
    try {
        return json::parse(text.str());
    } catch (const json::exception& e) {
        throw OutputError(path.string() + ": damaged journal manifest (" + e.what() + ")");
    }
}

// A short account of how two studies differ, from their JSON patch.
std::string differences(const json& before, const json& after) {
    const json patch = json::diff(before, after);
    std::string out;
    std::size_t shown = 0;
    for (const auto& op : patch) {
        if (shown++ == 8) {
            out += ", ...";
            break;
        }
        out += (out.empty() ? "" : ", ") + op["op"].get<std::string>() + " " + op["path"].get<std::string>();
    }
    return out;
}

std::vector<fs::path> list(const fs::path& folder, const std::string& prefix, const std::string& suffix) {
    std::vector<fs::path> out;
    if (!fs::is_directory(folder)) return out;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const auto name = entry.path().filename().string();
        if (name.rfind(prefix, 0) == 0 && name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
            out.push_back(entry.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

fs::path Journal::folder_for(const fs::path& out) {
    fs::path folder = out;
    folder += ".partial";
    return folder;
}

Journal::Journal(const fs::path& out, const Study& study, const Model& model, const RunPlan& plan, const Selection& selection,
                 Mode mode, bool force, const json& session_provenance)
    : folder_(folder_for(out)), study_(study), model_(model), plan_(plan), selection_(selection) {
    done_.assign(selection.rows(), false);
    const json manifest = {{"format", "sweep-journal"},
                           {"format_version", 1},
                           {"study_sha256", study.sha256},
                           {"model", std::string(model.name())},
                           {"model_version", std::string(model.version())},
                           {"run_count", plan.run_count()},
                           {"shard_index", selection.shard_index},
                           {"shard_count", selection.shard_count},
                           {"output", out.string()},
                           {"study", study.document}};
    const bool exists = fs::exists(folder_ / manifest_name);
    if (exists && mode == Mode::create && !force) {
        throw FileInputError(folder_.string(), "", "an interrupted run of this output left its journal here (pass --resume to continue it, or --force to start over)");
    }
    if (exists && mode == Mode::create) fs::remove_all(folder_);
    fs::create_directories(folder_);

    lock_fd_ = ::open((folder_ / "lock").c_str(), O_RDWR | O_CREAT, 0644);
    if (lock_fd_ < 0 || ::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
        if (lock_fd_ >= 0) ::close(lock_fd_);
        lock_fd_ = -1;
        throw FileInputError(folder_.string(), "", "another sweep process is working on this output right now");
    }

    if (exists && mode == Mode::resume) {
        const json old = read_json(folder_ / manifest_name);
        if (old.value("study_sha256", "") != study.sha256) {
            throw FileInputError(study.file.string(), "",
                                 "the study changed since the interrupted run (" + differences(old.value("study", json::object()), study.document) +
                                     "); cannot resume: rerun with --force to start over");
        }
        if (old.value("model_version", "") != model.version()) {
            throw FileInputError(folder_.string(), "", "the journal was written by model " + std::string(model.name()) + " " +
                                                            old.value("model_version", "?") + ", this is " + std::string(model.version()) +
                                                            "; cannot resume: rerun with --force to start over");
        }
        if (old.value("shard_index", 0ull) != selection.shard_index || old.value("shard_count", 1ull) != selection.shard_count) {
            throw FileInputError(folder_.string(), "", "the journal is of shard " + std::to_string(old.value("shard_index", 0ull)) + "/" +
                                                            std::to_string(old.value("shard_count", 1ull)) + ", not " +
                                                            std::to_string(selection.shard_index) + "/" + std::to_string(selection.shard_count));
        }
        for (const auto& stale : list(folder_, "", "")) {  // a batch interrupted while being written
            if (stale.filename().string().find(".tmp-") != std::string::npos) fs::remove(stale);
        }
        for (const auto& batch : batches()) {
            h5::File file = h5::File::open_read(batch.string());
            h5::Handle runs = h5::open_group(file.id(), "runs", batch.string());
            h5::Handle ids_ds(H5Dopen2(runs.id(), "run_id", H5P_DEFAULT), H5Dclose, batch.string() + ": /runs/run_id");
            h5::Handle hash_ds(H5Dopen2(runs.id(), "point_hash", H5P_DEFAULT), H5Dclose, batch.string() + ": /runs/point_hash");
            const auto ids = h5::read_int64(ids_ds.id(), batch.string());
            std::vector<std::uint64_t> hashes(ids.size());
            h5::read_rows(hash_ds.id(), h5::Type::u64, 0, ids.size(), hashes.data(), batch.string());
            for (std::size_t i = 0; i < ids.size(); ++i) {
                const auto id = static_cast<std::uint64_t>(ids[i]);
                if (id >= plan.run_count() || plan.point_hash(id) != hashes[i]) {
                    throw FileInputError(batch.string(), "", "run_id " + std::to_string(id) + " does not match this study's run (point hash): the journal belongs to another study");
                }
                const auto row = selection.row(id);
                if (!done_[row]) ++done_count_;
                done_[row] = true;
            }
        }
        for (const auto& s : list(folder_, "session-", ".json")) sessions_.push_back(read_json(s));
        session_ = sessions_.size();
    } else {
        write_json_atomically(folder_ / manifest_name, manifest);
    }
    char name[32];
    std::snprintf(name, sizeof name, "session-%03zu.json", session_);
    write_json_atomically(folder_ / name, session_provenance);
    sessions_.push_back(session_provenance);
}

Journal::~Journal() {
    if (lock_fd_ >= 0) ::close(lock_fd_);
}

void Journal::write_batch(std::vector<RunRecord> records) {
    if (records.empty()) return;
    char name[48];
    std::snprintf(name, sizeof name, "batch-%03zu-%06zu.h5", session_, next_batch_++);
    json provenance = {{"journal_session", static_cast<std::int64_t>(session_)}};
    write_part(folder_ / name, study_, model_, plan_, selection_, std::move(records), provenance, false);
}

std::vector<fs::path> Journal::batches() const { return list(folder_, "batch-", ".h5"); }

void Journal::remove() {
    // Rename first so the journal vanishes at once, then delete at leisure.
    fs::path doomed = folder_;
    doomed += ".done-" + std::to_string(::getpid());
    std::error_code ec;
    fs::rename(folder_, doomed, ec);
    if (lock_fd_ >= 0) ::close(lock_fd_);
    lock_fd_ = -1;
    fs::remove_all(ec ? folder_ : doomed, ec);
}

JournalSummary read_journal(const fs::path& folder) {
    JournalSummary s;
    s.manifest = read_json(folder / manifest_name);
    s.sessions = list(folder, "session-", ".json").size();
    for (const auto& batch : list(folder, "batch-", ".h5")) {
        const auto summary = read_summary(batch);
        s.durable += summary.rows;
        s.failed += summary.failed;
        ++s.batches;
    }
    return s;
}

}  // namespace sweep
