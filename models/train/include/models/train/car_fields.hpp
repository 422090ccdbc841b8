// The per-car parameters as one table: JSON key, FORTRAN name, unit, range, default and meaning.
// The input reader, the parameter declarations and the deck importer all read this table, so a
// field is named, documented and range-checked in exactly one place.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "models/train/params.hpp"
#include "sweep/input.hpp"

namespace sweep::models::train {

struct CarField {
    std::string_view key;          // JSON key, unit in the name ("weight_kips")
    std::string_view fortran;      // the listing's array name ("W")
    std::string_view unit;         // "kips", "in", "kips/in", "kip*in*s^2", "1", ...
    double Car::*member;
    Range range;                   // accepted values (divisors are > 0)
    std::optional<double> fallback;  // default when a car type omits it (nullopt: required)
    std::string_view description;
};

// Every field of Car, in the §5.1 card order (W WL WT C B H E RMI UK DK HL DST HCS TVK BK TST TF CVK
// CVF VCS RLK RLF THK THF). TF appears twice: as a Coulomb force and as a viscous rate, and the run
// uses the one that matches options.truck_friction.
const std::vector<CarField>& car_fields();

// The field read for TF under a given friction option.
const CarField& truck_friction_field(TruckFriction friction);

}  // namespace sweep::models::train
