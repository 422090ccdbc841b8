// Where a result came from: the build (baked in at build time) and the invocation.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace sweep {

namespace build {
const char* version();
const char* git_commit();
bool git_dirty();
const char* compiler();
const char* build_type();
const char* cxx_flags();
const char* eigen_version();
const char* tbb_version();
const char* hdf5_version();
const char* nlohmann_json_version();
const char* cli11_version();
}  // namespace build

std::string utc_now_iso8601();

// The build and host attributes of /provenance (sweep_version, git_commit, ..., host, user).
// The runner adds command_line, threads, shard, started_utc, finished_utc, wall_s.
nlohmann::json build_provenance();

}  // namespace sweep
