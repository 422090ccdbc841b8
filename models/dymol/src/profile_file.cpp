#include "models/dymol/profile_file.hpp"

#include <hdf5.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "sweep/error.hpp"

namespace sweep::models::dymol {
namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> split_csv(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    std::string cell;
    while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

// Relative tolerance on a uniform spacing: profilometer distances are printed to a few decimals.
constexpr double spacing_relative_tolerance = 1e-6;

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& where, const std::string& what) {
    throw FileInputError(file.string(), where, what);
}

}  // namespace

ProfileData read_profile_csv(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) fail(file, "", "cannot open the profile file");
    std::string line;
    std::size_t line_no = 0;
    std::vector<std::string> header;
    int col_x = -1, col_r = -1, col_l = -1;
    std::vector<double> distance;
    ProfileData data;
    while (std::getline(in, line)) {
        ++line_no;
        const std::string t = trim(line);
        if (t.empty() || t.front() == '#') continue;
        const auto cells = split_csv(t);
        const std::string where = "line " + std::to_string(line_no);
        if (header.empty()) {
            header = cells;
            for (std::size_t c = 0; c < cells.size(); ++c) {
                if (cells[c] == "distance_in") col_x = static_cast<int>(c);
                if (cells[c] == "right_in") col_r = static_cast<int>(c);
                if (cells[c] == "left_in") col_l = static_cast<int>(c);
            }
            if (col_x < 0 || col_r < 0 || col_l < 0) {
                fail(file, where, "expected a header naming the columns distance_in, right_in, left_in");
            }
            continue;
        }
        if (cells.size() != header.size()) {
            fail(file, where, "expected " + std::to_string(header.size()) + " columns, got " +
                                  std::to_string(cells.size()));
        }
        auto number = [&](int c) {
            const std::string& s = cells[static_cast<std::size_t>(c)];
            std::size_t used = 0;
            double v = 0.0;
            try {
                v = std::stod(s, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used == 0 || used != s.size() || !std::isfinite(v)) {
                fail(file, where, "column " + header[static_cast<std::size_t>(c)] + ": expected a number, got \"" + s + "\"");
            }
            return v;
        };
        distance.push_back(number(col_x));
        data.right_in.push_back(number(col_r));
        data.left_in.push_back(number(col_l));
    }
    if (header.empty()) fail(file, "", "empty profile file (expected a header and at least two rows)");
    if (distance.size() < 2) fail(file, "", "expected at least two profile points, got " + std::to_string(distance.size()));
    const double first_step = distance[1] - distance[0];
    if (!(first_step > 0.0)) fail(file, "", "distance_in must increase from row to row");
    for (std::size_t i = 1; i < distance.size(); ++i) {
        const double step = distance[i] - distance[i - 1];
        if (std::abs(step - first_step) > spacing_relative_tolerance * first_step) {
            std::ostringstream msg;
            msg.precision(12);
            msg << "non-uniform spacing: distance step " << step << " in between data rows " << i << " and " << i + 1
                << " (the first step is " << first_step << " in)";
            fail(file, "", msg.str());
        }
    }
    // The spacing over the whole file, so printed distances' rounding does not bias it.
    data.spacing_in = (distance.back() - distance.front()) / static_cast<double>(distance.size() - 1);
    return data;
}

namespace {

// One RAII handle for any HDF5 identifier, closed with the matching H5?close.
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() {
        if (id_ >= 0) closer_(id_);
    }
    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }

private:
    hid_t id_;
    Closer closer_;
};

