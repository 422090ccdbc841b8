#include "models/dymol/profile_pipeline.hpp"

#include <cmath>

#include "models/dymol/generated_profiles.hpp"

namespace sweep::models::dymol {

std::size_t contact_points(double spacing_in, double contact_length_in) {
    // PRFAVG: IF(NTA.EQ.0) NTA=8.0/DSPACE+1; NT2=NTA/2*2; IF(NT2.EQ.NTA) NTA=NTA+1
    auto nta = static_cast<std::size_t>(contact_length_in / spacing_in + 1.0);
    if (nta % 2 == 0) ++nta;
    return nta;
}

std::size_t profile_points(const Params& params, const ProfileData* measured) {
    const double spacing = params.profile.spacing_in;
    if (params.profile.length_in) {
        return static_cast<std::size_t>(std::llround(*params.profile.length_in / spacing));
    }
    if (measured) return measured->right_in.size();
    if (params.crossing) {
        // Main program: XDIST=DSPACE*750; NREC=X/XDIST+1.
        const double record_length = spacing * static_cast<double>(units::points_per_record);
        const auto records = static_cast<std::size_t>(params.crossing->total_length_in() / record_length) + 1;
        return records * units::points_per_record;
    }
    return 0;  // check() requires length_in in this case
}

WheelPaths raw_wheel_paths(const Params& params, const ProfileData* measured) {
    const std::size_t n = profile_points(params, measured);
    const double spacing = params.profile.spacing_in;
    const double scale = params.profile.measured ? params.profile.measured->scale : 1.0;
    WheelPaths raw;
    raw.right_in.resize(n);
    raw.left_in.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double x = static_cast<double>(i + 1) * spacing;  // point g = i+1
        double generated = 0.0;
        if (params.bumps) generated += bump_height_in(*params.bumps, x);
        if (params.crossing) generated += crossing_height_in(*params.crossing, x);
        // TVR(J)*XFAKE(8) + FBUMP + XBUMP: right and left paths get the same generated profile.
        const double right = measured ? measured->right_in[i] * scale : 0.0;
        const double left = measured ? measured->left_in[i] * scale : 0.0;
        raw.right_in[i] = right + generated;
        raw.left_in[i] = left + generated;
    }
    return raw;
}

std::vector<double> contact_average(const std::vector<double>& raw, std::size_t nta) {
    std::vector<double> out(raw);  // points without a full window keep the raw value
    const std::size_t n = raw.size();
    if (nta <= 1 || n < nta) return out;
    const std::size_t half = nta / 2;  // NT2
    const double count = static_cast<double>(nta);
    double sum = 0.0;
    for (std::size_t k = 0; k < nta; ++k) sum += raw[k];
    out[half] = sum / count;
    // Running sum, read as a true centred average (the OCR drops a point inside the window).
    for (std::size_t k = half + 1; k + half < n; ++k) {
        if (k % units::points_per_record == 0) {
            // Re-add the window once a record so rounding cannot drift over long measured profiles.
            sum = 0.0;
            for (std::size_t j = k - half; j <= k + half; ++j) sum += raw[j];
        } else {
            sum += raw[k + half] - raw[k - half - 1];
        }
        out[k] = sum / count;
    }
    return out;
}

WheelPaths wheel_path_excitation(const Params& params, const ProfileData* measured) {
    WheelPaths raw = raw_wheel_paths(params, measured);
    const std::size_t nta = contact_points(params.profile.spacing_in, params.profile.contact_length_in);
    return {contact_average(raw.right_in, nta), contact_average(raw.left_in, nta)};
}

}  // namespace sweep::models::dymol
