// The lock a writer of an output holds while it works on it (sweep run, sweep merge): OUT.lock
// beside the output, flock()ed, holding one JSON line with the holder's pid, host, boot and start
// time. Taken before anything of the output (the file, its journal) is looked at or touched.
//
// The kernel releases a flock when its holder dies, so a lock file left by a killed process on
// this host is taken over at once. A record from another host is refused: whether flocks reach
// across hosts depends on the file system, and sweep cannot see that host's processes; the message
// says how to recover. Where the file system has no flock, the record's pid is checked instead.
#pragma once

#include <filesystem>

namespace sweep {

class OutputLock {
public:
    // Throws FileInputError naming the output and the holder (pid, host, start time) when held.
    explicit OutputLock(const std::filesystem::path& out);
    ~OutputLock();  // removes the lock file, then releases it
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

    static std::filesystem::path path_for(const std::filesystem::path& out);  // OUT.lock

private:
    std::filesystem::path path_;
    int fd_ = -1;
};

}  // namespace sweep
