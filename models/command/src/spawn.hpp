// Starts one program in its own process group and waits for it until a deadline, then kills the
// whole group. stdin is /dev/null, stdout and stderr go to files, no descriptor of sweep leaks.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace sweep::models::command {

struct SpawnRequest {
    std::string program;            // the file to execute (a path: no PATH search here)
    std::vector<std::string> argv;  // argv[0] included
    std::vector<std::string> env;   // "NAME=value", the child's whole environment
    std::filesystem::path cwd;
    std::filesystem::path stdout_file;
    std::filesystem::path stderr_file;
    std::chrono::steady_clock::time_point deadline;
};

struct SpawnResult {
    enum class End { exited, signaled, timed_out, not_started };
    End end = End::not_started;
    int code = 0;       // the exit status, or the signal number
    std::string error;  // why it did not start
};

SpawnResult spawn_and_wait(const SpawnRequest& request);

}  // namespace sweep::models::command
