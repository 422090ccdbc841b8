#include "workdir.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

namespace sweep::models::command {
namespace {

bool keep_all() {
    const char* value = std::getenv("SWEEP_KEEP_WORKDIRS");
    return value && *value && std::string(value) != "0";
}

std::filesystem::path root() {
    if (const char* dir = std::getenv("SWEEP_COMMAND_WORKDIRS"); dir && *dir) return dir;
    return std::filesystem::temp_directory_path() / ("sweep-command-" + std::to_string(::getuid()));
}

}  // namespace

WorkDir::WorkDir(const std::string& stem) : keep_(keep_all()) {
    const auto parent = root();
    if (::mkdir(parent.c_str(), 0700) != 0 && errno != EEXIST) {
        throw std::runtime_error("cannot create the work folder root " + parent.string() + ": " + std::strerror(errno));
    }
    for (int n = 1;; ++n) {
        auto candidate = parent / (n == 1 ? stem : stem + "-" + std::to_string(n));
        if (::mkdir(candidate.c_str(), 0700) == 0) {
            path_ = std::move(candidate);
            return;
        }
        if (errno != EEXIST || n == 1000) {
            throw std::runtime_error("cannot create the work folder " + candidate.string() + ": " + std::strerror(errno));
        }
    }
}

WorkDir::~WorkDir() {
    if (keep_ || path_.empty()) return;
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

}  // namespace sweep::models::command
