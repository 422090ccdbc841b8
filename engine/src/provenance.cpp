#include "sweep/provenance.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>

#include <pwd.h>
#include <unistd.h>

namespace sweep {

std::string utc_now_iso8601() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buffer;
}

nlohmann::json build_provenance() {
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    std::string user = "unknown";
    if (const auto* pw = getpwuid(geteuid())) user = pw->pw_name;
    else if (const char* env = std::getenv("USER")) user = env;
    return {
        {"sweep_version", build::version()},
        {"git_commit", build::git_commit()},
        {"git_dirty", build::git_dirty() ? 1 : 0},
        {"compiler", build::compiler()},
        {"build_type", build::build_type()},
        {"cxx_flags", build::cxx_flags()},
        {"eigen_version", build::eigen_version()},
        {"tbb_version", build::tbb_version()},
        {"hdf5_version", build::hdf5_version()},
        {"nlohmann_json_version", build::nlohmann_json_version()},
        {"cli11_version", build::cli11_version()},
        {"host", host},
        {"user", user},
    };
}

}  // namespace sweep
