// `sweep run` in the engine: load -> validate -> identity -> lock -> journal -> runner -> assembly
// -> provenance. The command line only parses options and prints (engine/app/cmd_run.cpp).
#include "sweep/study_run.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>

#include "layout.hpp"
#include "sweep/error.hpp"
#include "sweep/identity.hpp"
#include "sweep/journal.hpp"
#include "sweep/output_lock.hpp"
#include "sweep/output_path.hpp"
#include "sweep/provenance.hpp"
#include "sweep/results.hpp"
#include "sweep/reuse.hpp"
#include "sweep/study.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Selection parse_shard(const std::string& text, std::uint64_t run_count) {
    Selection selection{run_count, 0, 1};
    if (text.empty()) return selection;
    const auto slash = text.find('/');
    try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        std::size_t used = 0;
        const auto k = std::stoull(text.substr(0, slash), &used);
        if (used != slash) throw std::invalid_argument("junk");
        const auto n = std::stoull(text.substr(slash + 1), &used);
        if (used != text.size() - slash - 1) throw std::invalid_argument("junk");
        if (n == 0 || k >= n) throw std::invalid_argument("range");
        selection.shard_index = k;
        selection.shard_count = n;
    } catch (const std::exception&) {
        throw InputError("--shard", "\"" + text + "\" is not a shard (expected K/N with 0 <= K < N, e.g. 0/4)");
    }
    return selection;
}

fs::path output_path(const StudyRunRequest& request, const Study& study, const Selection& selection) {
    fs::path out;
    if (!request.output.empty()) out = request.output;
    else if (study.output) out = *study.output;
    else out = study.file.stem().string() + ".h5";
    if (!selection.whole() && request.output.empty()) {
        out.replace_extension(".shard-" + std::to_string(selection.shard_index) + "-of-" +
                              std::to_string(selection.shard_count) + ".h5");
    }
    return out;
}

// What the output must not overwrite: the study file, its $ref files, the files the runs read.
std::vector<CommandInput> run_inputs(const Study& study) {
    std::vector<CommandInput> inputs{{study.file, "the study file"}};
    for (const auto& ref : study.refs) inputs.push_back({ref.file, "a $ref file of the study"});
    for (const auto& file : study.input_files) inputs.push_back({file.value("path", std::string()), "an input file the runs read"});
    return inputs;
}

// --resume of a complete file is refused unless it is of this run identity and shard, naming what
// differs.
void check_resumable(const fs::path& out, const StudyContext& context) {
    const RunIdentity stored = stored_identity(out);
    const std::string remedy = "; cannot resume: rerun with --force to start over";
    if (const auto d = identity_difference(stored, bound_identity(context.study, context.model))) {
        switch (d->kind) {
        case IdentityDifference::Kind::model:
            throw FileInputError(out.string(), "", "was written by model " + d->detail + ", this study runs model " +
                                                       std::string(context.model.name()) + " " + std::string(context.model.version()) +
                                                       remedy);
        case IdentityDifference::Kind::study:
            throw FileInputError(context.study.file.string(), "",
                                 "the study changed since " + out.string() + " was written (" + d->detail + ")" + remedy);
        case IdentityDifference::Kind::input_file:
            throw FileInputError(d->path, "", "the input file changed since " + out.string() + " was written (then " +
                                                  describe_input(d->before) + "; now " + describe_input(d->after) + ")" + remedy);
        }
    }
    const Selection& selection = context.selection;
    if (stored.shard_index != selection.shard_index || stored.shard_count != selection.shard_count) {
        throw FileInputError(out.string(), "", "holds shard " + std::to_string(stored.shard_index) + "/" + std::to_string(stored.shard_count) +
                                                   ", not " + std::to_string(selection.shard_index) + "/" +
                                                   std::to_string(selection.shard_count) + remedy);
    }
}

