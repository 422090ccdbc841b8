// Sorted ids as runs of consecutive values: {0, 1, 2, 5, 7, 8} -> "0-2,5,7-8" (Slurm's --array
// syntax with separator ",", a message's with ", ").
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace sweep {

// At most `limit` runs, then the separator and "..." when more remain.
std::string id_ranges(const std::vector<std::uint64_t>& sorted, std::string_view separator,
                      std::size_t limit = std::numeric_limits<std::size_t>::max());

}  // namespace sweep
