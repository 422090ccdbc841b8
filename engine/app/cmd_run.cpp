// sweep run STUDY.json [-o OUT.h5] [-j N] [--force] [--shard K/N] [--quiet] [--fail-fast]
#include <chrono>
#include <csignal>
#include <unistd.h>
#include <optional>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli.hpp"
#include "printable.hpp"
#include "progress.hpp"
#include "sweep/error.hpp"
#include "sweep/identity.hpp"
#include "sweep/journal.hpp"
#include "sweep/output_lock.hpp"
#include "sweep/output_path.hpp"
#include "sweep/provenance.hpp"
#include "sweep/results.hpp"
#include "sweep/runner.hpp"
#include "sweep/study.hpp"
#include "sweep/validate.hpp"

namespace sweep::cli {
namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) {
    // write(2) is async-signal-safe; the runs in progress finish (their results are kept)
    static const char note[] = "\nsweep: interrupted: finishing the runs in progress, then writing the journal "
                               "(Ctrl-C again to stop at once)\n";
    if (!g_interrupted) static_cast<void>(::write(STDERR_FILENO, note, sizeof note - 1));
    g_interrupted = true;
    std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
    std::signal(SIGTERM, SIG_DFL);
}

struct RunArgs {
    std::string study;
    std::string output;
    int threads = 0;
    bool force = false;
    bool resume = false;
    bool quiet = false;
    bool fail_fast = false;
    bool strict = false;
    bool no_journal = false;
    bool allow_ref_outside = false;
    std::string shard;
    double time_budget_s = 0.0;
};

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

fs::path output_path(const RunArgs& args, const Study& study, const Selection& selection) {
    fs::path out;
    if (!args.output.empty()) out = args.output;
    else if (study.output) out = *study.output;
    else out = study.file.stem().string() + ".h5";
    if (!selection.whole() && args.output.empty()) {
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

// --resume of a complete file: nothing to do when it is of this run identity and shard (the exit
// code says whether every run in it is ok); refused otherwise, naming what differs.
int complete_already(const fs::path& out, const Study& study, const Model& model, const Selection& selection) {
    const RunIdentity stored = stored_identity(out);
    const std::string remedy = "; cannot resume: rerun with --force to start over";
    if (const auto d = identity_difference(stored, bound_identity(study, model))) {
        switch (d->kind) {
        case IdentityDifference::Kind::model:
            throw FileInputError(out.string(), "", "was written by model " + d->detail + ", this study runs model " +
                                                       std::string(model.name()) + " " + std::string(model.version()) + remedy);
        case IdentityDifference::Kind::study:
            throw FileInputError(study.file.string(), "", "the study changed since " + out.string() + " was written (" + d->detail + ")" + remedy);
        case IdentityDifference::Kind::input_file:
            throw FileInputError(d->path, "", "the input file changed since " + out.string() + " was written (then " +
                                                  describe_input(d->before) + "; now " + describe_input(d->after) + ")" + remedy);
        }
    }
    if (stored.shard_index != selection.shard_index || stored.shard_count != selection.shard_count) {
        throw FileInputError(out.string(), "", "holds shard " + std::to_string(stored.shard_index) + "/" + std::to_string(stored.shard_count) +
                                                   ", not " + std::to_string(selection.shard_index) + "/" +
                                                   std::to_string(selection.shard_count) + remedy);
    }
    const ResultsSummary s = read_summary(out);
    std::cerr << "sweep: " << printable(out.string()) << ": complete already: nothing to resume (" << s.rows << " runs: " << s.ok << " ok, "
              << s.flagged << " flagged, " << s.failed << " failed, " << s.not_run << " not run)\n";
    return s.failed > 0 || s.flagged > 0 || s.not_run > 0 ? Exit::some_failed : Exit::ok;
}

// An existing output: refused without --force, left as it is by --resume when complete (an exit
// code then), else nothing (the journal decides: continue, start over or refuse).
std::optional<int> settle_existing_output(const RunArgs& args, const fs::path& out, const Study& study, const Model& model,
                                          const Selection& selection) {
    if (!fs::exists(out) || args.force || (args.resume && fs::exists(Journal::folder_for(out)))) return std::nullopt;
    if (!args.resume) throw FileInputError(out.string(), "", "the output exists (pass --force to overwrite it)");
    return complete_already(out, study, model, selection);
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
        last_ = std::chrono::steady_clock::now();
    }

private:
    double age_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count(); }
    Journal& journal_;
    std::vector<RunRecord> pending_;
    std::size_t bytes_ = 0;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// This process's peak resident memory (VmHWM) in MiB, or a negative value where /proc has none.
// Not getrusage: its ru_maxrss also counts the pages of the process that forked and exec'd us.
double peak_memory_mib() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
    }
    return -1.0;
}

