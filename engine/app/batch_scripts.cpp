#include "batch_scripts.hpp"

#include "shell_quote.hpp"

namespace sweep::cli {

namespace {

std::string directives(const BatchJob& job) {
    std::string text = "#!/bin/bash\n#SBATCH --job-name=" + job.job_name + "\n";
    if (!job.partition.empty()) text += "#SBATCH --partition=" + job.partition + "\n";
    if (!job.time.empty()) text += "#SBATCH --time=" + job.time + "\n";
    if (!job.account.empty()) text += "#SBATCH --account=" + job.account + "\n";
    if (!job.qos.empty()) text += "#SBATCH --qos=" + job.qos + "\n";
    if (!job.memory.empty()) text += "#SBATCH --mem=" + job.memory + "\n";
    for (const auto& option : job.sbatch_options) text += "#SBATCH " + option + "\n";
    return text;
}

std::string assign(const std::string& variable, const std::string& value) { return variable + "=" + shell_quote(value) + "\n"; }

// A bash array of words, each single-quoted: more=('--set' 'a=1')
std::string words(const std::string& variable, const std::vector<std::string>& values) {
    if (values.empty()) return "";
    std::string text = variable + "=(";
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0) text += ' ';
        text += shell_quote(values[i]);
    }
    return text + ")\n";
}

}  // namespace

std::string part_file_name(std::uint64_t k, std::uint64_t shards) {
    return "part-" + std::to_string(k) + "-of-" + std::to_string(shards) + ".h5";
}

namespace {

std::string one_shard_script(const BatchJob& job) {
    const std::string n = std::to_string(job.shards);
    return directives(job) + "#SBATCH --array=0-" + std::to_string(job.tasks - 1) + "\n#SBATCH --cpus-per-task=" +
           std::to_string(job.cpus_per_task) +
           "\n#SBATCH --output=task-%a.log\n"
           "# Written by sweep submit. Task K runs shard K/" +
           n + " of the study (run_id % " + n + " == K) into\n# part-K-of-" + n +
           ".h5 and logs to task-K.log, both in this script's folder: the job's working directory\n"
           "# when submitted from there. Resubmit failed tasks from this folder with\n"
           "# sbatch --array=K,... array.sbatch\n"
           "set -u\n" +
           assign("sweep", job.sweep) + assign("study", job.study) + assign("parts", job.scripts) + words("more", job.run_arguments) +
           "k=${SLURM_ARRAY_TASK_ID}\n"
           "\"$sweep\" run \"$study\" -o \"$parts/part-$k-of-" +
           n + ".h5\" --shard \"$k/" + n + "\" -j \"${SLURM_CPUS_PER_TASK:-1}\" --resume --quiet" +
           (job.allow_ref_outside ? " --allow-ref-outside" : "") + (job.run_arguments.empty() ? "" : " \"${more[@]}\"") +
           "\nrc=$?\n"
           "# 1 = the shard finished with some failed runs (recorded): still a success for the merge\n"
           "if [ \"$rc\" -le 1 ]; then exit 0; fi\nexit \"$rc\"\n";
}

// More shards than array tasks (MaxArraySize): each task runs its shards in turn. A failed shard
// does not stop the others; the task fails, and its log names the line that resubmits it.
std::string several_shards_script(const BatchJob& job) {
    const std::string n = std::to_string(job.shards), t = std::to_string(job.tasks);
    return directives(job) + "#SBATCH --array=0-" + std::to_string(job.tasks - 1) + "\n#SBATCH --cpus-per-task=" +
           std::to_string(job.cpus_per_task) +
           "\n#SBATCH --output=task-%a.log\n"
           "# Written by sweep submit. The study is cut into " + n + " shards (shard K: run_id % " + n + " == K), more than\n"
           "# the cluster's MaxArraySize lets one array hold: task T runs shards T, T+" + t + ", T+" + std::to_string(2 * job.tasks) +
           ", ... in turn into\n# part-K-of-" + n + ".h5 and logs to task-T.log, all in this script's folder: the job's working\n"
           "# directory when submitted from there. Shard K is task K % " + t + "; resubmit failed tasks from this folder\n"
           "# with sbatch --array=T,... array.sbatch (their finished shards are kept: --resume)\n"
           "set -u\n" +
           assign("sweep", job.sweep) + assign("study", job.study) + assign("parts", job.scripts) + words("more", job.run_arguments) +
           "status=0\nk=${SLURM_ARRAY_TASK_ID}\n"
           "while [ \"$k\" -lt " + n + " ]; do\n"
           "    \"$sweep\" run \"$study\" -o \"$parts/part-$k-of-" + n + ".h5\" --shard \"$k/" + n +
           "\" -j \"${SLURM_CPUS_PER_TASK:-1}\" --resume --quiet" + (job.allow_ref_outside ? " --allow-ref-outside" : "") +
           (job.run_arguments.empty() ? "" : " \"${more[@]}\"") + "\n    rc=$?\n"
           "    # 1 = the shard finished with some failed runs (recorded): still a success for the merge\n"
           "    if [ \"$rc\" -gt 1 ]; then\n"
           "        echo \"sweep: shard $k/" + n + " failed (exit $rc); resubmit from this folder with: sbatch --array=${SLURM_ARRAY_TASK_ID} array.sbatch\" >&2\n"
           "        status=$rc\n"
           "    fi\n"
           "    k=$((k + " + t + "))\n"
           "done\n"
           "exit \"$status\"\n";
}

}  // namespace

std::string array_script(const BatchJob& job) { return job.shards > job.tasks ? several_shards_script(job) : one_shard_script(job); }

std::string merge_script(const BatchJob& job) {
    return directives(job) +
           "#SBATCH --cpus-per-task=1\n#SBATCH --output=merge.log\n"
           "# Written by sweep submit. Merges the array's parts (named in parts.list) into the results file\n"
           "# and logs to merge.log in this script's folder: the job's working directory when submitted from\n"
           "# there. Resubmit from this folder with sbatch merge.sbatch\n"
           "set -eu\n" +
           assign("sweep", job.sweep) + assign("parts", job.scripts) + assign("out", job.output) +
           "\"$sweep\" merge \"$out\" \"@$parts/parts.list\" --force\n";
}

std::string parts_list(const BatchJob& job) {
    std::string text;
    for (std::uint64_t k = 0; k < job.shards; ++k) text += part_file_name(k, job.shards) + "\n";
    return text;
}

}  // namespace sweep::cli
