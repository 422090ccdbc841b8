#include "run_inputs.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "sweep/hash.hpp"
#include "sweep/runner.hpp"

namespace sweep::run_inputs {
namespace {

constexpr std::uint64_t block_rows = 4096;
constexpr std::uint64_t text_chunk_bytes = 1 << 16;

}  // namespace

Texts::Texts(const Study& study, const Model& model, const RunPlan& plan) : plan_(plan), finder_(model) {
    for (const auto& f : input_files_from_json(study.input_files)) known_.emplace(f.path, f);
}

std::string Texts::text(std::uint64_t run_id, json& work) const {
    plan_.fill_input(run_id, work);
    std::string out = canonical_dump(work);
    if (!finder_.any()) return out;
    for (const auto& path : finder_.files(work)) {
        const auto it = known_.find(path);
        const InputFile file = it != known_.end() ? it->second : hash_input_file(path);
        out += "\n" + path + " " + std::to_string(file.size) + " " + file.sha256;
    }
    return out;
}

std::vector<std::string> Texts::texts(const std::vector<std::uint64_t>& run_ids, unsigned threads) const {
    std::vector<std::string> out(run_ids.size());
    auto fill = [&](std::size_t lo, std::size_t hi) {
        json work;
        for (std::size_t i = lo; i < hi; ++i) out[i] = text(run_ids[i], work);
    };
    if (threads <= 1 || run_ids.size() < 64) {
        fill(0, run_ids.size());
        return out;
    }
    // Plain threads claiming blocks of 256 rows: ThreadSanitizer sees them whole (TBB's partitioner,
    // inlined here, reports races with the uninstrumented libtbb). Each row is written by one thread.
    std::atomic<std::size_t> next{0};
    std::mutex mutex;  // guards `failure`
    std::exception_ptr failure;
    auto work = [&] {
        try {
            for (std::size_t lo; (lo = next.fetch_add(256)) < run_ids.size();) fill(lo, std::min(run_ids.size(), lo + 256));
        } catch (...) {
            std::lock_guard lock(mutex);
            if (!failure) failure = std::current_exception();
            next = run_ids.size();
        }
    };
    std::vector<std::thread> helpers;
    for (unsigned t = 1; t < threads; ++t) helpers.emplace_back(work);
    work();
    for (auto& helper : helpers) helper.join();
    if (failure) std::rethrow_exception(failure);
    return out;
}

std::uint64_t hash(const std::string& text) { return fnv1a64(text); }

void write(const h5::File& file, const Study& study, const Model& model, const RunPlan& plan, const Selection& selection,
           unsigned threads) {
    const std::string where = file.path() + ": /inputs";
    h5::Handle group = h5::create_group(file.id(), "inputs", file.path());
    h5::write_attr(group.id(), "description",
                   "each run's canonical model input and the files it reads (path size sha256): what sweep run --reuse compares");
    const std::uint64_t rows = selection.rows();
    h5::Handle hashes = h5::create_column(group.id(), "hash", h5::Type::u64, rows, block_rows, file.path());
    h5::Handle offsets = h5::create_column(group.id(), "offsets", h5::Type::u64, rows + 1, block_rows, file.path());
    h5::Handle text =
        h5::create_column(group.id(), "text", h5::Type::i8, std::numeric_limits<std::uint64_t>::max(), text_chunk_bytes, file.path());
    const Texts builder(study, model, plan);
    const unsigned workers = resolve_threads(threads);
    std::uint64_t length = 0;
    const std::uint64_t zero = 0;
    h5::write_rows(offsets.id(), h5::Type::u64, 0, 1, &zero, where + "/offsets");
    for (std::uint64_t first = 0; first < rows; first += block_rows) {
        const std::uint64_t count = std::min(block_rows, rows - first);
        std::vector<std::uint64_t> ids(count);
        for (std::uint64_t i = 0; i < count; ++i) ids[i] = selection.run_id(first + i);
        const auto texts = builder.texts(ids, workers);
        std::vector<std::uint64_t> h(count), ends(count);
        std::string bytes;
        for (std::uint64_t i = 0; i < count; ++i) {
            h[i] = hash(texts[i]);
            bytes += texts[i];
            ends[i] = length + bytes.size();
        }
        h5::write_rows(hashes.id(), h5::Type::u64, first, count, h.data(), where + "/hash");
        h5::write_rows(offsets.id(), h5::Type::u64, first + 1, count, ends.data(), where + "/offsets");
        if (bytes.empty()) continue;
        hsize_t extent[1] = {length + bytes.size()};
        h5::check(H5Dset_extent(text.id(), extent), where + "/text: extending");
        h5::write_rows(text.id(), h5::Type::i8, length, bytes.size(), bytes.data(), where + "/text");
        length += bytes.size();
    }
}

}  // namespace sweep::run_inputs
