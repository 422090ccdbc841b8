#include "h5.hpp"

#include <algorithm>
#include <cerrno>
#include <mutex>
#include <limits>
#include <optional>

namespace sweep::h5 {
namespace {

// HDF5's own error stack is silenced; the one cause a user can act on, a full disk, is still in
// errno from the write that failed (an ENOSPC left over from elsewhere is as good as impossible).
std::string failed(const std::string& what) {
    const bool full = errno == ENOSPC || errno == EDQUOT;
    return "HDF5: " + what + " failed" + (full ? " (no space left on the device)" : "");
}

}  // namespace

Handle::Handle(hid_t id, Closer closer, const std::string& what) : id_(id), closer_(closer) {
    if (id < 0) throw OutputError(failed(what));
}

Handle::~Handle() {
    if (id_ >= 0 && closer_) closer_(id_);  // destructors never throw
}

Handle::Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }

Handle& Handle::operator=(Handle&& other) noexcept {
    if (this != &other) {
        if (id_ >= 0 && closer_) closer_(id_);
        id_ = other.id_;
        closer_ = other.closer_;
        other.id_ = -1;
    }
    return *this;
}

void Handle::close() {
    if (id_ >= 0 && closer_) {
        const hid_t id = id_;
        id_ = -1;
        if (closer_(id) < 0) throw OutputError("HDF5: closing an object failed");
    }
}

void check(herr_t status, const std::string& what) {
    if (status < 0) throw OutputError(failed(what));
}

// No HDF5 exit handler: after a failed write (a full disk) it closed the ids still open at exit
// and crashed (SIGSEGV) on the half-written file, after the error had been reported. Every
// handle is closed by its RAII owner, and the output of a failed command is removed, so there
// is nothing left for the handler to do. H5dont_atexit must precede every other HDF5 call:
// hence a static initializer, before main.
[[maybe_unused]] const bool no_hdf5_exit_handler = [] { return H5dont_atexit() >= 0; }();

void silence_errors() {
    static std::once_flag once;
    std::call_once(once, [] {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        // HDF5 keeps freed blocks on free lists without bound; a long assembly must not grow on them.
        H5set_free_list_limits(1 << 20, 1 << 18, 1 << 20, 1 << 18, 1 << 20, 1 << 18);
    });
}

namespace {

// Made once and kept for the process (HDF5 closes it at exit).
hid_t boolean_type() {
    static const hid_t type = [] {
        const hid_t t = H5Tenum_create(H5T_NATIVE_INT8);
        const std::int8_t no = 0, yes = 1;
        H5Tenum_insert(t, "FALSE", &no);
        H5Tenum_insert(t, "TRUE", &yes);
        return t;
    }();
    return type;
}

bool is_enum(hid_t dataset) {
    Handle type(H5Dget_type(dataset), H5Tclose, "dataset type");
    return H5Tget_class(type.id()) == H5T_ENUM;
}

// An int64 column read as doubles: its missing cells (missing_integer, exactly -2^63 as a double) as NaN.
void missing_as_nan(hid_t dataset, double* values, std::size_t count) {
    Handle type(H5Dget_type(dataset), H5Tclose, "dataset type");
    if (H5Tget_class(type.id()) != H5T_INTEGER || H5Tget_size(type.id()) != 8 || H5Tget_sign(type.id()) == H5T_SGN_NONE) return;
    constexpr double missing = static_cast<double>(missing_integer);
    for (std::size_t i = 0; i < count; ++i) {
        if (values[i] == missing) values[i] = std::numeric_limits<double>::quiet_NaN();
    }
}

}  // namespace

hid_t native(Type type) {
    switch (type) {
    case Type::f64: return H5T_NATIVE_DOUBLE;
    case Type::i64: return H5T_NATIVE_INT64;
    case Type::u64: return H5T_NATIVE_UINT64;
    case Type::i8: return H5T_NATIVE_INT8;
    case Type::b8: return boolean_type();
    case Type::str: break;
    }
    return -1;
}

Handle string_type() {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    check(H5Tset_size(type.id(), H5T_VARIABLE), "string type size");
    check(H5Tset_cset(type.id(), H5T_CSET_UTF8), "string type charset");
    return type;
}

