// The text of the two Slurm batch scripts of `sweep submit`: the job array (task K runs shard K/N,
// or shards K, K + T, ... when there are more shards than the cluster allows array tasks) and the
// merge job. Pure functions of their input, so tests can read the exact text.
//
// What data may steer the scripts: nothing. Paths (the binary, the study, the parts folder, the
// merged file) appear once each, single-quoted for bash (shell_quote), in variable assignments
// after the first command: sbatch stops reading #SBATCH lines there, so a newline in a path cannot
// start a directive, and the commands use only "$variables". The #SBATCH lines carry only values
// checked by slurm_options.hpp and constant relative log names (task-%a.log, merge.log), which
// Slurm resolves against the job's working directory: sbatch is started in the scripts folder.
// Comments carry no data.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sweep::cli {

struct BatchJob {
    std::string job_name;   // from slurm_job_name
    std::string partition;  // checked, or empty
    std::string time;       // checked, or empty
    std::string account;    // checked, or empty
    std::string qos;        // checked, or empty
    std::string memory;     // checked, or empty (--mem)
    std::vector<std::string> sbatch_options;  // checked (--sbatch-option): one #SBATCH line each, on both jobs
    unsigned cpus_per_task = 1;
    std::uint64_t tasks = 1;   // array tasks: at most the cluster's MaxArraySize
    std::uint64_t shards = 1;  // >= tasks: task T runs shards T, T + tasks, ... in turn
    std::string sweep;     // absolute path of the sweep binary
    std::string study;     // absolute path of the study file
    std::string scripts;   // absolute path of the scripts folder (the parts go there too)
    std::string output;    // absolute path of the merged results file
    bool allow_ref_outside = false;
    // more words for each task's `sweep run` (--set, --axis, --reuse with absolute paths), quoted in a bash array
    std::vector<std::string> run_arguments;
};

// "part-K-of-N.h5": shard K's results file in the scripts folder.
std::string part_file_name(std::uint64_t k, std::uint64_t tasks);

std::string array_script(const BatchJob& job);
std::string merge_script(const BatchJob& job);
// parts.list beside the scripts: every part's file name, one a line (`sweep merge @LIST` reads
// names relative to the list's folder), so the merge's command line stays short for 10^4 parts.
std::string parts_list(const BatchJob& job);

}  // namespace sweep::cli
