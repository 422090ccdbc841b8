// Runs a program with an argument vector (no shell: nothing in argv is ever parsed or expanded)
// and collects what it writes to stdout and stderr.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sweep::cli {

struct Captured {
    int status = 0;  // exit status; 128 + N when killed by signal N; 127 when it could not start
    std::string out, err;
};

// argv[0] is looked up on PATH; `cwd`, when not empty, is the child's working directory. A program
// that cannot start (not found, cwd missing) gives status 127 and the reason in `err`.
Captured capture(const std::vector<std::string>& argv, const std::filesystem::path& cwd = {});

}  // namespace sweep::cli
