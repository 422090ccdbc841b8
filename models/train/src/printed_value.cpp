// A printed quantity of one OUTP record by its listing name.
#include <limits>
#include <utility>

#include "models/train/simulation.hpp"

namespace sweep::models::train {

double printed_value(const PrintRecord& record, DegreesOfFreedom dof, int nc, std::string_view name, int index) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (index < 1 || index > nc + 1) return nan;
    const auto i = static_cast<std::size_t>(index);
    static const char* body[] = {"X", "DX", "Y", "DY", "TH", "DTH"};
    for (std::size_t k = 0; k < 6; ++k) {
        if (name == body[k]) return index <= nc ? record.y[6 * (i - 1) + k] : nan;
    }
    const bool coupler_force = name == "P" || name == "V";
    if (index > nc && !coupler_force) return nan;
    const std::size_t per = static_cast<std::size_t>(states_per_car(dof) - 6);
    const std::size_t base = 6 * static_cast<std::size_t>(nc) + per * (i - 1);
    std::size_t lading = 0;
    if (has_lading(dof)) {
        if (name == "XL") return record.y[base];
        if (name == "DXL") return record.y[base + 1];
        lading = 2;
    }
    if (has_trucks(dof)) {
        static const char* trucks[] = {"XF", "DXF", "XR", "DXR"};
        for (std::size_t k = 0; k < 4; ++k) {
            if (name == trucks[k]) return record.y[base + lading + k];
        }
    }
    const ForceTable& f = record.forces;
    const std::pair<const char*, const std::vector<double>*> table[] = {
        {"P", &f.p},   {"V", &f.v},   {"X1", &f.x1}, {"X2", &f.x2}, {"XC", &f.xc}, {"FL", &f.fl}, {"FH", &f.fh},
        {"RH", &f.rh}, {"FT", &f.ft}, {"RT", &f.rt}, {"FD", &f.fd}, {"RD", &f.rd}, {"SP", &f.sp}};
    for (const auto& [key, values] : table) {
        if (name == key) return (*values)[i];
    }
    return nan;
}

}  // namespace sweep::models::train
