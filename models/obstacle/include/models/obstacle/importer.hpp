// `sweep import obs78b-vehicle FILE`: the original fixed-format OBS78B vehicle file (Table III.A.1,
// listing READs L1865-1901: formats 3A5, 10I2, 10F7.2) into the vehicle JSON of this model.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "sweep/model.hpp"

namespace sweep::models::obstacle {

// Reads the text of a vehicle file; `file` names it in errors ("FILE: line N: ...").
nlohmann::json read_obs78b_vehicle(const std::string& text, const std::string& file);
nlohmann::json read_obs78b_vehicle_file(const std::filesystem::path& file);

sweep::Importer obs78b_vehicle_importer();

}  // namespace sweep::models::obstacle
