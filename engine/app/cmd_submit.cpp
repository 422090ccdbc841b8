// sweep submit STUDY.json --slurm --tasks N [--partition P] [--time T] [--account A] [--qos Q] [--mem M]
//              [--sbatch-option=--name=value ...] [--cpus-per-task C] [-o OUT.h5] [--dry-run]
//
// Writes OUT.h5.slurm/{array.sbatch,merge.sbatch,parts.list,submit.json}: a job array whose task K runs shard
// K/N of the study (many runs per task, never one tiny run each) with its SLURM_CPUS_PER_TASK
// threads and --resume (so a failed task can simply be resubmitted), and a merge job that depends
// on the array (afterok) and reads its parts from parts.list. With N beyond the cluster's
// MaxArraySize M the array has M tasks and task T runs shards T, T+M, ... in turn: one array
// rather than several keeps one job id for the merge to depend on and one way to resubmit. Both
// are submitted with sbatch unless --dry-run.
//
// No data steers the scripts or the commands (batch_scripts.hpp says how the text is built):
// sbatch and scontrol are started from an argument vector, never a shell, and sbatch runs in the
// scripts folder, so the job's working directory is that folder and the constant relative
// `#SBATCH --output=task-%a.log` puts the logs there whatever bytes the path holds. Checked on
// Slurm 22.05: spaces, quotes, newlines, $(...), backticks, ';', '#' and non-UTF-8 bytes in the
// folder's path work; '%' and '\' do not (slurmstepd expands the working directory together with
// the relative pattern: "a%j" became "a1", and a '\' is dropped), and `sbatch --chdir` behaves the
// same. So a scripts folder with '%' or '\' is refused.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "batch_scripts.hpp"
#include "cli.hpp"
#include "override_options.hpp"
#include "shell_quote.hpp"
#include "slurm_options.hpp"
#include "submission.hpp"
#include "subprocess.hpp"
#include "sweep/error.hpp"
#include "sweep/study.hpp"
#include "sweep/validate.hpp"

namespace sweep::cli {
namespace fs = std::filesystem;

namespace {

struct SubmitArgs {
    std::string study;
    std::string output;
    bool slurm = false;
    std::uint64_t tasks = 0;
    std::string partition;
    std::string time;
    std::string account, qos, memory;
    std::vector<std::string> sbatch_options;
    unsigned cpus_per_task = 1;
    bool dry_run = false;
    bool allow_ref_outside = false;
    StudyOverrides overrides;
    std::vector<std::string> reuse;
    bool reuse_failed = false;
};

// What each task's `sweep run` needs beyond the shard to run the same study and reuse the same files.
std::vector<std::string> run_arguments(const SubmitArgs& args) {
    std::vector<std::string> words;
    for (const auto& s : args.overrides.set) words.insert(words.end(), {"--set", s});
    for (const auto& a : args.overrides.axis) words.insert(words.end(), {"--axis", a});
    for (const auto& r : args.reuse) words.insert(words.end(), {"--reuse", fs::absolute(r).string()});
    if (args.reuse_failed) words.emplace_back("--reuse-failed");
    return words;
}

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
    return s;
}

// MaxArraySize from `scontrol show config` (the largest array index is MaxArraySize - 1).
std::uint64_t max_array_size() {
    const auto r = capture({"scontrol", "show", "config"});
    if (r.status != 0) throw InputError("--slurm", "cannot read the cluster's configuration (scontrol show config): " + trim(r.err));
    std::size_t at = r.out.find("MaxArraySize");
    if (at == std::string::npos) return 1001;  // Slurm's documented default
    at = r.out.find('=', at);
    return std::stoull(r.out.substr(at + 1));
}

std::string self_path() {
    std::error_code ec;
    const auto p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("sweep") : p.string();
}

void write_script(const fs::path& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    if (!out) throw FileInputError(path.string(), "", "cannot write the job script");
    out.close();
    fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
}

// The merged file: -o, else the study's "output", else STUDY.h5 in the current folder; refused when
// its scripts folder would be one Slurm reads as a pattern (see the header).
fs::path merged_output(const SubmitArgs& args, const Study& study) {
    const fs::path out = fs::absolute(args.output.empty() ? (study.output ? fs::path(*study.output) : fs::path(study.file.stem().string() + ".h5"))
                                                          : fs::path(args.output));
    if (!slurm_reads_as_pattern(out.string() + ".slurm")) return out;
    const std::string why = "Slurm reads '%' and '\\' in a job's working directory (the scripts folder OUT.h5.slurm) as a filename "
                            "pattern: choose a results path without them";
    if (args.output.empty() && study.output) throw FileInputError(study.file.string(), "/output", why);
    throw InputError("-o", why);
}

// The job id from `sbatch --parsable` ("ID" or "ID;CLUSTER"), which must be a number.
std::string job_id(const Captured& submitted, const std::string& what) {
    const std::string id = trim(submitted.out.substr(0, submitted.out.find(';')));
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
        throw InputError("sbatch", "the " + what + " was accepted but sbatch --parsable printed no job id: " + trim(submitted.out));
    }
    return id;
}

void submit_jobs(const fs::path& dir, const fs::path& out, Submission& submission) {
    const auto a = capture({"sbatch", "--parsable", "array.sbatch"}, dir);
    if (a.status != 0) throw InputError("sbatch", "the job array was rejected: " + trim(a.err.empty() ? a.out : a.err));
    const std::string array_id = job_id(a, "job array");
    const auto m = capture({"sbatch", "--parsable", "--dependency=afterok:" + array_id, "merge.sbatch"}, dir);
    if (m.status != 0) throw InputError("sbatch", "the merge job was rejected: " + trim(m.err.empty() ? m.out : m.err));
    const std::string merge_id = job_id(m, "merge job");
    submission.array_job = array_id;
    submission.merge_job = merge_id;
    write_submission(submission);  // sweep status asks squeue about this array
    std::cout << "array job " << array_id << "\nmerge job " << merge_id << " -> " << out.string() << '\n';
}

