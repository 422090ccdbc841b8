// Compresses whole chunks of numeric /runs columns on a helper thread while the caller goes on
// reading the parts, then stores them with H5Dwrite_chunk (HDF5 itself stays on the caller's
// thread: the library is not thread-safe). The bytes are those of HDF5's own shuffle and deflate
// filters, so a reader sees no difference; at -j2 the compression no longer adds to the serial
// time of writing the results file.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "h5.hpp"

namespace sweep::h5 {

// The bytes HDF5's shuffle and deflate filters make of these doubles (as one chunk).
std::uint64_t filtered_size(const std::vector<double>& values);

class ChunkCompressor {
public:
    ChunkCompressor();
    ~ChunkCompressor();  // stops the helper; chunks not yet written are dropped (an error unwinds)
    ChunkCompressor(const ChunkCompressor&) = delete;
    ChunkCompressor& operator=(const ChunkCompressor&) = delete;

    // Rows [first, first + count) of a column made by create_column(..., compress = true). A range
    // that is not exactly one chunk is written at once with write_rows instead.
    void write(hid_t dataset, Type type, std::uint64_t first, std::uint64_t count, const void* data, const std::string& what);
    // Stores every chunk still queued (call before the datasets are closed).
    void finish();

private:
    struct Job;
    void work();
    void store_front(std::unique_lock<std::mutex>& lock);

    std::mutex mutex_;
    std::condition_variable queued_, done_;
    std::deque<std::shared_ptr<Job>> jobs_;  // in submission order; the helper compresses front to back
    bool stop_ = false;
    std::thread helper_;
};

}  // namespace sweep::h5
