#include "spool.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "sweep/error.hpp"

namespace sweep {

namespace {

std::string reason() { return std::strerror(errno); }

}  // namespace

Spool::Spool(std::filesystem::path path) : path_(std::move(path)) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd_ < 0) throw OutputError(path_.string() + ": cannot create the merge's scratch file: " + reason());
    // nameless from now on: nothing is left behind, even by a killed process
    std::error_code ec;
    std::filesystem::remove(path_, ec);
}

Spool::~Spool() {
    if (fd_ >= 0) ::close(fd_);
}

std::uint64_t Spool::append(const void* data, std::uint64_t bytes) {
    const std::uint64_t at = size_;
    const auto* p = static_cast<const char*>(data);
    for (std::uint64_t done = 0; done < bytes;) {
        const ssize_t n = ::pwrite(fd_, p + done, bytes - done, static_cast<off_t>(at + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw OutputError(path_.string() + ": cannot write the merge's scratch file: " + reason());
        done += static_cast<std::uint64_t>(n);
    }
    size_ += bytes;
    return at;
}

void Spool::read(std::uint64_t offset, void* out, std::uint64_t bytes) const {
    auto* p = static_cast<char*>(out);
    for (std::uint64_t done = 0; done < bytes;) {
        const ssize_t n = ::pread(fd_, p + done, bytes - done, static_cast<off_t>(offset + done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw OutputError(path_.string() + ": cannot read the merge's scratch file: " + reason());
        done += static_cast<std::uint64_t>(n);
    }
}

}  // namespace sweep
