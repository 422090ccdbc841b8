// The DYMOL model input: JSON -> Params in one place, with errors naming the JSON pointer.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include "models/dymol/params.hpp"
#include "models/dymol/profile_file.hpp"
#include "sweep/input.hpp"

namespace sweep::models::dymol {

// Parses and validates every field and cross-field rule that needs no file (throws InputError).
Params parse_params(const nlohmann::json& input);
// The same, read through `root`: a view of the model's declarations (sweep/input_declarations.hpp),
// e.g. one that records what is read.
Params parse_params(const InputView& root);

// Reads the measured profile named by params (if any) and checks it against the input: throws
// InputError at /profile/measured/file naming the file (missing, unreadable, wrong spacing) or at
// /profile/length_in (longer than the file).
std::optional<ProfileData> load_measured_profile(const Params& params);

}  // namespace sweep::models::dymol