File File::create(const std::string& path, Build build) {
    silence_errors();
    File file;
    file.path_ = path;
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access list");
    // HDF5 1.10 format: readable by every h5py in the field.
    check(H5Pset_libver_bounds(fapl.id(), H5F_LIBVER_V18, H5F_LIBVER_V110), path + ": library version bounds");
    // 1 MiB growth steps; backing store on: the image goes to `path` when the file is closed
    if (build == Build::in_memory) check(H5Pset_fapl_core(fapl.id(), 1 << 20, 1), path + ": in-memory file driver");
    file.handle_ = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id()), H5Fclose, "creating " + path);
    return file;
}

void File::close() {
    try {
        handle_.close();
    } catch (const OutputError&) {
        throw OutputError(path_ + ": writing or closing the HDF5 file failed (is the disk full or the folder read-only?)");
    }
}

File File::open_read(const std::string& path) {
    silence_errors();
    check_not_damaged(path);
    File file;
    file.path_ = path;
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) throw OutputError(path + ": cannot open as an HDF5 file (missing, unreadable or not HDF5)");
    file.handle_ = Handle(id, H5Fclose, "opening " + path);
    return file;
}

File File::open_write(const std::string& path) {
    silence_errors();
    File file;
    file.path_ = path;
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (id < 0) throw OutputError(path + ": cannot open the HDF5 file for writing (read-only, missing or not HDF5)");
    file.handle_ = Handle(id, H5Fclose, "opening " + path);
    return file;
}

Handle create_group(hid_t parent, const std::string& name, const std::string& file) {
    return Handle(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                  file + ": creating group " + name);
}

Handle open_group(hid_t parent, const std::string& name, const std::string& file) {
    return Handle(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, file + ": opening group " + name);
}

bool exists(hid_t parent, const std::string& path) {
    std::string prefix;
    std::size_t start = 0;
    while (start <= path.size()) {
        const auto slash = path.find('/', start);
        prefix = path.substr(0, slash);
        if (!prefix.empty() && H5Lexists(parent, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
        if (slash == std::string::npos) break;
        start = slash + 1;
    }
    return true;
}

std::vector<std::string> member_names(hid_t group, const std::string& file) {
    // One pass in name order: H5Lget_name_by_idx per member re-walks the group each call (its cost
    // grew with the square of the members: a 32-column part took 5 M instructions to list).
    std::vector<std::string> names;
    hsize_t position = 0;
    auto collect = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->emplace_back(name);
        return 0;
    };
    // Native order, sorted here: HDF5's sorted iteration builds and frees a link table, and on a
    // corrupt dense group that free is of a garbage pointer (tests/data/fuzz/README.md).
    check(H5Literate(group, H5_INDEX_NAME, H5_ITER_NATIVE, &position, collect, &names), file + ": listing a group");
    std::sort(names.begin(), names.end());  // strcmp's order, as H5_ITER_INC gave
    return names;
}

Handle create_column(hid_t parent, const std::string& name, Type type, std::uint64_t length, std::uint64_t chunk,
                     const std::string& file, bool compress) {
    const bool unlimited = length == std::numeric_limits<std::uint64_t>::max();
    hsize_t dims[1] = {unlimited ? 0 : length};
    hsize_t maxdims[1] = {unlimited ? H5S_UNLIMITED : length};
    Handle space(H5Screate_simple(1, dims, maxdims), H5Sclose, "dataspace");
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset creation list");
    // A journal batch (no compression, every row written) is one contiguous block: no chunk index
    // to build and to look up again, no fill. The assembly opens every batch's every column.
    const bool contiguous = !compress && !unlimited;
    hsize_t chunk_dims[1] = {std::max<hsize_t>(1, unlimited ? chunk : std::min<hsize_t>(chunk, std::max<hsize_t>(length, 1)))};
    if (!contiguous) check(H5Pset_chunk(dcpl.id(), 1, chunk_dims), file + ": chunking " + name);
    Handle string_handle;
    hid_t type_id = native(type);
    if (type == Type::str) {
        string_handle = string_type();
        type_id = string_handle.id();
    } else {
        if (compress) {
            check(H5Pset_shuffle(dcpl.id()), file + ": shuffle filter");
            check(H5Pset_deflate(dcpl.id(), deflate_level), file + ": deflate filter");
        }
        // Rows nobody wrote read back as NaN (outputs) or 2 = not run (status) via the caller's fill.
        if (type == Type::f64) {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            check(H5Pset_fill_value(dcpl.id(), H5T_NATIVE_DOUBLE, &nan), file + ": fill value");
        }
    }
    // (HDF5 refuses "never" for variable-length strings)
    const bool fill_never = contiguous && type != Type::str;
    check(H5Pset_fill_time(dcpl.id(), fill_never ? H5D_FILL_TIME_NEVER : H5D_FILL_TIME_IFSET), file + ": fill time");
    // Columns are written a whole chunk at a time: a chunk cache would only hold memory.
    Handle dapl(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose, "dataset access list");
    if (!contiguous) check(H5Pset_chunk_cache(dapl.id(), 0, 0, 1.0), file + ": chunk cache");
    return Handle(H5Dcreate2(parent, name.c_str(), type_id, space.id(), H5P_DEFAULT, dcpl.id(), dapl.id()), H5Dclose,
                  file + ": creating dataset " + name);
}

// Variable-length strings always go through HDF5's type conversion, which callocs a conversion
// buffer of the transfer list's size per H5Dwrite/H5Dread (1 MiB by default): most of the cost of
// writing a journal batch of a few hundred runs, and of reading a part's /study/json in a merge of
// a thousand parts. 64 KiB converts 4096 strings per strip.
Handle string_transfer() {
    Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose, "string transfer properties");
    check(H5Pset_buffer(dxpl.id(), 64 * 1024, nullptr, nullptr), "string transfer buffer");
    return dxpl;
}

