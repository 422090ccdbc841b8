#include "submission_status.hpp"

#include <map>
#include <sstream>

#include "info_document.hpp"
#include "shell_quote.hpp"
#include "submission.hpp"
#include "subprocess.hpp"
#include "sweep/error.hpp"
#include "sweep/journal.hpp"
#include "sweep/results.hpp"

namespace sweep::cli {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Queue {
    std::string note;                            // why squeue was not asked or did not answer; empty when it did
    std::map<std::uint64_t, std::string> state;  // array task -> RUNNING, PENDING, ...
};

// squeue's one line per array task ("3 RUNNING"). A job squeue no longer knows has no task queued.
Queue ask_squeue(const Submission& s) {
    Queue q;
    if (s.array_job.empty()) {
        q.note = "no array job id (a dry run): squeue not asked";
        return q;
    }
    const auto r = capture({"squeue", "--noheader", "--array", "--jobs=" + s.array_job, "--format=%K %T"});
    if (r.status == 127) {
        q.note = "squeue is not available";
    } else if (r.status != 0 && r.err.find("Invalid job id") == std::string::npos) {
        q.note = "squeue failed (exit " + std::to_string(r.status) + ")";
    } else {
        std::istringstream lines(r.status == 0 ? r.out : std::string());
        std::uint64_t task = 0;
        std::string state;
        while (lines >> task >> state) q.state[task] = state;
    }
    return q;
}

std::string part_file(const Submission& s, std::uint64_t k) { return s.part(k).filename().string(); }

json shard_entry(std::uint64_t k, const std::string& detail) { return {{"shard", k}, {"detail", detail}}; }

// A part at the shard's name: its rows must be the shard's, all run.
std::string part_problem(const ResultsSummary& part, const Submission& s, std::uint64_t k) {
    const std::string expected = std::to_string(k) + "/" + std::to_string(s.shards);
    const std::string shard = part.provenance.value("shard", std::string("?"));
    if (shard != expected) return part_file(s, k) + " holds shard " + shard + ", not " + expected;
    const auto rows = Selection{s.run_count, k, s.shards}.rows();
    if (part.run_count != s.run_count || part.rows != rows || part.not_run != 0) {
        return part_file(s, k) + " holds " + std::to_string(part.rows - part.not_run) + " runs of " + std::to_string(part.run_count) +
               ", not the shard's " + std::to_string(rows) + " of " + std::to_string(s.run_count);
    }
    return {};
}

json merged_document(const fs::path& out) {
    const ResultsSummary s = read_summary(out);
    json d = identity(out, s.study.value("name", std::string()), s.study_sha256, s.model, s.model_version, s.run_count, s.rows);
    d["merged"] = true;
    d["runs"] = {{"ok", s.ok}, {"flagged", s.flagged}, {"failed", s.failed}, {"not_run", s.not_run}};
    return d;
}

}  // namespace

json submission_status(const fs::path& given) {
    const fs::path path = given.has_filename() ? given : given.parent_path();  // "OUT.h5.slurm/"
    const bool folder = fs::is_directory(path) && path.string().ends_with(".slurm");
    const fs::path scripts = folder ? path : fs::path(path.string() + ".slurm");
    const auto found = read_submission(scripts);
    const fs::path out = found ? found->output() : path;
    if (fs::is_regular_file(out)) return merged_document(out);
    if (!found) {
        throw FileInputError(path.string(), "",
                             "neither a results file nor a study sent by sweep submit (no " + scripts.string() +
                                 "/submit.json): pass the results file that -o named, or its scripts folder");
    }
    const Submission& s = *found;
    const Queue queue = ask_squeue(s);
    json done = json::array(), running = json::array(), stopped = json::array(), failed = json::array(), missing = json::array();
    std::uint64_t ok = 0, flagged = 0, failed_runs = 0;
    std::vector<std::uint64_t> again;
    for (std::uint64_t k = 0; k < s.shards; ++k) {
        const std::uint64_t task = k % s.tasks;
        const auto queued = queue.state.find(task);
        const std::string log = "task-" + std::to_string(task) + ".log";
        if (fs::is_regular_file(s.part(k))) {
            const ResultsSummary part = read_summary(s.part(k));
            if (const auto problem = part_problem(part, s, k); !problem.empty()) {
                failed.push_back(shard_entry(k, problem));
                again.push_back(k);
                continue;
            }
            done.push_back(k);
            ok += part.ok, flagged += part.flagged, failed_runs += part.failed;
        } else if (queued != queue.state.end()) {
            running.push_back(shard_entry(k, "squeue: " + queued->second));
        } else if (fs::is_directory(Journal::folder_for(s.part(k)))) {
            if (queue.note.empty()) {
                stopped.push_back(shard_entry(k, "a journal, no part, and squeue lists no task " + std::to_string(task)));
                again.push_back(k);
            } else {
                running.push_back(shard_entry(k, "a journal, no part yet"));
            }
        } else if (fs::is_regular_file(s.scripts / log)) {
            failed.push_back(shard_entry(k, "no part, no journal: see " + log));
            again.push_back(k);
        } else {
            missing.push_back(k);
            again.push_back(k);
        }
    }
    const auto tasks = tasks_of(s, again);
    const std::string folder_quoted = shell_quote(s.scripts.string());
    return {
        {"file", out.string()},
        {"scripts", s.scripts.string()},
        {"merged", false},
        {"run_count", s.run_count},
        {"shards", s.shards},
        {"tasks", s.tasks},
        {"array_job", s.array_job.empty() ? json(nullptr) : json(s.array_job)},
        {"squeue", queue.note.empty() ? json("asked") : json(queue.note)},
        {"done", done},
        {"runs_done", {{"ok", ok}, {"flagged", flagged}, {"failed", failed_runs}}},
        {"running", running},
        {"stopped", stopped},
        {"failed", failed},
        {"missing", missing},
        {"resubmit_tasks", tasks},
        {"resubmit", tasks.empty() ? json(nullptr) : json(resubmit_line(s, tasks))},
        {"merge", "cd " + folder_quoted + " && sbatch " + (tasks.empty() ? "" : "--dependency=afterok:ARRAY_JOB_ID ") + "merge.sbatch"}};
}

}  // namespace sweep::cli
