#include "render.hpp"

#include <cctype>
#include <stdexcept>

namespace sweep::models::command {
namespace {

bool identifier_char(char c, bool first) {
    const auto u = static_cast<unsigned char>(c);
    return std::isalpha(u) || c == '_' || (!first && (std::isdigit(u) || c == '.'));
}

// Length of "{identifier}" starting at text[at] == '{', or 0 when it is not one.
std::size_t placeholder_length(const std::string& text, std::size_t at) {
    std::size_t end = at + 1;
    while (end < text.size() && identifier_char(text[end], end == at + 1)) ++end;
    if (end == at + 1 || end >= text.size() || text[end] != '}') return 0;
    return end - at + 1;
}

}  // namespace

std::string render(const std::string& text, const Lookup& lookup) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
            out += c;
            ++i;
            continue;
        }
        const std::size_t length = c == '{' ? placeholder_length(text, i) : 0;
        if (length == 0) {
            out += c;
            continue;
        }
        const std::string key = text.substr(i + 1, length - 2);
        auto value = lookup(key);
        if (!value) throw std::invalid_argument("unknown placeholder {" + key + "}");
        out += *value;
        i += length - 1;
    }
    return out;
}

std::optional<std::string> value_text(const json& input, const std::string& dotted_path) {
    const json* node = &input;
    std::size_t start = 0;
    while (start <= dotted_path.size()) {
        const std::size_t dot = dotted_path.find('.', start);
        const std::string part = dotted_path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        if (node->is_object()) {
            auto it = node->find(part);
            if (it == node->end()) return std::nullopt;
            node = &*it;
        } else if (node->is_array() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos) {
            const std::size_t index = std::stoul(part);
            if (index >= node->size()) return std::nullopt;
            node = &(*node)[index];
        } else {
            return std::nullopt;
        }
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    return node->is_string() ? node->get<std::string>() : node->dump();
}

}  // namespace sweep::models::command
