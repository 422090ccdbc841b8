#include "sweep/id_ranges.hpp"

namespace sweep {

std::string id_ranges(const std::vector<std::uint64_t>& sorted, std::string_view separator, std::size_t limit) {
    std::string out;
    std::size_t i = 0;
    for (std::size_t shown = 0; i < sorted.size() && shown < limit; ++shown) {
        std::size_t j = i;
        while (j + 1 < sorted.size() && sorted[j + 1] == sorted[j] + 1) ++j;
        if (!out.empty()) out += separator;
        out += std::to_string(sorted[i]);
        if (j > i) {
            out += '-';  // (not "-" + to_string: GCC 12 warns of a false -Wrestrict there)
            out += std::to_string(sorted[j]);
        }
        i = j + 1;
    }
    if (i < sorted.size()) out += std::string(separator) + "...";
    return out;
}

}  // namespace sweep