namespace {

Handle select_rows(hid_t dataset, std::uint64_t first, std::uint64_t count, const std::string& what) {
    Handle space(H5Dget_space(dataset), H5Sclose, what + ": dataspace");
    hsize_t start[1] = {first};
    hsize_t n[1] = {count};
    check(H5Sselect_hyperslab(space.id(), H5S_SELECT_SET, start, nullptr, n, nullptr), what + ": selecting rows");
    return space;
}

}  // namespace

void write_rows(hid_t dataset, Type type, std::uint64_t first, std::uint64_t count, const void* data, const std::string& what) {
    if (count == 0) return;
    Handle file_space = select_rows(dataset, first, count, what);
    hsize_t n[1] = {count};
    Handle memory_space(H5Screate_simple(1, n, nullptr), H5Sclose, what + ": memory space");
    check(H5Dwrite(dataset, native(type), memory_space.id(), file_space.id(), H5P_DEFAULT, data), what + ": writing rows");
}

void write_string_rows(hid_t dataset, std::uint64_t first, const std::vector<std::string>& values, const std::string& what) {
    if (values.empty()) return;
    std::vector<const char*> pointers;
    pointers.reserve(values.size());
    for (const auto& v : values) pointers.push_back(v.c_str());
    Handle file_space = select_rows(dataset, first, values.size(), what);
    hsize_t n[1] = {values.size()};
    Handle memory_space(H5Screate_simple(1, n, nullptr), H5Sclose, what + ": memory space");
    Handle type = string_type();
    check(H5Dwrite(dataset, type.id(), memory_space.id(), file_space.id(), string_transfer().id(), pointers.data()),
          what + ": writing strings");
}

void append(hid_t dataset, const std::vector<double>& values, std::uint64_t& length, const std::string& what) {
    if (values.empty()) return;
    hsize_t new_size[1] = {length + values.size()};
    check(H5Dset_extent(dataset, new_size), what + ": extending");
    write_rows(dataset, Type::f64, length, values.size(), values.data(), what);
    length += values.size();
}