// Silences HDF5's automatic error printing for the lifetime of the object (per thread stack).
class QuietErrors {
public:
    QuietErrors() {
        H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    QuietErrors(const QuietErrors&) = delete;
    QuietErrors& operator=(const QuietErrors&) = delete;
    ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

private:
    H5E_auto2_t func_ = nullptr;
    void* data_ = nullptr;
};

std::vector<double> read_vector(const std::filesystem::path& file, hid_t h5file, const char* name) {
    if (H5Lexists(h5file, name, H5P_DEFAULT) <= 0) {
        fail(file, std::string("/") + name, "missing dataset (expected a 1-D float dataset)");
    }
    Handle set(H5Dopen2(h5file, name, H5P_DEFAULT), H5Dclose);
    if (!set.valid()) fail(file, std::string("/") + name, "cannot open the dataset");
    Handle space(H5Dget_space(set.get()), H5Sclose);
    if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != 1) {
        fail(file, std::string("/") + name, "expected a 1-D float dataset");
    }
    Handle type(H5Dget_type(set.get()), H5Tclose);
    if (!type.valid() || H5Tget_class(type.get()) != H5T_FLOAT) {
        fail(file, std::string("/") + name, "expected a 1-D float dataset");
    }
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space.get(), &n, nullptr);
    std::vector<double> values(static_cast<std::size_t>(n));
    if (n > 0 && H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
        fail(file, std::string("/") + name, "cannot read the dataset");
    }
    for (double v : values) {
        if (!std::isfinite(v)) fail(file, std::string("/") + name, "non-finite profile height");
    }
    return values;
}

}  // namespace

ProfileData read_profile_hdf5(const std::filesystem::path& file) {
    QuietErrors quiet;
    if (!std::filesystem::exists(file)) fail(file, "", "cannot open the profile file");
    if (H5Fis_hdf5(file.c_str()) <= 0) fail(file, "", "not an HDF5 file");
    Handle h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!h5.valid()) fail(file, "", "cannot open the HDF5 file");
    ProfileData data;
    if (H5Aexists(h5.get(), "spacing_in") <= 0) fail(file, "/", "missing attribute spacing_in (expected a float, in)");
    Handle attr(H5Aopen(h5.get(), "spacing_in", H5P_DEFAULT), H5Aclose);
    if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &data.spacing_in) < 0) {
        fail(file, "/", "cannot read attribute spacing_in (expected a float, in)");
    }
    if (!(data.spacing_in > 0.0) || !std::isfinite(data.spacing_in)) fail(file, "/", "attribute spacing_in must be > 0");
    data.right_in = read_vector(file, h5.get(), "right_in");
    data.left_in = read_vector(file, h5.get(), "left_in");
    if (data.right_in.size() != data.left_in.size()) {
        fail(file, "", "datasets /right_in and /left_in differ in length (" + std::to_string(data.right_in.size()) +
                           " and " + std::to_string(data.left_in.size()) + ")");
    }
    if (data.right_in.size() < 2) fail(file, "", "expected at least two profile points");
    return data;
}

ProfileData read_profile_file(const std::filesystem::path& file, ProfileFormat format) {
    return format == ProfileFormat::hdf5 ? read_profile_hdf5(file) : read_profile_csv(file);
}

void write_profile_hdf5(const std::filesystem::path& file, const ProfileData& data) {
    auto check = [&](bool ok, const std::string& what) {
        if (!ok) throw OutputError(file.string() + ": " + what);
    };
    Handle h5(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    check(h5.valid(), "cannot create the HDF5 file");
    {
        Handle scalar(H5Screate(H5S_SCALAR), H5Sclose);
        Handle attr(H5Acreate2(h5.get(), "spacing_in", H5T_IEEE_F64LE, scalar.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        check(attr.valid() && H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &data.spacing_in) >= 0, "/: cannot write spacing_in");
    }
    for (const auto& [name, values] : {std::pair{"right_in", &data.right_in}, std::pair{"left_in", &data.left_in}}) {
        const hsize_t n = values->size();
        Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
        Handle set(H5Dcreate2(h5.get(), name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
        check(set.valid() && H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values->data()) >= 0,
              std::string("/") + name + ": cannot write");
    }
}

}  // namespace sweep::models::dymol
