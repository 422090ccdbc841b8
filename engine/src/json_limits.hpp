// Bounds on what a study (and the $ref files it inlines) may hold, so that a hostile or broken
// study fails at once with a clear message instead of exhausting the stack, the memory or the
// user's patience. Every limit is checked while the file is read or the $refs are expanded,
// before the work it bounds is done.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace sweep::json_limits {

inline constexpr std::uintmax_t max_file_bytes = 8u << 20;     // one study or $ref file
inline constexpr int max_depth = 64;                           // nested arrays and objects in one file
inline constexpr std::size_t max_string_bytes = 64u << 10;     // one string or key
inline constexpr std::size_t max_ref_inlines = 1000;           // $refs inlined for one study (repeats count)
inline constexpr std::uintmax_t max_ref_bytes = 8u << 20;      // bytes of all inlined $ref files together

// The file's text, at most max_file_bytes of it (a larger file throws, naming `file`).
// False when the file cannot be opened (the caller names it in its own words).
bool read_bounded(const std::filesystem::path& file, std::string& text);

// Throws when a file of `bytes` is larger than max_file_bytes.
void check_size(std::uintmax_t bytes, const std::filesystem::path& file);

// JSON text to a document, failing on a container nested deeper than max_depth (with its line
// and column) without building it; syntax errors keep nlohmann's parse_error.
nlohmann::json parse_bounded(const std::string& text, const std::filesystem::path& file);

// Throws when the string (or key) at `pointer` of `file` is longer than max_string_bytes.
void check_string(const std::string& value, const std::filesystem::path& file, const std::string& pointer,
                  const char* what);

}  // namespace sweep::json_limits
