// sweep submit STUDY.json --slurm --tasks N [--partition P] [--time T] [--cpus-per-task C] [-o OUT.h5] [--dry-run]
//
// Writes OUT.h5.slurm/{array.sbatch,merge.sbatch}: a job array whose task K runs shard K/N of the
// study (many runs per task, never one tiny run each) with its SLURM_CPUS_PER_TASK threads and
// --resume (so a failed task can simply be resubmitted), and a merge job that depends on the array
// (afterok). Both are submitted with sbatch unless --dry-run.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli.hpp"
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
    unsigned cpus_per_task = 1;
    bool dry_run = false;
    bool allow_ref_outside = false;
};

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

void submit(const SubmitArgs& args, Context& context) {
    if (!args.slurm) throw InputError("--slurm", "only Slurm is supported: pass --slurm");
    const Study study = load_study(args.study, {.allow_ref_outside = args.allow_ref_outside});
    const auto model = resolve_model(study, context.registry);
    const RunPlan plan = validate_study(study, *model);
    if (args.tasks == 0) throw InputError("--tasks", "expected a whole number of array tasks >= 1");
    const std::uint64_t tasks = std::min<std::uint64_t>(args.tasks, plan.run_count());
    if (!args.dry_run) {
        const auto limit = max_array_size();
        if (tasks > limit) {  // indices 0..tasks-1 must stay below MaxArraySize
            throw InputError("--tasks", std::to_string(tasks) + " array tasks exceed the cluster's MaxArraySize of " + std::to_string(limit) +
                                            " (pass --tasks " + std::to_string(limit) + " or fewer: each task then runs more of the study)");
        }
    }
    const fs::path out = fs::absolute(args.output.empty() ? (study.output ? fs::path(*study.output) : fs::path(study.file.stem().string() + ".h5"))
                                                          : fs::path(args.output));
    const fs::path dir = fs::path(out.string() + ".slurm");
    fs::create_directories(dir);
    const std::string sweep = self_path();
    const std::string study_path = fs::absolute(args.study).string();
    const std::string n = std::to_string(tasks);
    auto part = [&](const std::string& k) { return (dir / ("part-" + k + "-of-" + n + ".h5")).string(); };

    std::string header = "#!/bin/bash\n#SBATCH --job-name=sweep-" + study.name + "\n";
    if (!args.partition.empty()) header += "#SBATCH --partition=" + args.partition + "\n";
    if (!args.time.empty()) header += "#SBATCH --time=" + args.time + "\n";
    const std::string array = header + "#SBATCH --array=0-" + std::to_string(tasks - 1) + "\n#SBATCH --cpus-per-task=" +
                              std::to_string(args.cpus_per_task) + "\n#SBATCH --output=" + (dir / "task-%a.log").string() +
                              "\n# Task K runs shard K/" + n + " of the study (run_id % " + n +
                              " == K). Resubmit failed tasks with: sbatch --array=K,... " + (dir / "array.sbatch").string() +
                              "\nset -u\nk=${SLURM_ARRAY_TASK_ID}\n\"" + sweep + "\" run \"" + study_path + "\" -o \"" + part("${k}") +
                              "\" --shard \"${k}/" + n + "\" -j \"${SLURM_CPUS_PER_TASK:-1}\" --resume --quiet" +
                              (args.allow_ref_outside ? " --allow-ref-outside" : "") + "\nrc=$?\n"
                              "# 1 = the shard finished with some failed runs (recorded): still a success for the merge\n"
                              "if [ \"$rc\" -le 1 ]; then exit 0; fi\nexit \"$rc\"\n";
    std::string parts;
    for (std::uint64_t k = 0; k < tasks; ++k) parts += " \"" + part(std::to_string(k)) + "\"";
    const std::string merge = header + "#SBATCH --cpus-per-task=1\n#SBATCH --output=" + (dir / "merge.log").string() + "\nset -eu\n\"" +
                              sweep + "\" merge \"" + out.string() + "\"" + parts + " --force\n";
    write_script(dir / "array.sbatch", array);
    write_script(dir / "merge.sbatch", merge);

    std::cout << "sweep: " << plan.run_count() << " runs in " << tasks << " array tasks (about " << (plan.run_count() + tasks - 1) / tasks
              << " runs each); scripts in " << dir.string() << '\n';
    if (args.dry_run) {
        std::cout << "dry run: submit with\n  sbatch --parsable " << (dir / "array.sbatch").string()
                  << "\n  sbatch --parsable --dependency=afterok:<array job id> " << (dir / "merge.sbatch").string() << '\n';
        return;
    }
    const auto a = capture({"sbatch", "--parsable", (dir / "array.sbatch").string()});
    if (a.status != 0) throw InputError("sbatch", "the job array was rejected: " + trim(a.err.empty() ? a.out : a.err));
    const std::string array_id = trim(a.out.substr(0, a.out.find(';')));
    const auto m = capture({"sbatch", "--parsable", "--dependency=afterok:" + array_id, (dir / "merge.sbatch").string()});
    if (m.status != 0) throw InputError("sbatch", "the merge job was rejected: " + trim(m.err.empty() ? m.out : m.err));
    const std::string merge_id = trim(m.out.substr(0, m.out.find(';')));
    std::cout << "array job " << array_id << "\nmerge job " << merge_id << " -> " << out.string() << '\n';
}

}  // namespace

void setup_submit(CLI::App& app, Context& context) {
    auto args = std::make_shared<SubmitArgs>();
    auto* cmd = app.add_subcommand("submit", "run a study on a cluster: a Slurm job array of shards and a dependent merge");
    cmd->add_option("study", args->study, "study file (JSON)")->required();
    cmd->add_flag("--slurm", args->slurm, "submit to Slurm (sbatch)");
    cmd->add_option("--tasks", args->tasks, "array tasks (each runs one shard)")->required();
    cmd->add_option("--partition", args->partition, "Slurm partition");
    cmd->add_option("--time", args->time, "time limit per task (Slurm format, e.g. 02:00:00)");
    cmd->add_option("--cpus-per-task", args->cpus_per_task, "threads of each task")->default_val(1);
    cmd->add_option("-o,--output", args->output, "merged results file (default: the study's \"output\")");
    cmd->add_flag("--dry-run", args->dry_run, "write the scripts, submit nothing");
    cmd->add_flag("--allow-ref-outside", args->allow_ref_outside, "let $ref read files outside the study's folder");
    cmd->callback([args, &context] { submit(*args, context); });
}

}  // namespace sweep::cli
