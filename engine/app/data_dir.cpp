#include "data_dir.hpp"

#include <system_error>

namespace sweep::cli {

std::filesystem::path python_dir() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto installed = (exe.parent_path() / SWEEP_INSTALLED_PYTHON_DIR).lexically_normal();
        if (std::filesystem::is_regular_file(installed / "plot.py", ec)) return installed;
    }
    return std::filesystem::path(SWEEP_SOURCE_DIR) / "scripts";
}

}  // namespace sweep::cli
