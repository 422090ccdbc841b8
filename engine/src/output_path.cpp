#include "sweep/output_path.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sweep/error.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> temp_counter{0};

fs::path folder_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

bool is_under(const fs::path& path, const fs::path& folder) {
    const auto rel = path.lexically_relative(folder);
    return !rel.empty() && *rel.begin() != "..";
}

// What a non-regular file is, in words ("" for a regular file).
std::string kind_of(const struct stat& st) {
    if (S_ISREG(st.st_mode)) return "";
    if (S_ISDIR(st.st_mode)) return "is a directory (expected a file name)";
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device, not a regular file: refusing to replace it";
    if (S_ISFIFO(st.st_mode)) return "is a named pipe (FIFO), not a regular file: refusing to replace it";
    if (S_ISSOCK(st.st_mode)) return "is a socket, not a regular file: refusing to replace it";
    return "is not a regular file: refusing to replace it";
}

// The target a symbolic link stands for (followed link by link: it may not exist yet), refused
// when it is out of the link's folder.
fs::path follow_link(const fs::path& out) {
    const fs::path folder = fs::weakly_canonical(fs::absolute(folder_of(out)));
    fs::path target = fs::absolute(out);
    struct stat st {};
    for (int hops = 0; hops < 40 && ::lstat(target.c_str(), &st) == 0 && S_ISLNK(st.st_mode); ++hops) {
        const fs::path next = fs::read_symlink(target);
        target = next.is_absolute() ? next : target.parent_path() / next;
    }
    target = fs::weakly_canonical(target);
    if (!is_under(target, folder)) {
        throw FileInputError(out.string(), "", "is a symbolic link to " + fs::read_symlink(out).string() +
                                                   ", outside the output's folder: refusing to write through it "
                                                   "(remove the link or name another output)");
    }
    return target;
}

// A decimal number filling all of `text` (a pid, a counter), or -1.
long whole_number(std::string_view text) {
    if (text.empty() || text.size() > 18) return -1;
    long value = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return -1;
        value = value * 10 + (c - '0');
    }
    return value;
}

// The pid in "PID-N" (a temporary file's suffix), or -1.
long pid_of_temporary(std::string_view suffix) {
    const auto dash = suffix.find('-');
    if (dash == std::string_view::npos || whole_number(suffix.substr(dash + 1)) < 0) return -1;
    return whole_number(suffix.substr(0, dash));
}

void fsync_path(const fs::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

}  // namespace

fs::path check_output_path(const fs::path& out, const std::vector<CommandInput>& inputs) {
    fs::path target = out;
    struct stat st {};
    if (::lstat(out.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) target = follow_link(out);
    const fs::path folder = folder_of(target);
    std::error_code ec;
    if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) {
        throw FileInputError(out.string(), "", "its folder " + folder.string() + " is not a directory");
    }
    const bool exists = ::stat(target.c_str(), &st) == 0;
    if (exists) {
        if (const auto kind = kind_of(st); !kind.empty()) throw FileInputError(out.string(), "", kind);
    }
    std::error_code out_ec;
    const fs::path canonical = fs::weakly_canonical(fs::absolute(target), out_ec);
    for (const auto& input : inputs) {
        struct stat in {};
        const bool same_inode = exists && ::stat(input.path.c_str(), &in) == 0 && in.st_dev == st.st_dev && in.st_ino == st.st_ino;
        std::error_code in_ec;
        const fs::path input_canonical = fs::weakly_canonical(fs::absolute(input.path), in_ec);
        const bool same_path = !out_ec && !in_ec && input_canonical == canonical;
        if (same_inode || same_path) {
            throw FileInputError(out.string(), "", "is also " + input.role + " (" + input.path.string() +
                                                       "): an output must not overwrite an input");
        }
    }
    return target;
}

fs::path temporary_path(const fs::path& path) {
    fs::path temp = path;
    temp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(temp_counter++);
    return temp;
}

bool process_alive(long pid) {
    if (pid <= 0) return false;
    if (pid == static_cast<long>(::getpid())) return true;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

void remove_stale_temporaries(const fs::path& out) {
    const std::string name = out.filename().string();
    const std::string temp_prefix = name + ".tmp-", done_prefix = name + ".partial.done-";
    std::error_code ec;
    for (fs::directory_iterator it(folder_of(out), ec), end; !ec && it != end; it.increment(ec)) {
        const std::string entry = it->path().filename().string();
        long pid = -1;
        if (entry.rfind(temp_prefix, 0) == 0) pid = pid_of_temporary(std::string_view(entry).substr(temp_prefix.size()));
        else if (entry.rfind(done_prefix, 0) == 0) pid = whole_number(std::string_view(entry).substr(done_prefix.size()));
        if (pid < 0 || process_alive(pid)) continue;
        std::error_code ignored;
        fs::remove_all(it->path(), ignored);
    }
}

ReplacingFile::ReplacingFile(fs::path path) : path_(std::move(path)), temp_(temporary_path(path_)) {
    // Created here, exclusively and not through a link, before the stream opens it.
    const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw OutputError(path_.string() + ": cannot create a temporary file beside it: " + std::strerror(errno));
    ::close(fd);
    out_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw OutputError(path_.string() + ": cannot write a temporary file beside it");
}

ReplacingFile::~ReplacingFile() {
    if (committed_) return;
    out_.close();
    std::error_code ec;
    fs::remove(temp_, ec);
}

void ReplacingFile::commit() {
    out_.flush();
    out_.close();
    if (!out_) throw OutputError(path_.string() + ": cannot write the file");
    fsync_path(temp_);
    std::error_code ec;
    fs::rename(temp_, path_, ec);
    if (ec) throw OutputError(path_.string() + ": cannot move the finished file into place: " + ec.message());
    fsync_path(folder_of(path_));
    committed_ = true;
}

void write_file_replacing(const fs::path& path, const std::string& text) {
    ReplacingFile file(path);
    file.stream() << text;
    file.commit();
}

}  // namespace sweep
