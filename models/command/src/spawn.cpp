// posix_spawn with POSIX_SPAWN_SETPGROUP: the child leads a new process group, so a timeout kills
// it and everything it started (kill(-pgid)), and Ctrl-C in sweep's terminal does not reach it
// (the run in progress finishes, as with any model). The wait uses a pidfd (poll with a timeout);
// the group is killed while the leader is still a zombie, so its id cannot have been reused.
#include "spawn.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

namespace sweep::models::command {
namespace {

class FileActions {
public:
    FileActions() { ::posix_spawn_file_actions_init(&actions_); }
    FileActions(const FileActions&) = delete;
    FileActions& operator=(const FileActions&) = delete;
    ~FileActions() { ::posix_spawn_file_actions_destroy(&actions_); }
    posix_spawn_file_actions_t* get() { return &actions_; }

private:
    posix_spawn_file_actions_t actions_{};
};

class SpawnAttributes {
public:
    // A new process group, default signal dispositions and an empty mask (nothing sweep blocked).
    SpawnAttributes() {
        ::posix_spawnattr_init(&attr_);
        sigset_t none, all;
        sigemptyset(&none);
        sigfillset(&all);
        ::posix_spawnattr_setsigmask(&attr_, &none);
        ::posix_spawnattr_setsigdefault(&attr_, &all);
        ::posix_spawnattr_setpgroup(&attr_, 0);
        ::posix_spawnattr_setflags(&attr_, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
    }
    SpawnAttributes(const SpawnAttributes&) = delete;
    SpawnAttributes& operator=(const SpawnAttributes&) = delete;
    ~SpawnAttributes() { ::posix_spawnattr_destroy(&attr_); }
    posix_spawnattr_t* get() { return &attr_; }

private:
    posix_spawnattr_t attr_{};
};

class PidFd {
public:
    explicit PidFd(pid_t pid) : fd_(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0))) {}
    PidFd(const PidFd&) = delete;
    PidFd& operator=(const PidFd&) = delete;
    ~PidFd() {
        if (fd_ >= 0) ::close(fd_);
    }
    int get() const { return fd_; }

private:
    int fd_;
};

bool exited_without_reaping(pid_t pid) {
    siginfo_t info{};
    return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid;
}

// True when the child ended before `deadline` (it is left a zombie, not reaped).
bool wait_until(pid_t pid, std::chrono::steady_clock::time_point deadline) {
    PidFd pidfd(pid);
    while (true) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
        if (pidfd.get() >= 0) {
            pollfd fd{pidfd.get(), POLLIN, 0};
            const int ms = left.count() <= 0 ? 0 : static_cast<int>(std::min<long long>(left.count() + 1, 60'000));
            const int ready = ::poll(&fd, 1, ms);
            if (ready > 0) return true;
            if (ready < 0 && errno != EINTR) return exited_without_reaping(pid);
        } else {
            if (exited_without_reaping(pid)) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));  // no pidfd (kernel < 5.3)
        }
        if (std::chrono::steady_clock::now() >= deadline) return exited_without_reaping(pid);
    }
}

int reap(pid_t pid) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    return status;
}

}  // namespace

SpawnResult spawn_and_wait(const SpawnRequest& request) {
    std::vector<char*> args, env;
    for (const auto& a : request.argv) args.push_back(const_cast<char*>(a.c_str()));  // exec does not write them
    args.push_back(nullptr);
    for (const auto& e : request.env) env.push_back(const_cast<char*>(e.c_str()));
    env.push_back(nullptr);

    FileActions actions;
    ::posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    ::posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, request.stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, request.stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::posix_spawn_file_actions_addclosefrom_np(actions.get(), 3);  // HDF5 files, pipes of other runs
    ::posix_spawn_file_actions_addchdir_np(actions.get(), request.cwd.c_str());
    SpawnAttributes attributes;

    SpawnResult result;
    pid_t pid = 0;
    const int failed = ::posix_spawn(&pid, request.program.c_str(), actions.get(), attributes.get(), args.data(), env.data());
    if (failed != 0) {
        result.error = "cannot start " + request.program + ": " + std::strerror(failed);
        return result;
    }
    const bool ended = wait_until(pid, request.deadline);
    ::kill(-pid, SIGKILL);  // the group: what the program left running, or all of it on a timeout
    const int status = reap(pid);
    if (!ended) {
        result.end = SpawnResult::End::timed_out;
    } else if (WIFSIGNALED(status)) {
        result.end = SpawnResult::End::signaled;
        result.code = WTERMSIG(status);
    } else {
        result.end = SpawnResult::End::exited;
        result.code = WEXITSTATUS(status);
    }
    return result;
}

}  // namespace sweep::models::command
