// A scratch file the assembler copies the parts' cells into, uncompressed, one part after the
// other: each part is then opened once, whatever the number of parts, and the second pass reads
// any part's rows back with pread into buffers of a fixed size. The cells live in the page cache
// or on disk, not in the process.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace sweep {

class Spool {
public:
    explicit Spool(std::filesystem::path path);  // creates the file and unlinks it at once
    ~Spool();
    Spool(const Spool&) = delete;
    Spool& operator=(const Spool&) = delete;

    // Appends `bytes` and returns the offset they start at.
    std::uint64_t append(const void* data, std::uint64_t bytes);
    void read(std::uint64_t offset, void* out, std::uint64_t bytes) const;
    std::uint64_t size() const noexcept { return size_; }

private:
    std::filesystem::path path_;
    int fd_ = -1;
    std::uint64_t size_ = 0;
};

}  // namespace sweep