void submit(const SubmitArgs& args, Context& context) {
    if (!args.slurm) throw InputError("--slurm", "only Slurm is supported: pass --slurm");
    check_partition(args.partition);
    check_time_limit(args.time);
    check_cpus_per_task(args.cpus_per_task);
    check_account(args.account);
    check_qos(args.qos);
    check_memory(args.memory);
    for (const auto& option : args.sbatch_options) check_sbatch_option(option);
    const Study study = load_study(args.study, {.allow_ref_outside = args.allow_ref_outside, .overrides = args.overrides});
    const auto model = resolve_model(study, context.registry);
    const RunPlan plan = validate_study(study, *model);
    if (args.tasks == 0) throw InputError("--tasks", "expected a whole number of array tasks >= 1");
    const std::uint64_t shards = std::min<std::uint64_t>(args.tasks, plan.run_count());
    const fs::path out = merged_output(args, study);
    // Array indices 0..tasks-1 must stay below MaxArraySize: past it, each task runs several
    // shards in turn (one array, so one job id to depend on and one line to resubmit a task).
    const std::uint64_t tasks = args.dry_run ? shards : std::min(shards, max_array_size());
    const fs::path dir = fs::path(out.string() + ".slurm");
    fs::create_directories(dir);
    const BatchJob job{.job_name = slurm_job_name(study.name),
                       .partition = args.partition,
                       .time = args.time,
                       .account = args.account,
                       .qos = args.qos,
                       .memory = args.memory,
                       .sbatch_options = args.sbatch_options,
                       .cpus_per_task = args.cpus_per_task,
                       .tasks = tasks,
                       .shards = shards,
                       .sweep = self_path(),
                       .study = fs::absolute(args.study).string(),
                       .scripts = dir.string(),
                       .output = out.string(),
                       .allow_ref_outside = args.allow_ref_outside,
                       .run_arguments = run_arguments(args)};
    write_script(dir / "array.sbatch", array_script(job));
    write_script(dir / "merge.sbatch", merge_script(job));
    write_script(dir / "parts.list", parts_list(job));
    Submission submission{.scripts = dir, .run_count = plan.run_count(), .shards = shards, .tasks = tasks};
    write_submission(submission);

    std::cout << "sweep: " << plan.run_count() << " runs in " << shards << " shards (about " << (plan.run_count() + shards - 1) / shards
              << " runs each)";
    if (shards > tasks) {
        std::cout << " on " << tasks << " array tasks, the cluster's MaxArraySize: task T runs shards T, T+" << tasks << ", ...";
    }
    std::cout << "; scripts in " << dir.string() << '\n';
    std::cout << "resubmit failed " << (shards > tasks ? "shards K (task K % " + std::to_string(tasks) + ")" : std::string("tasks"))
              << " from the scripts folder with: sbatch --array=T,... array.sbatch\n";
    std::cout << "follow it with: sweep status " << shell_quote(out.string()) << '\n';
    if (args.dry_run) {
        std::cout << "dry run: submit from the scripts folder (the jobs' working directory: the logs go there) with\n  cd "
                  << shell_quote(dir.string())
                  << "\n  sbatch --parsable array.sbatch\n  sbatch --parsable --dependency=afterok:<array job id> merge.sbatch\n";
        return;
    }
    submit_jobs(dir, out, submission);
}

}  // namespace

void setup_submit(CLI::App& app, Context& context) {
    auto args = std::make_shared<SubmitArgs>();
    auto* cmd = app.add_subcommand("submit", "run a study on a cluster: a Slurm job array of shards and a dependent merge");
    cmd->add_option("study", args->study, "study file (JSON)")->required();
    cmd->add_flag("--slurm", args->slurm, "submit to Slurm (sbatch)");
    cmd->add_option("--tasks", args->tasks, "shards (one array task each, several a task past the cluster's MaxArraySize)")->required();
    cmd->add_option("--partition", args->partition, "Slurm partition (letters, digits, . _ -; a comma-separated list)");
    cmd->add_option("--time", args->time, "time limit per task (Slurm format, e.g. 90, 02:00:00, 1-12)");
    cmd->add_option("--account", args->account, "Slurm account to charge (letters, digits, . _ -)");
    cmd->add_option("--qos", args->qos, "Slurm quality of service (letters, digits, . _ -)");
    cmd->add_option("--mem", args->memory, "memory per node of each job (Slurm format: megabytes, or with K, M, G, T: 4000, 16G)");
    cmd->add_option("--sbatch-option", args->sbatch_options,
                    "one more #SBATCH line on both jobs, --name or --name=value (e.g. --constraint=haswell); repeatable")
        ->type_size(1)
        ->allow_extra_args(false);
    cmd->add_option("--cpus-per-task", args->cpus_per_task, "threads of each task (>= 1)")->default_val(1);
    cmd->add_option("-o,--output", args->output, "merged results file (default: the study's \"output\")");
    cmd->add_flag("--dry-run", args->dry_run, "write the scripts, submit nothing");
    cmd->add_flag("--allow-ref-outside", args->allow_ref_outside, "let $ref read files outside the study's folder");
    add_override_options(cmd, args->overrides);
    cmd->add_option("--reuse", args->reuse, "each task copies the runs of equal input from this results file or folder; repeatable")
        ->type_size(1)
        ->allow_extra_args(false);
    cmd->add_flag("--reuse-failed", args->reuse_failed, "with --reuse: copy failed and flagged runs too");
    cmd->callback([args, &context] { submit(*args, context); });
}

}  // namespace sweep::cli
