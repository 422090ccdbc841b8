// What `sweep submit` leaves in its scripts folder OUT.h5.slurm besides the scripts: submit.json,
// the shape of the job array (how many shards, how many array tasks) and, once sbatch took them,
// the two job ids. `sweep status` and `sweep merge` read it to name the array tasks to resubmit.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sweep::cli {

struct Submission {
    std::filesystem::path scripts;  // the folder (absolute); the parts are in it too
    std::uint64_t run_count = 0;
    std::uint64_t shards = 1;          // part-K-of-<shards>.h5, K = 0 .. shards - 1
    std::uint64_t tasks = 1;           // array tasks: shard K is task K % tasks
    std::string array_job, merge_job;  // empty on a dry run

    std::filesystem::path part(std::uint64_t shard) const;
    std::filesystem::path output() const;  // the merged file: the folder's name without ".slurm"
};

void write_submission(const Submission& submission);
// The submission whose scripts folder is `scripts`; nothing when the folder has no submit.json.
std::optional<Submission> read_submission(const std::filesystem::path& scripts);

// The array tasks that run these shards, in order, each once.
std::vector<std::uint64_t> tasks_of(const Submission& submission, const std::vector<std::uint64_t>& shards);
// "2,5-7": indices for sbatch --array (and for people), consecutive ones as ranges.
std::string index_list(const std::vector<std::uint64_t>& sorted);
// cd 'FOLDER' && sbatch --array=2,5-7 array.sbatch: pasted into bash from anywhere, it runs those
// tasks again in the folder the logs and parts go to (shell_quote'd: any bytes the path holds).
std::string resubmit_line(const Submission& submission, const std::vector<std::uint64_t>& tasks);

}  // namespace sweep::cli
