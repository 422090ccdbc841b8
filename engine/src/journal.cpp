#include "sweep/journal.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "h5.hpp"
#include "layout.hpp"
#include "sweep/error.hpp"
#include "sweep/identity.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

constexpr const char* manifest_name = "journal.json";

void write_json_atomically(const fs::path& path, const json& value) {
    layout::AtomicFile atomic(path);
    {
        std::ofstream out(atomic.temp());
        out << value.dump(2, ' ', false, json::error_handler_t::replace) << '\n';  // paths may be any bytes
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

Journal::Journal(const fs::path& out, const StudyContext& context, Mode mode, bool force, const json& session_provenance)
    : folder_(folder_for(out)), study_(context.study), model_(context.model), plan_(context.plan), selection_(context.selection) {
    const Study& study = study_;
    const Model& model = model_;
    const RunPlan& plan = plan_;
    const Selection& selection = selection_;
    done_.assign(selection.rows(), false);
    const bool exists = fs::exists(folder_ / manifest_name);
    if (exists && mode == Mode::create && !force) {
        throw FileInputError(folder_.string(), "", "an interrupted run of this output left its journal here (pass --resume to continue it, or --force to start over)");
    }
    if (exists && mode == Mode::create) fs::remove_all(folder_);
    fs::create_directories(folder_);
    std::error_code ignored;
    fs::remove(folder_ / "lock", ignored);  // the journal's own lock of older versions: the output's lock is beside it now

    if (exists && mode == Mode::resume) {
        check_resumable(read_json(folder_ / manifest_name));
        for (const auto& stale : list(folder_, "", "")) {  // a batch interrupted while being written
            if (stale.filename().string().find(".tmp-") != std::string::npos) fs::remove(stale);
        }
        read_batches();
        for (const auto& s : list(folder_, "session-", ".json")) sessions_.push_back(read_json(s));
        session_ = sessions_.size();
    } else {
        const json manifest = {{"format", "sweep-journal"},
                               {"format_version", 1},
                               {"study_sha256", study.sha256},
                               {"run_sha256", study.run_sha256},
                               {"input_files", study.input_files},
                               {"model", std::string(model.name())},
                               {"model_version", std::string(model.version())},
                               {"run_count", plan.run_count()},
                               {"shard_index", selection.shard_index},
                               {"shard_count", selection.shard_count},
                               {"output", out.string()},
                               {"study", study.document}};
        write_json_atomically(folder_ / manifest_name, manifest);
    }
    char name[32];
    std::snprintf(name, sizeof name, "session-%03zu.json", session_);
    write_json_atomically(folder_ / name, session_provenance);
    sessions_.push_back(session_provenance);
}

// Only a journal of the same run identity (and shard) is continued; the message names what differs.
void Journal::check_resumable(const json& old) const {
    RunIdentity before;
    before.study = run_deciding_part(old.value("study", json::object()));
    before.model = old.value("model", std::string());
    before.model_version = old.value("model_version", std::string());
    before.inputs = input_files_from_json(old.value("input_files", json::array()));
    const std::string remedy = "; cannot resume: rerun with --force to start over";
    if (const auto d = identity_difference(before, bound_identity(study_, model_))) {
        switch (d->kind) {
        case IdentityDifference::Kind::model:
            throw FileInputError(folder_.string(), "", "the journal was written by model " + d->detail + ", this study runs model " +
                                                            std::string(model_.name()) + " " + std::string(model_.version()) + remedy);
        case IdentityDifference::Kind::study:
            throw FileInputError(study_.file.string(), "", "the study changed since the interrupted run (" + d->detail + ")" + remedy);
        case IdentityDifference::Kind::input_file:
            throw FileInputError(d->path, "", "the input file changed since the interrupted run (then " + describe_input(d->before) +
                                                  "; now " + describe_input(d->after) + ")" + remedy);
        }
    }
    if (old.value("shard_index", 0ull) != selection_.shard_index || old.value("shard_count", 1ull) != selection_.shard_count) {
        throw FileInputError(folder_.string(), "", "the journal is of shard " + std::to_string(old.value("shard_index", 0ull)) + "/" +
                                                        std::to_string(old.value("shard_count", 1ull)) + ", not " +
                                                        std::to_string(selection_.shard_index) + "/" + std::to_string(selection_.shard_count));
    }
}

// Marks the runs the batches hold as done (each checked against this study's point hash).
void Journal::read_batches() {
    for (const auto& batch : batches()) {
        const std::string where = batch.string();
        h5::File file = h5::File::open_read(where);
        h5::Handle runs = h5::open_group(file.id(), "runs", where);
        h5::Handle ids_ds(H5Dopen2(runs.id(), "run_id", H5P_DEFAULT), H5Dclose, where + ": /runs/run_id");
        h5::Handle hash_ds(H5Dopen2(runs.id(), "point_hash", H5P_DEFAULT), H5Dclose, where + ": /runs/point_hash");
        h5::Handle status_ds(H5Dopen2(runs.id(), "status", H5P_DEFAULT), H5Dclose, where + ": /runs/status");
        const auto ids = h5::read_int64(ids_ds.id(), where);
        const auto status = h5::read_int64(status_ds.id(), where);
        std::vector<std::uint64_t> hashes(ids.size());
        h5::read_rows(hash_ds.id(), h5::Type::u64, 0, ids.size(), hashes.data(), where);
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const auto id = static_cast<std::uint64_t>(ids[i]);
            if (id >= plan_.run_count() || plan_.point_hash(id) != hashes[i]) {
                throw FileInputError(where, "", "run_id " + std::to_string(id) + " does not match this study's run (point hash): the journal belongs to another study");
            }
            const auto row = selection_.row(id);
            if (done_[row]) continue;
            done_[row] = true;
            ++done_count_;
            if (i < status.size() && status[i] == static_cast<std::int64_t>(RunStatus::failed)) ++done_failed_;
            if (i < status.size() && status[i] == static_cast<std::int64_t>(RunStatus::flagged)) ++done_flagged_;
        }
    }
}

void Journal::write_batch(std::vector<RunRecord> records) {
    if (records.empty()) return;
    char name[48];
    std::snprintf(name, sizeof name, "batch-%03zu-%06zu.h5", session_, next_batch_++);
    json provenance = {{"journal_session", static_cast<std::int64_t>(session_)}};
    write_part(folder_ / name, {study_, model_, plan_, selection_}, std::move(records), provenance, false);
}

std::vector<fs::path> Journal::batches() const { return list(folder_, "batch-", ".h5"); }

void Journal::remove() {
    // Rename first so the journal vanishes at once, then delete at leisure (a kill in between
    // leaves OUT.partial.done-PID, which the next writer of the output removes).
    fs::path doomed = folder_;
    doomed += ".done-" + std::to_string(::getpid());
    std::error_code ec;
    fs::rename(folder_, doomed, ec);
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
