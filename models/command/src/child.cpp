#include "child.hpp"

#include <cstdlib>
#include <map>
#include <stdexcept>

#include <unistd.h>

extern char** environ;

namespace sweep::models::command {
namespace {

constexpr const char* minimal_path = "/usr/local/bin:/usr/bin:/bin";

bool executable(const std::filesystem::path& file) {
    std::error_code ignored;
    return std::filesystem::is_regular_file(file, ignored) && ::access(file.c_str(), X_OK) == 0;
}

}  // namespace

std::vector<std::string> child_environment(const CommandSpec& spec, const Lookup& lookup) {
    std::map<std::string, std::string> env;
    if (spec.inherit_env) {
        for (char** e = environ; *e; ++e) {
            const std::string entry(*e);
            const auto eq = entry.find('=');
            if (eq != std::string::npos) env[entry.substr(0, eq)] = entry.substr(eq + 1);
        }
    } else {
        env["PATH"] = minimal_path;
        const char* home = std::getenv("HOME");
        env["HOME"] = home ? home : "/";
        env["LANG"] = "C.UTF-8";
    }
    for (const auto& [key, value] : spec.env) env[key] = render(value, lookup);
    std::vector<std::string> out;
    for (const auto& [key, value] : env) out.push_back(key + "=" + value);
    return out;
}

std::string resolve_program(const std::string& name, const std::vector<std::string>& environment, const std::filesystem::path& study_dir) {
    if (name.find('/') != std::string::npos) {
        const std::filesystem::path path = std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : study_dir / name;
        if (!executable(path)) throw std::invalid_argument("program " + path.string() + " is not an executable file");
        return path.lexically_normal().string();
    }
    std::string search = minimal_path;
    for (const auto& e : environment) {
        if (e.rfind("PATH=", 0) == 0) search = e.substr(5);
    }
    std::size_t start = 0;
    while (start <= search.size()) {
        const auto colon = search.find(':', start);
        const std::string dir = search.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
        if (!dir.empty() && executable(std::filesystem::path(dir) / name)) return (std::filesystem::path(dir) / name).string();
        if (colon == std::string::npos) break;
        start = colon + 1;
    }
    throw std::invalid_argument("program \"" + name + "\" is not on the child's PATH (" + search + ")");
}

std::vector<std::string> child_argv(const CommandSpec& spec, const Lookup& lookup) {
    if (spec.shell) return {"/bin/sh", "-c", render(spec.argv.front(), lookup)};
    std::vector<std::string> argv;
    for (const auto& a : spec.argv) argv.push_back(render(a, lookup));
    return argv;
}

}  // namespace sweep::models::command