void run(const RunArgs& args, Context& context) {
    // From the start: a Ctrl-C during validation or journal set-up stops cleanly too (exit 3).
    g_interrupted = false;
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    const auto started = std::chrono::steady_clock::now();
    auto seconds_since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    Study study = load_study(args.study, {.allow_ref_outside = args.allow_ref_outside});
    const auto model = resolve_model(study, context.registry);
    const double load_s = seconds_since(started);
    const unsigned threads = args.threads < 0 ? 0u : static_cast<unsigned>(args.threads);
    std::vector<ValidationWarning> warnings;
    const RunPlan plan = validate_study(study, *model, {.force = args.force, .threads = threads, .warnings = &warnings});
    report_warnings(warnings, args.strict);
    const double validate_s = seconds_since(started) - load_s;
    const Selection selection = parse_shard(args.shard, plan.run_count());
    if (args.resume && args.no_journal) throw InputError("--resume", "cannot resume without a journal (drop --no-journal)");
    bind_identity(study, run_identity(study, *model, plan));
    const fs::path out = check_output_path(output_path(args, study, selection), run_inputs(study));
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    const OutputLock lock(out);  // before the output or its journal is looked at
    remove_stale_temporaries(out);
    if (const auto code = settle_existing_output(args, out, study, *model, selection)) {
        context.exit_code = *code;
        return;
    }

    RunnerOptions options;
    options.threads = threads;
    options.selection = selection;
    options.fail_fast = args.fail_fast;
    if (args.time_budget_s > 0) options.time_budget_s = args.time_budget_s;
    options.interrupt = &g_interrupted;
    ProgressPrinter printer(args.quiet, stderr);
    options.on_progress = [&](const Progress& p) { printer.update(p); };

    json provenance = build_provenance();
    provenance["command_line"] = context.command_line;
    provenance["threads"] = static_cast<std::int64_t>(resolve_threads(options.threads));
    provenance["shard"] = std::to_string(selection.shard_index) + "/" + std::to_string(selection.shard_count);
    provenance["started_utc"] = utc_now_iso8601();

    std::optional<Journal> journal;
    std::optional<BatchBuffer> batches;
    std::vector<RunRecord> in_memory;  // --no-journal: everything is written once at the end
    if (args.no_journal) {
        options.sink = [&](RunRecord&& r) { in_memory.push_back(std::move(r)); };
    } else {
        journal.emplace(out, study, *model, plan, selection, args.resume ? Journal::Mode::resume : Journal::Mode::create, args.force,
                        provenance);
        batches.emplace(*journal);
        options.skip_rows = &journal->done();
        options.sink = [&](RunRecord&& r) { batches->add(std::move(r)); };
        options.tick = [&] { batches->tick(); };
        if (journal->done_count() > 0 && !args.quiet) {
            std::cerr << "sweep: resuming: " << journal->done_count() << " of " << selection.rows() << " runs are done already\n";
        }
    }

    const RunnerSummary summary = run_study(study, *model, plan, options);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    printer.finish();
    if (batches) batches->flush();

    if (summary.interrupted && journal) {
        std::cerr << "sweep: interrupted: " << summary.skipped + summary.ok + summary.failed << " of " << selection.rows()
                  << " runs are safe in " << journal->folder().string() << "; continue with: sweep run " << args.study
                  << (args.output.empty() ? "" : " -o " + args.output) << (args.shard.empty() ? "" : " --shard " + args.shard)
                  << " --resume\n";
        context.exit_code = Exit::interrupted;
        return;
    }
    provenance["finished_utc"] = utc_now_iso8601();
    provenance["wall_s"] = summary.wall_s;
    provenance["validate_s"] = validate_s;
    provenance["interrupted"] = summary.interrupted ? 1 : 0;
    AssembleReport report;
    const auto assembly_started = std::chrono::steady_clock::now();
    if (args.no_journal) {
        write_part(out, study, *model, plan, selection, std::move(in_memory), provenance, true);
        report.not_run = summary.not_run;
    } else {
        if (journal->sessions() > 1) provenance["sessions"] = canonical_dump(journal->session_provenance());
        report = assemble(journal->batches(), out, study, *model, plan, selection, provenance, {.allow_missing = true, .threads = summary.threads});
        journal->remove();
    }

    // runs that failed or were flagged in an earlier session still are
    const std::uint64_t failed_before = journal ? journal->done_failed() : 0;
    const std::uint64_t flagged_before = journal ? journal->done_flagged() : 0;
    const std::uint64_t failed = summary.failed + failed_before;
    const std::uint64_t flagged = summary.flagged + flagged_before;
    const std::uint64_t ok = summary.ok + summary.skipped - failed_before - flagged_before;
    if (args.quiet && (failed > 0 || flagged > 0 || report.not_run > 0)) {
        std::cerr << "sweep: " << printable(study.name) << ": " << flagged << " flagged, " << failed << " failed, " << report.not_run
                  << " not run of " << selection.rows() << " runs (sweep info " << printable(out.string()) << " --failures)\n";
    }
    if (!args.quiet) {
        std::cerr << "sweep: " << printable(study.name) << ": " << selection.rows() << " runs: " << ok << " ok, " << flagged << " flagged, "
                  << failed << " failed, " << report.not_run << " not run in " << summary.wall_s << " s on "
                  << summary.threads << " threads -> " << printable(out.string()) << " (loading " << load_s << " s, validation " << validate_s
                  << " s, writing the results file " << seconds_since(assembly_started) << " s; peak memory " << peak_memory_mib()
                  << " MiB)\n";
    }
    if (summary.interrupted) context.exit_code = Exit::interrupted;
    else if (failed > 0 || flagged > 0 || report.not_run > 0) context.exit_code = Exit::some_failed;
    else context.exit_code = Exit::ok;
}

}  // namespace

