// sweep run STUDY.json [-o OUT.h5] [-j N] [--force] [--shard K/N] [--quiet] [--fail-fast]
// Parses the options and prints; the pipeline itself is the engine's (sweep/study_run.hpp).
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include <unistd.h>

#include "cli.hpp"
#include "override_options.hpp"
#include "shell_quote.hpp"
#include "printable.hpp"
#include "progress.hpp"
#include "sweep/study_run.hpp"

namespace sweep::cli {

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
    std::vector<std::string> reuse;
    bool reuse_failed = false;
    bool keep_workdirs = false;
    StudyOverrides overrides;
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

StudyRunRequest request_of(const RunArgs& args, const Context& context) {
    StudyRunRequest request;
    request.study = args.study;
    request.output = args.output;
    request.shard = args.shard;
    request.threads = args.threads < 0 ? 0u : static_cast<unsigned>(args.threads);
    request.force = args.force;
    request.resume = args.resume;
    request.fail_fast = args.fail_fast;
    request.no_journal = args.no_journal;
    request.allow_ref_outside = args.allow_ref_outside;
    if (args.time_budget_s > 0) request.time_budget_s = args.time_budget_s;
    request.reuse.assign(args.reuse.begin(), args.reuse.end());
    request.reuse_failed = args.reuse_failed;
    request.overrides = args.overrides;
    request.command_line = context.command_line;
    request.interrupt = &g_interrupted;
    return request;
}

void restore_signals() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
}

int print_complete_already(const StudyRunOutcome& o) {
    std::cerr << "sweep: " << printable(o.output.string()) << ": complete already: nothing to resume (" << o.rows << " runs: " << o.ok
              << " ok, " << o.flagged << " flagged, " << o.failed << " failed, " << o.not_run << " not run)\n";
    return o.failed > 0 || o.flagged > 0 || o.not_run > 0 ? Exit::some_failed : Exit::ok;
}

// The arguments that make the same study and reuse again, for the --resume command printed.
std::string same_study_arguments(const RunArgs& args) {
    std::string text;
    for (const auto& s : args.overrides.set) text += " --set " + shell_quote(s);
    for (const auto& a : args.overrides.axis) text += " --axis " + shell_quote(a);
    for (const auto& r : args.reuse) text += " --reuse " + shell_quote(r);
    return text + (args.reuse_failed ? " --reuse-failed" : "");
}

int print_suspended(const StudyRunOutcome& o, const RunArgs& args) {
    std::cerr << "sweep: interrupted: " << o.safe << " of " << o.rows << " runs are safe in " << o.journal_folder.string()
              << "; continue with: sweep run " << args.study << (args.output.empty() ? "" : " -o " + args.output)
              << (args.shard.empty() ? "" : " --shard " + args.shard) << same_study_arguments(args) << " --resume\n";
    return Exit::interrupted;
}

// "3 computed, 12 reused from old.h5, 4 reused from more.h5"
std::string reuse_counts(const StudyRunOutcome& o) {
    std::string text = std::to_string(o.computed) + " computed";
    for (const auto& s : o.reused) text += ", " + std::to_string(s.runs) + " reused from " + printable(s.path.string());
    return text;
}

void print_reused(const ReuseReport& report, std::uint64_t rows) {
    for (const auto& s : report.sources) {
        if (!s.note.empty()) std::cerr << "sweep: " << printable(s.path.string()) << ": no run reused: " << printable(s.note) << '\n';
    }
    std::cerr << "sweep: reusing " << report.reused << " of " << rows << " runs";
    const char* separator = ": ";
    for (const auto& s : report.sources) {
        if (s.runs == 0) continue;
        std::cerr << separator << s.runs << " from " << printable(s.path.string());
        separator = ", ";
    }
    std::cerr << '\n';
}

int print_finished(const StudyRunOutcome& o, const RunArgs& args) {
    const bool incomplete = o.failed > 0 || o.flagged > 0 || o.not_run > 0;
    if (args.quiet && incomplete) {
        std::cerr << "sweep: " << printable(o.study_name) << ": " << o.flagged << " flagged, " << o.failed << " failed, " << o.not_run
                  << " not run of " << o.rows << " runs (sweep info " << printable(o.output.string()) << " --failures)\n";
    }
    if (!args.quiet) {
        std::cerr << "sweep: " << printable(o.study_name) << ": " << o.rows << " runs: " << o.ok << " ok, " << o.flagged << " flagged, "
                  << o.failed << " failed, " << o.not_run << " not run in " << o.wall_s << " s on " << o.threads << " threads -> "
                  << printable(o.output.string()) << " (loading " << o.load_s << " s, validation " << o.validate_s
                  << " s, writing the results file " << o.assembly_s << " s; peak memory " << peak_memory_mib() << " MiB)\n";
        if (!o.reused.empty()) std::cerr << "sweep: " << reuse_counts(o) << '\n';
    }
    if (o.interrupted) return Exit::interrupted;
    return incomplete ? Exit::some_failed : Exit::ok;
}

void run(const RunArgs& args, Context& context) {
    // From the start: a Ctrl-C during validation or journal set-up stops cleanly too (exit 3).
    g_interrupted = false;
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    // The command model's documented switch, set before any thread starts: the engine passes no
    // model-specific option to a run, and the model API stays as narrow as it is.
    if (args.keep_workdirs) ::setenv("SWEEP_KEEP_WORKDIRS", "1", 1);
    ProgressPrinter printer(args.quiet, stderr);
    StudyRunHooks hooks;
    hooks.on_warnings = [&](const std::vector<ValidationWarning>& warnings) { report_warnings(warnings, args.strict); };
    hooks.on_resume = [&](std::uint64_t done, std::uint64_t rows) {
        if (!args.quiet) std::cerr << "sweep: resuming: " << done << " of " << rows << " runs are done already\n";
    };
    hooks.on_reused = [&](const ReuseReport& report, std::uint64_t rows) {
        if (!args.quiet) print_reused(report, rows);
    };
    hooks.on_progress = [&](const Progress& p) { printer.update(p); };
    hooks.on_runs_finished = [&] {
        restore_signals();
        printer.finish();
    };
    const StudyRunOutcome outcome = run_study_file(request_of(args, context), context.registry, hooks);
    switch (outcome.end) {
    case StudyRunOutcome::End::complete_already: context.exit_code = print_complete_already(outcome); break;
    case StudyRunOutcome::End::suspended: context.exit_code = print_suspended(outcome, args); break;
    case StudyRunOutcome::End::finished: context.exit_code = print_finished(outcome, args); break;
    }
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
    cmd->add_option("--reuse", args->reuse,
                    "copy the runs of equal input (and model version) from this results file or folder of them; repeatable")
        ->type_size(1)
        ->allow_extra_args(false);
    add_override_options(cmd, args->overrides);
    cmd->add_flag("--reuse-failed", args->reuse_failed, "with --reuse: copy failed and flagged runs too (else they are run again)");
    cmd->add_flag("--keep-workdirs", args->keep_workdirs,
                  "keep every run's work folder of a command-model study (as SWEEP_KEEP_WORKDIRS=1 does)");
    cmd->add_option("--time-budget", args->time_budget_s, "per-run time limit in s (default: the study's, else the model's)")
        ->check(CLI::PositiveNumber);
    cmd->callback([args, &context] { run(*args, context); });
}

}  // namespace sweep::cli
