// Damaged-file guard for every HDF5 read (see File::open_read and the README's reliability
// section). HDF5 1.10 trusts a file's metadata: a corrupt object header, link table or global
// heap can make it free garbage, copy overlapping memory or loop for ever, and no error code comes
// back to act on. A checksum written at close would not help with files users edit (h5py r+ is a
// supported way to amend attributes) and Fletcher-32 covers chunk data, not the metadata that
// crashes. So a forked child opens the file first and reads all of it (every object, attribute
// and dataset) the way the readers will; if it crashes or does not finish in time, the parent,
// which has not touched the file, reports it damaged. HDF5 is deterministic on a given file:
// what the child survived, the parent survives.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <tuple>
#include <vector>

#include "h5.hpp"

// Defined only in sanitizer builds: the child's death must not run the fuzzer's crash report.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace sweep::h5 {
namespace {

constexpr hssize_t slab_elements = 1 << 16;        // rows read at a time (memory bounded per read)
constexpr hssize_t whole_read_limit = 1 << 22;     // elements of a non-1-D dataset or an attribute read whole
double base_timeout_s = 30.0;
DamageCheckReaders registered_readers = nullptr;
bool in_child = false;  // the child's own reads are not checked again

// Reads `count` elements of the object into a scratch buffer and releases what HDF5 allocated.
template <class Read>
void read_into_scratch(hid_t type, hid_t memspace, hssize_t count, Read&& read) {
    const hid_t native = H5Tget_native_type(type, H5T_DIR_DEFAULT);
    if (native < 0) return;
    const std::size_t size = H5Tget_size(native);
    if (size > 0 && count > 0) {
        std::vector<unsigned char> buffer(static_cast<std::size_t>(count) * size);
        const bool read_ok = read(native, buffer.data()) >= 0;
        if (read_ok && (H5Tdetect_class(native, H5T_VLEN) > 0 || H5Tis_variable_str(native) > 0)) {
            H5Dvlen_reclaim(native, memspace, H5P_DEFAULT, buffer.data());
        }
    }
    H5Tclose(native);
}

void read_attribute(hid_t object, const char* name) {
    if (H5Aexists(object, name) <= 0) return;  // the readers' lookup by name, besides the index walk
    const hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
    if (attr < 0) return;  // errors are the readers' to report: only crashes and hangs matter here
    const hid_t type = H5Aget_type(attr);
    const hid_t space = H5Aget_space(attr);
    const hssize_t count = space < 0 ? -1 : H5Sget_simple_extent_npoints(space);
    if (type >= 0 && count > 0 && count <= whole_read_limit) {
        read_into_scratch(type, space, count, [&](hid_t memtype, void* out) { return H5Aread(attr, memtype, out); });
    }
    if (space >= 0) H5Sclose(space);
    if (type >= 0) H5Tclose(type);
    H5Aclose(attr);
}

// Attributes the ways the readers reach them: by iteration in name order, each by name.
void read_attributes(hid_t object, const H5O_info_t&) {
    hsize_t position = 0;
    H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &position,
                [](hid_t o, const char* name, const H5A_info_t*, void*) -> herr_t { read_attribute(o, name); return 0; }, nullptr);
}

void read_dataset(hid_t dataset) {
    const hid_t type = H5Dget_type(dataset);
    const hid_t space = H5Dget_space(dataset);
    const int rank = space < 0 ? -1 : H5Sget_simple_extent_ndims(space);
    const hssize_t count = space < 0 ? -1 : H5Sget_simple_extent_npoints(space);
    const Handle transfer = string_transfer();  // the readers' transfer list
    if (type >= 0 && rank == 1 && count > 0) {
        for (hssize_t first = 0; first < count; first += slab_elements) {
            const hsize_t start = static_cast<hsize_t>(first);
            const hsize_t rows = static_cast<hsize_t>(std::min(slab_elements, count - first));
            const hid_t memspace = H5Screate_simple(1, &rows, nullptr);
            if (H5Sselect_hyperslab(space, H5S_SELECT_SET, &start, nullptr, &rows, nullptr) >= 0) {
                read_into_scratch(type, memspace, static_cast<hssize_t>(rows), [&](hid_t memtype, void* out) {
                    return H5Dread(dataset, memtype, memspace, space, transfer.id(), out);
                });
            }
            H5Sclose(memspace);
        }
    } else if (type >= 0 && count > 0 && count <= whole_read_limit) {
        read_into_scratch(type, space, count, [&](hid_t memtype, void* out) {
            return H5Dread(dataset, memtype, H5S_ALL, H5S_ALL, transfer.id(), out);
        });
    }
    if (space >= 0) H5Sclose(space);
    if (type >= 0) H5Tclose(type);
}