// An existing output: refused without --force; true (the outcome filled from the file) when
// --resume finds it complete; else false (the journal decides: continue, start over or refuse).
bool complete_already(const StudyRunRequest& request, const fs::path& out, const StudyContext& context, StudyRunOutcome& outcome) {
    if (!fs::exists(out) || request.force || (request.resume && fs::exists(Journal::folder_for(out)))) return false;
    if (!request.resume) throw FileInputError(out.string(), "", "the output exists (pass --force to overwrite it)");
    check_resumable(out, context);
    const ResultsSummary s = read_summary(out);
    outcome.end = StudyRunOutcome::End::complete_already;
    outcome.rows = s.rows;
    outcome.ok = s.ok;
    outcome.flagged = s.flagged;
    outcome.failed = s.failed;
    outcome.not_run = s.not_run;
    return true;
}

// Finished runs wait here until they are written as a journal batch: every 4096 runs, 64 MB of
// series, or one second, whichever comes first.
class BatchBuffer {
public:
    explicit BatchBuffer(Journal& journal) : journal_(journal) {}
    void add(RunRecord&& record) {
        for (const auto& s : record.result.series) bytes_ += s.values.size() * sizeof(double);
        pending_.push_back(std::move(record));
        if (pending_.size() >= 4096 || bytes_ >= (64u << 20) || age_s() >= 1.0) flush();
    }
    void tick() {
        if (!pending_.empty() && age_s() >= 1.0) flush();
    }
    void flush() {
        journal_.write_batch(std::move(pending_));
        pending_.clear();
        bytes_ = 0;
        last_ = Clock::now();
    }

private:
    double age_s() const { return seconds_since(last_); }
    Journal& journal_;
    std::vector<RunRecord> pending_;
    std::size_t bytes_ = 0;
    Clock::time_point last_ = Clock::now();
};

RunnerOptions runner_options(const StudyRunRequest& request, const StudyRunHooks& hooks, const Selection& selection) {
    RunnerOptions options;
    options.threads = request.threads;
    options.selection = selection;
    options.fail_fast = request.fail_fast;
    options.time_budget_s = request.time_budget_s;
    options.interrupt = request.interrupt;
    options.on_progress = hooks.on_progress;
    return options;
}

json session_provenance(const StudyRunRequest& request, const RunnerOptions& options, const ModelOrigin* origin) {
    json provenance = build_provenance();
    if (origin) {  // a model loaded from a plug-in: which file, which build of it
        provenance["model_plugin"] = origin->file;
        provenance["model_plugin_sha256"] = origin->sha256;
    }
    provenance["command_line"] = request.command_line;
    provenance["threads"] = static_cast<std::int64_t>(resolve_threads(options.threads));
    provenance["shard"] = std::to_string(options.selection.shard_index) + "/" + std::to_string(options.selection.shard_count);
    provenance["started_utc"] = utc_now_iso8601();
    return provenance;
}

// Where finished runs go: the journal's batches, or (--no-journal) memory until the end.
struct RunSinks {
    std::optional<Journal> journal;
    std::optional<BatchBuffer> batches;
    std::vector<RunRecord> in_memory;
};

void open_sinks(RunSinks& sinks, RunnerOptions& options, const StudyRunRequest& request, const StudyRunHooks& hooks,
                const fs::path& out, const StudyContext& context, const json& provenance) {
    if (request.no_journal) {
        options.sink = [&sinks](RunRecord&& r) { sinks.in_memory.push_back(std::move(r)); };
        return;
    }
    auto& journal = sinks.journal.emplace(out, context, request.resume ? Journal::Mode::resume : Journal::Mode::create,
                                          request.force, provenance);
    auto& batches = sinks.batches.emplace(journal);
    options.skip_rows = &journal.done();
    options.sink = [&batches](RunRecord&& r) { batches.add(std::move(r)); };
    options.tick = [&batches] { batches.tick(); };
    if (journal.done_count() > 0 && hooks.on_resume) hooks.on_resume(journal.done_count(), context.selection.rows());
}

