#include "json_limits.hpp"

#include <fstream>

#include "sweep/error.hpp"

namespace sweep::json_limits {
namespace fs = std::filesystem;
namespace {

struct TooDeep {};

// Line and column of the first container opened deeper than max_depth. Called only once the
// parser reached that point, so the text before it is valid JSON and the scan is exact.
std::string position_of_excess(const std::string& text) {
    std::size_t line = 1, column = 0;
    int depth = 0;
    bool in_string = false, escaped = false;
    for (const char c : text) {
        if (c == '\n') { ++line; column = 0; } else { ++column; }
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_depth) break;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

bool read_bounded(const fs::path& file, std::string& text) {
    std::ifstream in(file, std::ios::binary);
    if (!in || fs::is_directory(file)) return false;
    // Chunks up to one past the limit: /dev/zero and pipes have no size to ask for beforehand.
    text.clear();
    char chunk[1 << 16];
    while (in && text.size() <= max_file_bytes) {
        in.read(chunk, sizeof chunk);
        text.append(chunk, static_cast<std::size_t>(in.gcount()));
    }
    check_size(text.size(), file);
    return true;
}

void check_size(std::uintmax_t bytes, const fs::path& file) {
    if (bytes <= max_file_bytes) return;
    throw FileInputError(file.string(), "", "the file is larger than " + std::to_string(max_file_bytes >> 20) + " MiB (" +
                                                std::to_string(max_file_bytes) + " bytes), the limit for a study or $ref file");
}

nlohmann::json parse_bounded(const std::string& text, const fs::path& file) {
    // nlohmann's parser is iterative, but everything after it (dump, merge, $ref expansion)
    // recurses: the depth is stopped here, when the container opens.
    const auto guard = [](int depth, nlohmann::json::parse_event_t event, nlohmann::json&) {
        const bool opens = event == nlohmann::json::parse_event_t::object_start ||
                           event == nlohmann::json::parse_event_t::array_start;
        if (opens && depth >= max_depth) throw TooDeep{};
        return true;
    };
    check_size(text.size(), file);  // a study given as text (not read by read_bounded)
    try {
        return nlohmann::json::parse(text, guard);
    } catch (const TooDeep&) {
        throw FileInputError(file.string(), position_of_excess(text),
                             "arrays and objects nested deeper than " + std::to_string(max_depth) +
                                 " levels (the limit for a study or $ref file)");
    }
}

void check_string(const std::string& value, const fs::path& file, const std::string& pointer, const char* what) {
    if (value.size() <= max_string_bytes) return;
    throw FileInputError(file.string(), pointer, std::string(what) + " of " + std::to_string(value.size()) +
                                                     " bytes, longer than the limit of " + std::to_string(max_string_bytes) +
                                                     " bytes");
}

}  // namespace sweep::json_limits
