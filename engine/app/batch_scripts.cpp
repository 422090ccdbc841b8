#include "batch_scripts.hpp"

#include "shell_quote.hpp"

namespace sweep::cli {

namespace {

std::string directives(const BatchJob& job) {
    std::string text = "#!/bin/bash\n#SBATCH --job-name=" + job.job_name + "\n";
    if (!job.partition.empty()) text += "#SBATCH --partition=" + job.partition + "\n";
    if (!job.time.empty()) text += "#SBATCH --time=" + job.time + "\n";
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

std::string part_file_name(std::uint64_t k, std::uint64_t tasks) {
    return "part-" + std::to_string(k) + "-of-" + std::to_string(tasks) + ".h5";
}

std::string array_script(const BatchJob& job) {
    const std::string n = std::to_string(job.tasks);
    return directives(job) + "#SBATCH --array=0-" + std::to_string(job.tasks - 1) +
           "\n#SBATCH --cpus-per-task=" + std::to_string(job.cpus_per_task) +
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

std::string merge_script(const BatchJob& job) {
    std::string text = directives(job) +
                       "#SBATCH --cpus-per-task=1\n#SBATCH --output=merge.log\n"
                       "# Written by sweep submit. Merges the array's parts into the results file and logs to\n"
                       "# merge.log in this script's folder: the job's working directory when submitted from there.\n"
                       "# Resubmit from this folder with sbatch merge.sbatch\n"
                       "set -eu\n" +
                       assign("sweep", job.sweep) + assign("parts", job.scripts) + assign("out", job.output) +
                       "\"$sweep\" merge \"$out\"";
    for (std::uint64_t k = 0; k < job.tasks; ++k) text += " \"$parts/" + part_file_name(k, job.tasks) + "\"";
    return text + " --force\n";
}

}  // namespace sweep::cli