void write_string_dataset(hid_t parent, const std::string& name, const std::string& value, const std::string& file) {
    Handle type = string_type();
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
    Handle dataset(H5Dcreate2(parent, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
                   file + ": creating dataset " + name);
    const char* text = value.c_str();
    check(H5Dwrite(dataset.id(), type.id(), H5S_ALL, H5S_ALL, string_transfer().id(), &text), file + ": writing " + name);
}

std::uint64_t length(hid_t dataset) {
    Handle space(H5Dget_space(dataset), H5Sclose, "dataspace");
    const int rank = H5Sget_simple_extent_ndims(space.id());
    if (rank <= 0) return 1;
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
    hsize_t total = 1;
    for (auto d : dims) total *= d;
    return total;
}

void read_rows(hid_t dataset, Type type, std::uint64_t first, std::uint64_t count, void* out, const std::string& what) {
    if (count == 0) return;
    Handle file_space = select_rows(dataset, first, count, what);
    hsize_t n[1] = {count};
    Handle memory_space(H5Screate_simple(1, n, nullptr), H5Sclose, what + ": memory space");
    check(H5Dread(dataset, native(type), memory_space.id(), file_space.id(), string_transfer().id(), out), what + ": reading rows");
    if (type == Type::f64) missing_as_nan(dataset, static_cast<double*>(out), count);
}

std::vector<std::string> read_string_rows(hid_t dataset, std::uint64_t first, std::uint64_t count, const std::string& what) {
    std::vector<std::string> out;
    if (count == 0) return out;
    Handle file_space = select_rows(dataset, first, count, what);
    hsize_t n[1] = {count};
    Handle memory_space(H5Screate_simple(1, n, nullptr), H5Sclose, what + ": memory space");
    Handle type = string_type();
    std::vector<char*> pointers(count, nullptr);
    check(H5Dread(dataset, type.id(), memory_space.id(), file_space.id(), string_transfer().id(), pointers.data()),
          what + ": reading strings");
    for (auto* p : pointers) out.emplace_back(p ? p : "");
    H5Dvlen_reclaim(type.id(), memory_space.id(), H5P_DEFAULT, pointers.data());
    return out;
}

std::vector<double> read_doubles(hid_t dataset, const std::string& what) {
    if (is_enum(dataset)) {  // booleans: HDF5 converts no enum to a number
        std::vector<std::int8_t> flags(length(dataset));
        if (!flags.empty()) check(H5Dread(dataset, boolean_type(), H5S_ALL, H5S_ALL, H5P_DEFAULT, flags.data()), what + ": reading");
        return std::vector<double>(flags.begin(), flags.end());
    }
    std::vector<double> values(length(dataset));
    if (!values.empty()) check(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, string_transfer().id(), values.data()), what + ": reading");
    missing_as_nan(dataset, values.data(), values.size());
    return values;
}

std::vector<std::int64_t> read_int64(hid_t dataset, const std::string& what) {
    std::vector<std::int64_t> values(length(dataset));
    if (!values.empty()) check(H5Dread(dataset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, string_transfer().id(), values.data()), what + ": reading");
    return values;
}

bool is_string(hid_t dataset) {
    Handle type(H5Dget_type(dataset), H5Tclose, "dataset type");
    return H5Tget_class(type.id()) == H5T_STRING;
}

std::vector<std::string> read_strings(hid_t dataset, const std::string& what) {
    Handle file_type(H5Dget_type(dataset), H5Tclose, what + ": type");
    if (H5Tget_class(file_type.id()) != H5T_STRING) throw OutputError(what + ": not a string dataset");
    const std::size_t n = length(dataset);
    std::vector<std::string> out;
    out.reserve(n);
    if (H5Tis_variable_str(file_type.id()) > 0) {
        std::vector<char*> pointers(n, nullptr);
        Handle type = string_type();
        if (n) check(H5Dread(dataset, type.id(), H5S_ALL, H5S_ALL, string_transfer().id(), pointers.data()), what + ": reading");
        for (auto* p : pointers) out.emplace_back(p ? p : "");
        Handle space(H5Dget_space(dataset), H5Sclose, what + ": space");
        if (n) H5Dvlen_reclaim(type.id(), space.id(), H5P_DEFAULT, pointers.data());
    } else {
        const std::size_t size = H5Tget_size(file_type.id());
        std::vector<char> buffer(n * size);
        Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
        H5Tset_size(type.id(), size);
        if (n) check(H5Dread(dataset, type.id(), H5S_ALL, H5S_ALL, string_transfer().id(), buffer.data()), what + ": reading");
        for (std::size_t i = 0; i < n; ++i) {
            std::string s(buffer.data() + i * size, size);
            s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
            out.push_back(s);
        }
    }
    return out;
}

}  // namespace sweep::h5
