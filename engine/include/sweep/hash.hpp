#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace sweep {

std::string sha256_hex(std::string_view data);      // FIPS 180-4, lower-case hex
std::uint64_t fnv1a64(std::string_view data);       // point hashes: fast, stable across platforms

}  // namespace sweep
