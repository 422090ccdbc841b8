// Where a command writes a file, checked before any work, and how it is written: under a temporary
// name beside it, renamed over it at the end (a reader never sees half a file, a kill never leaves
// a truncated one). Shared by run, merge, export, import and the models' commands.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace sweep {

// A file the command reads, and what it is to the command ("the study file", "a part being merged").
struct CommandInput {
    std::filesystem::path path;
    std::string role;
};

// Refuses (FileInputError naming `out` and why) an output that is one of `inputs` (same inode or
// same canonical path), a device, a FIFO, a socket, a directory, a symbolic link to somewhere out
// of its own folder, or whose folder is not a folder. A link inside its folder stands for its
// target: the returned path is the one to write (else `out` itself).
std::filesystem::path check_output_path(const std::filesystem::path& out, const std::vector<CommandInput>& inputs);

// PATH.tmp-PID-N: the temporary name a file is written under before it is renamed to PATH.
std::filesystem::path temporary_path(const std::filesystem::path& path);

// Removes what killed sweep processes left beside `out`: OUT.tmp-PID-N files and OUT.partial.done-PID
// folders whose PID is not a live process on this host. Nothing else is touched.
void remove_stale_temporaries(const std::filesystem::path& out);

// Whether `pid` is a live process on this host.
bool process_alive(long pid);

// A text file written to temporary_path(path) and renamed over `path` by commit().
class ReplacingFile {
public:
    explicit ReplacingFile(std::filesystem::path path);
    ~ReplacingFile();  // removes the temporary file unless committed
    ReplacingFile(const ReplacingFile&) = delete;
    ReplacingFile& operator=(const ReplacingFile&) = delete;

    std::ostream& stream() { return out_; }
    void commit();  // flush, fsync, rename over the path; throws OutputError naming it

private:
    std::filesystem::path path_, temp_;
    std::ofstream out_;
    bool committed_ = false;
};

void write_file_replacing(const std::filesystem::path& path, const std::string& text);

}  // namespace sweep