struct Walk {
    std::set<haddr_t> seen;  // objects already read (hard links may form cycles)
    int depth = 0;
};
void read_object(hid_t object, Walk& walk);

// A group's members in native order, as sweep::h5::member_names lists them (H5Literate).
herr_t read_member(hid_t group, const char* name, const H5L_info_t* link, void* data) {
    auto& walk = *static_cast<Walk*>(data);
    if (link->type != H5L_TYPE_HARD || walk.depth >= 64) return 0;  // never follow a link out of the file
    const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
    if (object < 0) return 0;
    ++walk.depth;
    read_object(object, walk);
    --walk.depth;
    H5Oclose(object);
    return 0;
}

void read_object(hid_t object, Walk& walk) {
    H5O_info_t info;
    if (H5Oget_info2(object, &info, H5O_INFO_BASIC | H5O_INFO_NUM_ATTRS) < 0) return;
    if (!walk.seen.insert(info.addr).second) return;
    read_attributes(object, info);
    if (info.type == H5O_TYPE_DATASET) read_dataset(object);
    if (info.type == H5O_TYPE_GROUP) {
        hsize_t position = 0;
        H5Literate(object, H5_INDEX_NAME, H5_ITER_NATIVE, &position, read_member, &walk);
    }
}

// One file the ways the readers take, then every object in it.
void read_all(const std::string& path) {
    // Held open while the readers run: their opens of the file share this one's state.
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (registered_readers) registered_readers(path);
    if (file >= 0) {
        Walk walk;
        read_object(file, walk);
        H5Fclose(file);
    }
}

// The child: read every file, telling the parent through `report` as each is done, then leave
// without running any exit handler (HDF5's included).
[[noreturn]] void read_all_and_exit(const std::vector<std::string>& paths, int report) {
    // Ctrl-C is the parent's to handle (a child killed by it would read as a crash); the child
    // must not outlive the parent either.
    ::signal(SIGINT, SIG_IGN);
    ::signal(SIGTERM, SIG_IGN);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
        ::dup2(null, STDOUT_FILENO);
        ::dup2(null, STDERR_FILENO);  // a sanitizer's or HDF5's report is the parent's to word
    }
    if (&__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback([] { ::_exit(1); });
    in_child = true;
    for (const auto& path : paths) {
        read_all(path);
        const char done = 1;
        while (::write(report, &done, 1) < 0 && errno == EINTR) {}
    }
    ::_exit(0);
}

enum class Verdict { read, crashed, hung };

// Waits up to `timeout` for the child to report one more file read.
Verdict next_report(int report, std::chrono::duration<double> timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
        if (left <= 0) return Verdict::hung;
        pollfd fd{report, POLLIN, 0};
        const int ready = ::poll(&fd, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
        if (ready < 0 && errno == EINTR) continue;
        if (ready == 0) return Verdict::hung;
        char done = 0;
        const ssize_t n = ::read(report, &done, 1);
        if (n < 0 && errno == EINTR) continue;
        return n == 1 ? Verdict::read : Verdict::crashed;  // end of file: the child died
    }
}

}  // namespace

void set_damage_check_timeout(double base_seconds) { base_timeout_s = base_seconds; }
void set_damage_check_readers(DamageCheckReaders readers) { registered_readers = readers; }

