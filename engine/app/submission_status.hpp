// `sweep status`: how far a study sent to Slurm by `sweep submit` has got, from what is on disk
// (the merged file, the parts and their journals in the scripts folder, the task logs) and, when
// the array's job id is known and squeue answers, from the queue.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace sweep::cli {

// `path` is the merged file's path (what -o gave sweep submit) or its scripts folder OUT.h5.slurm.
// A merged file: {"file", ..., "merged": true, "runs": {...}}. Else every shard in one of
//   done     its part holds the shard's rows (the parts are written whole, at the shard's end),
//   running  squeue lists its array task, or (squeue unknown) it has a journal and no part yet,
//   stopped  a journal, no part, and squeue no longer lists its task (failed, cancelled, timed out),
//   failed   a part that is not the shard's, or no part but the task's log (the task ended without one),
//   missing  nothing at all (the task never started);
// and the line that resubmits the array tasks of the stopped, failed and missing shards.
nlohmann::json submission_status(const std::filesystem::path& path);

}  // namespace sweep::cli