void setup_run(CLI::App& app, Context& context) {
    auto args = std::make_shared<RunArgs>();
    auto* cmd = app.add_subcommand("run", "run a study and write its results (HDF5)");
    cmd->add_option("study", args->study, "study file (JSON)")->required();
    cmd->add_option("-o,--output", args->output, "results file (default: the study's \"output\", else STUDY.h5)");
    cmd->add_option("-j,--threads", args->threads, "threads (0 = every core)")->default_val(0);
    cmd->add_flag("--force", args->force, "overwrite an existing output; allow more runs than the study's limit");
    cmd->add_flag("--resume", args->resume, "continue an interrupted study");
    cmd->add_option("--shard", args->shard, "run only shard K of N: run_id % N == K (e.g. 0/4)");
    cmd->add_flag("-q,--quiet", args->quiet, "no progress or summary on stderr");
    cmd->add_flag("--fail-fast", args->fail_fast, "stop taking new runs after the first failure");
    cmd->add_flag("--strict", args->strict, "treat warnings (values outside the model's usual ranges) as errors");
    cmd->add_flag("--allow-ref-outside", args->allow_ref_outside, "let $ref read files outside the study's folder");
    cmd->add_flag("--no-journal", args->no_journal, "keep results in memory and write once at the end (not crash-safe)");
    cmd->add_option("--time-budget", args->time_budget_s, "per-run time limit in s (default: the study's, else the model's)")
        ->check(CLI::PositiveNumber);
    cmd->callback([args, &context] { run(*args, context); });
}

}  // namespace sweep::cli