namespace {

// Each version of a file once per process (merge and resume open a part more than once), and never
// one this process wrote itself (its journal batches and results file).
using Version = std::tuple<dev_t, ino_t, off_t, long, long>;  // the file, whatever the name used
std::mutex checked_mutex;
std::set<Version> checked;

Version version_of(const struct stat& st) { return {st.st_dev, st.st_ino, st.st_size, st.st_mtim.tv_sec, st.st_mtim.tv_nsec}; }

// One forked child reading files[first, first + count) of a check in turn, reporting each.
struct Reader {
    pid_t child = -1;
    int report = -1;
    std::size_t first = 0, count = 0;
    std::size_t done = 0;  // files it has read
    Verdict verdict = Verdict::read;
};

std::optional<Reader> start_reader(const std::vector<std::string>& files, std::size_t first) {
    int report[2];
    if (::pipe2(report, O_CLOEXEC) != 0) return std::nullopt;
    const pid_t child = ::fork();
    if (child < 0) {
        ::close(report[0]);
        ::close(report[1]);
        return std::nullopt;
    }
    if (child == 0) {
        ::close(report[0]);
        read_all_and_exit(files, report[1]);
    }
    ::close(report[1]);
    return Reader{child, report[0], first, files.size()};
}

// Collects the child's reports (each file within its timeout), then reaps it.
void wait_for(Reader& reader, const std::vector<double>& timeouts) {
    while (reader.done < reader.count &&
           (reader.verdict = next_report(reader.report, std::chrono::duration<double>(timeouts[reader.first + reader.done]))) == Verdict::read) {
        ++reader.done;
    }
    ::close(reader.report);
    if (reader.verdict == Verdict::hung) ::kill(reader.child, SIGKILL);
    int status = 0;
    while (::waitpid(reader.child, &status, 0) < 0 && errno == EINTR) {}
}

}  // namespace

void trust_written_file(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return;
    std::lock_guard lock(checked_mutex);
    checked.insert(version_of(st));
}

void check_not_damaged(const std::string& path) { check_not_damaged(std::vector<std::string>{path}); }

void check_not_damaged(const std::vector<std::string>& paths) {
    if (in_child) return;
    std::lock_guard lock(checked_mutex);
    std::vector<std::string> pending;
    std::vector<Version> versions;
    std::vector<double> timeouts;
    for (const auto& path : paths) {
        struct stat st {};
        if (::stat(path.c_str(), &st) != 0) continue;  // H5Fopen reports a missing file in its own words
        const Version version = version_of(st);
        if (checked.count(version) || std::find(versions.begin(), versions.end(), version) != versions.end()) continue;
        pending.push_back(path);
        versions.push_back(version);
        // A second a MiB is 50 times slower than reading results files takes on a loaded machine.
        timeouts.push_back(base_timeout_s + static_cast<double>(st.st_size) / double(1 << 20));
    }
    if (pending.empty()) return;
    // Children read contiguous shares of the files at once (one a core, at most two: a merge's
    // parent has work of its own): a merge of thousands of parts forks twice, not per part.
    const std::size_t children = std::min<std::size_t>({pending.size(), 2, std::max(1u, std::thread::hardware_concurrency())});
    std::vector<Reader> readers;
    for (std::size_t c = 0; c < children; ++c) {
        const std::size_t begin = pending.size() * c / children, end = pending.size() * (c + 1) / children;
        auto reader = start_reader(std::vector<std::string>(pending.begin() + begin, pending.begin() + end), begin);
        if (!reader) break;  // cannot guard these: read as before
        readers.push_back(*reader);
    }
    std::vector<std::thread> waiting;
    for (auto& reader : readers) waiting.emplace_back([&reader, &timeouts] { wait_for(reader, timeouts); });
    for (auto& thread : waiting) thread.join();
    const Reader* first_damaged = nullptr;
    for (const auto& reader : readers) {
        for (std::size_t i = 0; i < reader.done; ++i) checked.insert(versions[reader.first + i]);
        if (reader.verdict != Verdict::read && (!first_damaged || reader.first < first_damaged->first)) first_damaged = &reader;
    }
    if (!first_damaged) return;
    const std::size_t bad = first_damaged->first + first_damaged->done;
    throw OutputError(pending[bad] + ": the file is damaged: the HDF5 library " +
                      (first_damaged->verdict == Verdict::hung
                           ? "did not finish reading it in " + std::to_string(static_cast<long>(timeouts[bad])) + " s"
                           : std::string("crashed reading it")) +
                      " (restore it from a copy, or run the study again to rewrite it)");
}

}  // namespace sweep::h5
