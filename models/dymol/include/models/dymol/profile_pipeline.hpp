// The profile pipeline of subroutines TAPEWR and PRFAVG: raw wheel-path profile = scale * measured
// + FBUMP + XBUMP at every point, then the centred moving average over the tire contact.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "models/dymol/params.hpp"
#include "models/dymol/profile_file.hpp"

namespace sweep::models::dymol {

struct WheelPaths {
    std::vector<double> right_in;  // point g (1-based) at index g-1
    std::vector<double> left_in;
    std::size_t size() const { return right_in.size(); }
};

// NTA = INT(contact/spacing + 1), made odd by adding 1 when even (PRFAVG).
std::size_t contact_points(double spacing_in, double contact_length_in);

// Number of profile points: length_in/spacing (rounded to the nearest point) when given; else the
// measured file's length; else the listing's rule for a crossing, NREC = INT(X/(750*spacing)) + 1
// records of 750 points.
std::size_t profile_points(const Params& params, const ProfileData* measured);

WheelPaths raw_wheel_paths(const Params& params, const ProfileData* measured);

// Centred NTA-point moving average where the window fits; the raw value at the first and last
// NTA/2 points (PRFAVG's loops 10 and 70). Computed as PRFAVG does, by a running sum.
std::vector<double> contact_average(const std::vector<double>& raw, std::size_t nta);

// The whole pipeline: what NATPRO reads from tape 2.
WheelPaths wheel_path_excitation(const Params& params, const ProfileData* measured);

}  // namespace sweep::models::dymol
