// Small RAII layer over the HDF5 C API. Every hid_t lives in a Handle that closes it with the right
// H5?close; every failing call becomes an OutputError naming the file and the object.
// Only one thread may use these at a time (the HDF5 library is built without thread safety).
#pragma once

#include <cstdint>
#include <climits>
#include <optional>
#include <string>
#include <vector>

#include <hdf5.h>

#include "sweep/error.hpp"

namespace sweep::h5 {

class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer closer, const std::string& what);  // throws when id < 0
    ~Handle();
    Handle(Handle&& other) noexcept;
    Handle& operator=(Handle&& other) noexcept;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;

    hid_t id() const noexcept { return id_; }
    explicit operator bool() const noexcept { return id_ >= 0; }
    void close();  // may throw

private:
    hid_t id_ = -1;
    Closer closer_ = nullptr;
};

void check(herr_t status, const std::string& what);
void silence_errors();  // no HDF5 error stack on stderr: we throw instead

// b8: a boolean, stored as h5py stores numpy bools (an int8 enum FALSE = 0, TRUE = 1), held as int8.
enum class Type { f64, i64, u64, i8, str, b8 };
hid_t native(Type type);

// The cell of an integer output (an int64 column with role "output", and its /tables grid) that
// holds no value: a failed or not-run run, an index the run did not emit. Written as the column's
// `missing_value` attribute; read as a double (read_rows with f64, read_doubles) it is NaN.
inline constexpr std::int64_t missing_integer = INT64_MIN;
inline constexpr const char* missing_attr = "missing_value";  // H5T_NATIVE_* or the boolean enum (a string type is made per use)
Handle string_type();     // variable-length UTF-8 string
// A transfer list whose conversion buffer is 64 KiB: HDF5's default callocs 1 MiB for every read
// or write that converts (strings, narrower integers).
Handle string_transfer();

// Small files are built in memory (HDF5's core driver) and written with one write at close():
// the default driver's hundreds of small metadata writes were a third of the time to write a
// 10^4-run results file. The caller bounds the memory: only files it expects to be small.
inline constexpr std::uint64_t in_memory_limit_bytes = 8ull << 20;
enum class Build { on_disk, in_memory };

class File {
public:
    static File create(const std::string& path, Build build = Build::on_disk);  // truncates
    static File open_read(const std::string& path);
    // Read-write, for amending a complete file in place (sweep analyze writes /analysis into a
    // copy it then renames): the caller holds the output lock. No damage check of its own.
    static File open_write(const std::string& path);
    const std::string& path() const noexcept { return path_; }
    hid_t id() const noexcept { return handle_.id(); }
    void close();  // an error here (the in-memory image is written now) names the file

private:
    std::string path_;
    Handle handle_;
};

// Throws OutputError when the HDF5 library crashes or hangs reading the file (h5_vet.cpp): a
// forked child reads it all first. open_read calls it; each version of a file is checked once.
void check_not_damaged(const std::string& path);
// The same for many files, read in turn by one child: the first damaged one is named.
void check_not_damaged(const std::vector<std::string>& paths);
// A file this process has just written in full (and renamed into place): no check when it is read.
void trust_written_file(const std::string& path);
// Seconds the child may take besides one a MiB of file (30 by default; the fuzz target uses less).
void set_damage_check_timeout(double base_seconds);
// What the child runs first: the results readers (h5_reader.cpp registers them), so that it
// takes the paths through HDF5 the commands will take, in the same order, before its own walk.
using DamageCheckReaders = void (*)(const std::string& path);
void set_damage_check_readers(DamageCheckReaders readers);

Handle create_group(hid_t parent, const std::string& name, const std::string& file);
Handle open_group(hid_t parent, const std::string& name, const std::string& file);
bool exists(hid_t parent, const std::string& path);
std::vector<std::string> member_names(hid_t group, const std::string& file);

void write_attr(hid_t object, const std::string& name, const std::string& value);
void write_attr(hid_t object, const std::string& name, double value);
void write_attr(hid_t object, const std::string& name, std::int64_t value);
std::string read_attr_string(hid_t object, const std::string& name);  // "" when missing
std::optional<double> read_attr_number(hid_t object, const std::string& name);

// Level 1: a third to half the time of level 4 on results columns, for files 3-5 % larger.
inline constexpr int deflate_level = 1;

// 1-D chunked, shuffled, deflated dataset of fixed length (or unlimited when length is SIZE_MAX).
// Without `compress` (journal batches: written once, read once, deleted) there is no filter at all,
// and a fixed-length column is contiguous with no fill: the caller writes every row.
Handle create_column(hid_t parent, const std::string& name, Type type, std::uint64_t length, std::uint64_t chunk,
                     const std::string& file, bool compress = true);
void write_rows(hid_t dataset, Type type, std::uint64_t first, std::uint64_t count, const void* data,
                const std::string& what);
void write_string_rows(hid_t dataset, std::uint64_t first, const std::vector<std::string>& values, const std::string& what);
void append(hid_t dataset, const std::vector<double>& values, std::uint64_t& length, const std::string& what);
void write_string_dataset(hid_t parent, const std::string& name, const std::string& value, const std::string& file);

std::uint64_t length(hid_t dataset);
// Read as f64, an int64 dataset's missing_integer cells are NaN.
void read_rows(hid_t dataset, Type type, std::uint64_t first, std::uint64_t count, void* out, const std::string& what);
std::vector<std::string> read_string_rows(hid_t dataset, std::uint64_t first, std::uint64_t count, const std::string& what);
std::vector<double> read_doubles(hid_t dataset, const std::string& what);  // any numeric type, converted
std::vector<std::int64_t> read_int64(hid_t dataset, const std::string& what);
std::vector<std::string> read_strings(hid_t dataset, const std::string& what);  // vlen string 1-D or scalar
bool is_string(hid_t dataset);

}  // namespace sweep::h5
