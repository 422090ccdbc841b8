// A measured road profile read from a file: two wheel paths at a uniform spacing.
//
// CSV: '#' lines are comments; the first other line is the header, which must name the columns
//   distance_in, right_in, left_in (any order, extra columns ignored); one row per point, the
//   first row being profile point 1. The spacing is the distance step, which must be uniform.
// HDF5: 1-D float datasets /right_in and /left_in of equal length and a root attribute
//   spacing_in (scalar float).
// Errors (missing file, unreadable content, bad numbers) throw FileInputError naming the file.
#pragma once

#include <filesystem>
#include <vector>

#include "models/dymol/params.hpp"

namespace sweep::models::dymol {

struct ProfileData {
    double spacing_in = 0.0;
    std::vector<double> right_in;
    std::vector<double> left_in;
};

ProfileData read_profile_file(const std::filesystem::path& file, ProfileFormat format);
ProfileData read_profile_csv(const std::filesystem::path& file);
ProfileData read_profile_hdf5(const std::filesystem::path& file);

// Writes the HDF5 layout above (used by tests and to convert CSV files); throws OutputError.
void write_profile_hdf5(const std::filesystem::path& file, const ProfileData& data);

}  // namespace sweep::models::dymol
