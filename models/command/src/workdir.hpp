// A run's own work folder: created empty, removed when the run succeeded, kept when it failed (or
// always, with SWEEP_KEEP_WORKDIRS=1) so the user can look at what the program saw and wrote.
#pragma once

#include <filesystem>
#include <string>

namespace sweep::models::command {

class WorkDir {
public:
    // Under $SWEEP_COMMAND_WORKDIRS, else <temp>/sweep-command-<uid>; named by `stem` (a hash of
    // the run's input, so a kept folder's name is the same whatever the thread count), with "-2",
    // "-3", ... when a folder of that name exists. Throws std::runtime_error naming the folder.
    explicit WorkDir(const std::string& stem);
    WorkDir(const WorkDir&) = delete;
    WorkDir& operator=(const WorkDir&) = delete;
    ~WorkDir();

    const std::filesystem::path& path() const noexcept { return path_; }
    void keep() noexcept { keep_ = true; }
    bool kept() const noexcept { return keep_; }

private:
    std::filesystem::path path_;
    bool keep_ = false;
};

}  // namespace sweep::models::command
