#include "sweep/output_lock.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "sweep/error.hpp"
#include "sweep/output_path.hpp"
#include "sweep/provenance.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

struct Holder {
    long pid = -1;
    std::string host, boot_id, started_utc;
    bool recorded() const { return pid > 0; }
};

std::string this_host() {
    char host[256] = "unknown";
    ::gethostname(host, sizeof host - 1);
    return host;
}

std::string this_boot() {
    std::ifstream in("/proc/sys/kernel/random/boot_id");
    std::string id;
    std::getline(in, id);
    return id;
}

Holder read_holder(int fd) {
    char buffer[4096];
    const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
    Holder h;
    if (n <= 0) return h;
    try {
        const auto record = nlohmann::json::parse(std::string(buffer, static_cast<std::size_t>(n)));
        h.pid = record.value("pid", -1L);
        h.host = record.value("host", std::string());
        h.boot_id = record.value("boot_id", std::string());
        h.started_utc = record.value("started_utc", std::string());
    } catch (const nlohmann::json::exception&) {
        h.pid = -1;  // half written, or not ours: no holder on record
    }
    return h;
}

// The holder writes its record just after taking the flock: give it a moment.
Holder wait_for_record(int fd) {
    Holder h = read_holder(fd);
    for (int i = 0; i < 50 && !h.recorded(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        h = read_holder(fd);
    }
    return h;
}

void write_holder(int fd, const fs::path& path) {
    const nlohmann::json record = {{"pid", static_cast<long>(::getpid())},
                                   {"host", this_host()},
                                   {"boot_id", this_boot()},
                                   {"started_utc", utc_now_iso8601()}};
    const std::string text = record.dump() + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
        throw OutputError(path.string() + ": cannot write the lock file: " + std::strerror(errno));
    }
}

// Whether the open file is still the one at `path` (a holder removes the file as it lets go).
bool same_file(int fd, const fs::path& path) {
    struct stat open_st {}, path_st {};
    return ::fstat(fd, &open_st) == 0 && ::lstat(path.c_str(), &path_st) == 0 && open_st.st_dev == path_st.st_dev &&
           open_st.st_ino == path_st.st_ino;
}

std::string describe(const Holder& h) {
    std::string text = "pid " + std::to_string(h.pid) + " on host " + h.host;
    if (h.host == this_host() && !process_alive(h.pid)) text += " (gone: a process it started holds the lock)";
    return text + ", started " + h.started_utc;
}

[[noreturn]] void busy(const fs::path& out, const fs::path& lock, const Holder& h) {
    throw FileInputError(out.string(), "", "another sweep process is writing this output" + (h.recorded() ? ": " + describe(h) : std::string()) +
                                               " (lock file " + lock.string() + "); wait for it to finish or stop it, then rerun");
}

[[noreturn]] void held_elsewhere(const fs::path& out, const fs::path& lock, const Holder& h) {
    throw FileInputError(out.string(), "", "locked by " + describe(h) + " (lock file " + lock.string() +
                                               "); sweep cannot see the processes of another host: if that one no longer runs, delete " +
                                               lock.string() + " and rerun");
}

bool flock_unsupported(int err) { return err == ENOLCK || err == EOPNOTSUPP || err == ENOSYS || err == EINVAL; }

}  // namespace

fs::path OutputLock::path_for(const fs::path& out) {
    fs::path lock = out;
    lock += ".lock";
    return lock;
}

OutputLock::OutputLock(const fs::path& out) : path_(path_for(out)) {
    for (int attempt = 0;; ++attempt) {
        const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
        if (fd < 0) throw FileInputError(path_.string(), "", std::string("cannot create the output's lock file: ") + std::strerror(errno));
        bool flocked = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
        if (!flocked) {
            const int err = errno;
            if (!flock_unsupported(err)) {
                const Holder h = err == EWOULDBLOCK ? wait_for_record(fd) : Holder{};
                ::close(fd);
                if (err == EWOULDBLOCK) busy(out, path_, h);
                throw FileInputError(path_.string(), "", std::string("cannot lock the output: ") + std::strerror(err));
            }
        }
        if (!same_file(fd, path_)) {  // its holder let go and removed it between our open and flock
            ::close(fd);
            if (attempt < 100) continue;
            throw FileInputError(path_.string(), "", "the lock file keeps being replaced: another process is using it");
        }
        const Holder h = read_holder(fd);
        if (h.recorded() && h.host != this_host()) {
            ::close(fd);
            held_elsewhere(out, path_, h);
        }
        if (h.recorded() && !flocked && h.boot_id == this_boot() && process_alive(h.pid)) {
            ::close(fd);
            busy(out, path_, h);
        }
        // Anything else on record is a holder of this host that died: its lock is taken over.
        try {
            write_holder(fd, path_);
        } catch (...) {
            ::close(fd);
            throw;
        }
        fd_ = fd;
        return;
    }
}

OutputLock::~OutputLock() {
    if (fd_ < 0) return;
    if (same_file(fd_, path_)) ::unlink(path_.c_str());
    ::close(fd_);
}

}  // namespace sweep
