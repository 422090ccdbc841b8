#include "chunk_compressor.hpp"

#include <cstring>
#include <limits>

#include <zlib.h>

namespace sweep::h5 {

// Bounded so that a study of many long columns holds at most this many chunks in memory.
inline constexpr std::size_t max_queued_chunks = 8;

struct ChunkCompressor::Job {
    hid_t dataset = -1;
    Type type{};
    std::uint64_t first = 0, count = 0;
    std::vector<unsigned char> raw;         // the whole chunk, padded past the dataset's end
    std::vector<unsigned char> compressed;  // shuffled and deflated, as HDF5's filters make it
    std::size_t element_size = 0;
    std::string what;
    enum class State { queued, compressing, done, failed } state = State::queued;
    bool finished() const { return state == State::done || state == State::failed; }
};

namespace {

// HDF5's shuffle filter (H5Z__filter_shuffle): byte j of element i goes to j * n + i.
std::vector<unsigned char> shuffle(const std::vector<unsigned char>& raw, std::size_t element_size) {
    if (element_size <= 1) return raw;
    const std::size_t n = raw.size() / element_size;
    std::vector<unsigned char> out(raw.size());
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < element_size; ++j) out[j * n + i] = raw[i * element_size + j];
    return out;
}

// HDF5's deflate filter (H5Z__filter_deflate): compress2 into compressBound bytes.
bool deflate(const std::vector<unsigned char>& in, std::vector<unsigned char>& out) {
    uLongf size = compressBound(static_cast<uLong>(in.size()));
    out.resize(size);
    if (compress2(out.data(), &size, in.data(), static_cast<uLong>(in.size()), deflate_level) != Z_OK) return false;
    out.resize(size);
    return true;
}

}  // namespace

std::uint64_t filtered_size(const std::vector<double>& values) {
    if (values.empty()) return 0;  // (memcpy from an empty vector's null data is undefined)
    std::vector<unsigned char> raw(values.size() * sizeof(double)), out;
    std::memcpy(raw.data(), values.data(), raw.size());
    return deflate(shuffle(raw, sizeof(double)), out) ? out.size() : raw.size();
}

ChunkCompressor::ChunkCompressor() : helper_([this] { work(); }) {}

ChunkCompressor::~ChunkCompressor() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    queued_.notify_all();
    helper_.join();
}

void ChunkCompressor::work() {
    std::unique_lock lock(mutex_);
    for (;;) {
        std::shared_ptr<Job> job;
        queued_.wait(lock, [&] {
            for (const auto& j : jobs_)
                if (j->state == Job::State::queued) { job = j; break; }
            return stop_ || job;
        });
        if (stop_) return;
        job->state = Job::State::compressing;
        lock.unlock();
        bool ok = false;
        try {
            ok = deflate(shuffle(job->raw, job->element_size), job->compressed);
        } catch (...) {
            ok = false;  // out of memory: the caller writes the chunk itself
        }
        lock.lock();
        job->state = ok ? Job::State::done : Job::State::failed;
        done_.notify_all();
    }
}

void ChunkCompressor::write(hid_t dataset, Type type, std::uint64_t first, std::uint64_t count, const void* data,
                            const std::string& what) {
    if (count == 0) return;
    Handle dcpl(H5Dget_create_plist(dataset), H5Pclose, what + ": creation properties");
    hsize_t chunk = 0;
    const bool chunked = H5Pget_chunk(dcpl.id(), 1, &chunk) == 1;
    const std::uint64_t extent = length(dataset);
    const bool one_chunk = chunked && chunk > 0 && first % chunk == 0 && count <= chunk && (count == chunk || first + count == extent);
    if (type == Type::str || !one_chunk) {
        write_rows(dataset, type, first, count, data, what);
        return;
    }
    auto job = std::make_shared<Job>();
    job->dataset = dataset;
    job->type = type;
    job->first = first;
    job->count = count;
    job->what = what;
    job->element_size = H5Tget_size(native(type));
    job->raw.assign(chunk * job->element_size, 0);
    std::memcpy(job->raw.data(), data, count * job->element_size);
    if (type == Type::f64) {  // an edge chunk's tail holds the fill value, NaN, as HDF5 writes it
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (std::uint64_t i = count; i < chunk; ++i) std::memcpy(job->raw.data() + i * sizeof(double), &nan, sizeof(double));
    }
    std::unique_lock lock(mutex_);
    jobs_.push_back(std::move(job));
    queued_.notify_one();
    while (!jobs_.empty() && (jobs_.size() > max_queued_chunks || jobs_.front()->finished())) store_front(lock);
}

// Waits for the oldest chunk, then stores it (the lock is released while HDF5 writes).
void ChunkCompressor::store_front(std::unique_lock<std::mutex>& lock) {
    done_.wait(lock, [&] { return jobs_.front()->finished(); });
    std::shared_ptr<Job> job = jobs_.front();
    jobs_.pop_front();
    lock.unlock();
    if (job->state == Job::State::done) {
        hsize_t offset[1] = {job->first};
        check(H5Dwrite_chunk(job->dataset, H5P_DEFAULT, 0u, offset, job->compressed.size(), job->compressed.data()),
              job->what + ": writing a compressed chunk");
    } else {
        write_rows(job->dataset, job->type, job->first, job->count, job->raw.data(), job->what);
    }
    lock.lock();
}

void ChunkCompressor::finish() {
    std::unique_lock lock(mutex_);
    while (!jobs_.empty()) store_front(lock);
}

}  // namespace sweep::h5