// --reuse: the stored runs equal to this study's go to the sink before the runner starts, and
// `skip` marks them done beside the journal's. Each session's counts are kept in the journal as
// reuse-N.json, so that a resumed study still records where its runs came from.
struct ReuseStep {
    std::vector<bool> skip;
    ReuseReport report;
    std::vector<ReuseSource> total;  // this and earlier sessions, per file
    std::uint64_t earlier = 0;       // runs reused by earlier sessions
};

void add_counts(std::vector<ReuseSource>& total, const std::vector<ReuseSource>& more) {
    for (const auto& s : more) {
        auto it = std::find_if(total.begin(), total.end(), [&](const ReuseSource& t) { return t.path == s.path; });
        if (it == total.end())
            total.push_back({s.path, s.runs, ""});
        else
            it->runs += s.runs;
    }
}

std::vector<ReuseSource> earlier_reuse(const fs::path& folder) {
    std::vector<ReuseSource> total;
    std::vector<fs::path> notes;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const auto name = entry.path().filename().string();
        if (name.rfind("reuse-", 0) == 0 && entry.path().extension() == ".json") notes.push_back(entry.path());
    }
    std::sort(notes.begin(), notes.end());
    for (const auto& note : notes) {
        std::ifstream in(note);
        const json list = json::parse(in, nullptr, false);
        if (!list.is_array()) throw OutputError(note.string() + ": damaged journal note (not a JSON array)");
        std::vector<ReuseSource> sources;
        for (const auto& s : list) sources.push_back({s.value("file", std::string()), s.value("runs", std::uint64_t{0}), ""});
        add_counts(total, sources);
    }
    return total;
}

void write_reuse_note(const Journal& journal, const std::vector<ReuseSource>& sources) {
    char name[32];
    std::snprintf(name, sizeof name, "reuse-%03zu.json", journal.sessions() - 1);
    layout::AtomicFile atomic(journal.folder() / name);
    {
        std::ofstream out(atomic.temp());
        out << reuse_provenance(sources) << '\n';
        if (!out) throw OutputError((journal.folder() / name).string() + ": cannot write");
    }
    atomic.commit();
}

void reuse_stored_runs(ReuseStep& step, RunSinks& sinks, RunnerOptions& options, const StudyRunRequest& request, const StudyRunHooks& hooks,
                       const StudyContext& context) {
    step.skip = sinks.journal ? sinks.journal->done() : std::vector<bool>(context.selection.rows(), false);
    if (sinks.journal) step.total = earlier_reuse(sinks.journal->folder());
    for (const auto& s : step.total) step.earlier += s.runs;
    if (request.reuse.empty()) return;
    step.report = reuse_runs(context, {request.reuse, request.reuse_failed, request.threads, request.interrupt}, step.skip, options.sink);
    if (sinks.batches) {
        sinks.batches->flush();
        write_reuse_note(*sinks.journal, step.report.sources);
    }
    add_counts(step.total, step.report.sources);
    options.skip_rows = &step.skip;
    if (hooks.on_reused) hooks.on_reused(step.report, context.selection.rows());
}

// Runs the study into the journal (or memory), then writes the results file; fills `outcome`.
void run_and_assemble(const StudyRunRequest& request, const StudyRunHooks& hooks, const StudyContext& context, const fs::path& out,
                      const ModelOrigin* origin, StudyRunOutcome& outcome) {
    RunnerOptions options = runner_options(request, hooks, context.selection);
    json provenance = session_provenance(request, options, origin);
    RunSinks sinks;
    open_sinks(sinks, options, request, hooks, out, context, provenance);
    ReuseStep reuse;
    reuse_stored_runs(reuse, sinks, options, request, hooks, context);

    const RunnerSummary summary = run_study(context.study, context.model, context.plan, options);
    if (hooks.on_runs_finished) hooks.on_runs_finished();
    if (sinks.batches) sinks.batches->flush();
    outcome.interrupted = summary.interrupted;
    outcome.threads = summary.threads;
    outcome.wall_s = summary.wall_s;
    if (summary.interrupted && sinks.journal) {
        outcome.end = StudyRunOutcome::End::suspended;
        outcome.safe = summary.skipped + summary.ok + summary.failed;
        outcome.journal_folder = sinks.journal->folder();
        return;
    }
    provenance["finished_utc"] = utc_now_iso8601();
    provenance["wall_s"] = summary.wall_s;
    provenance["validate_s"] = outcome.validate_s;
    provenance["interrupted"] = summary.interrupted ? 1 : 0;
    outcome.computed = (sinks.journal ? sinks.journal->done_count() - reuse.earlier : 0) + summary.ok + summary.failed + summary.flagged;
    outcome.reused = reuse.total;
    if (!reuse.total.empty()) {
        provenance["computed"] = static_cast<std::int64_t>(outcome.computed);
        provenance["reused"] = static_cast<std::int64_t>(reuse.earlier + reuse.report.reused);
        provenance["reused_from"] = reuse_provenance(reuse.total);
    }
    const auto assembly_started = Clock::now();
    if (!sinks.journal) {
        write_part(out, context, std::move(sinks.in_memory), provenance, true);
        outcome.not_run = summary.not_run;
    } else {
        Journal& journal = *sinks.journal;
        if (journal.sessions() > 1) provenance["sessions"] = canonical_dump(journal.session_provenance());
        outcome.not_run = assemble(journal.batches(), out, context.study, context.model, context.plan, context.selection, provenance,
                                   {.allow_missing = true, .threads = summary.threads})
                              .not_run;
        journal.remove();
    }
    // runs that failed or were flagged in an earlier session still are
    const std::uint64_t failed_before = sinks.journal ? sinks.journal->done_failed() : 0;
    const std::uint64_t flagged_before = sinks.journal ? sinks.journal->done_flagged() : 0;
    outcome.failed = summary.failed + failed_before + reuse.report.failed;
    outcome.flagged = summary.flagged + flagged_before + reuse.report.flagged;
    outcome.ok = summary.ok + summary.skipped - failed_before - flagged_before - reuse.report.failed - reuse.report.flagged;
    outcome.assembly_s = seconds_since(assembly_started);
}

}  // namespace

StudyRunOutcome run_study_file(const StudyRunRequest& request, const Registry& registry, const StudyRunHooks& hooks) {
    const auto started = Clock::now();
    StudyRunOutcome outcome;
    Study study = load_study(request.study, {.allow_ref_outside = request.allow_ref_outside, .overrides = request.overrides, .over_run_limit = request.force});
    const auto model = resolve_model(study, registry);
    outcome.study_name = study.name;
    outcome.load_s = seconds_since(started);
    std::vector<ValidationWarning> warnings;
    const RunPlan plan = validate_study(study, *model, {.force = request.force, .threads = request.threads, .warnings = &warnings});
    if (hooks.on_warnings) hooks.on_warnings(warnings);
    outcome.validate_s = seconds_since(started) - outcome.load_s;
    const StudyContext context{study, *model, plan, parse_shard(request.shard, plan.run_count())};
    if (request.resume && request.no_journal) throw InputError("--resume", "cannot resume without a journal (drop --no-journal)");
    bind_identity(study, run_identity(study, *model, plan));
    const fs::path out = check_output_path(output_path(request, study, context.selection), run_inputs(study));
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    const OutputLock lock(out);  // before the output or its journal is looked at
    remove_stale_temporaries(out);
    outcome.output = out;
    outcome.rows = context.selection.rows();
    if (complete_already(request, out, context, outcome)) return outcome;
    run_and_assemble(request, hooks, context, out, registry.origin(study.model), outcome);
    return outcome;
}

}  // namespace sweep
