#include "sweep/json_path.hpp"

#include <cctype>
#include <stdexcept>

#include "sweep/error.hpp"
#include "sweep/input.hpp"

namespace sweep {

ParamPath ParamPath::parse(std::string_view text, const std::string& pointer_for_errors) {
    ParamPath path;
    path.text_ = std::string(text);
    auto bad = [&](const std::string& why) -> ParamPath {
        throw InputError(pointer_for_errors, "malformed parameter path \"" + std::string(text) + "\": " + why +
                                                 " (expected keys separated by '.', with [N] for array elements)");
    };
    std::size_t i = 0;
    bool expect_key = true;
    while (i < text.size()) {
        if (text[i] == '[') {
            const auto close = text.find(']', i);
            if (close == std::string_view::npos || close == i + 1) return bad("unclosed or empty [ ]");
            std::size_t index = 0;
            for (std::size_t k = i + 1; k < close; ++k) {
                if (!std::isdigit(static_cast<unsigned char>(text[k]))) return bad("array index must be a whole number");
                index = index * 10 + static_cast<std::size_t>(text[k] - '0');
            }
            if (path.tokens_.empty()) return bad("a path cannot start with an index");
            path.tokens_.emplace_back(index);
            i = close + 1;
            expect_key = false;
            continue;
        }
        if (text[i] == '.') {
            if (expect_key) return bad("empty key");
            ++i;
            expect_key = true;
            continue;
        }
        if (!expect_key) return bad("expected '.' or '[' after an index");
        std::size_t end = i;
        while (end < text.size() && text[end] != '.' && text[end] != '[') ++end;
        path.tokens_.emplace_back(std::string(text.substr(i, end - i)));
        i = end;
        expect_key = false;
    }
    if (path.tokens_.empty() || expect_key) return bad("empty key");
    return path;
}

std::string ParamPath::pattern() const {
    std::string out;
    for (const auto& token : tokens_) {
        if (const auto* key = std::get_if<std::string>(&token)) {
            if (!out.empty()) out += '.';
            out += *key;
        } else {
            out += "[]";
        }
    }
    return out;
}

std::string ParamPath::pointer() const {
    std::string out;
    for (const auto& token : tokens_) {
        out += '/';
        if (const auto* key = std::get_if<std::string>(&token)) out += escape_pointer_token(*key);
        else out += std::to_string(std::get<std::size_t>(token));
    }
    return out;
}

void ParamPath::assign(nlohmann::json& target, const nlohmann::json& value) const {
    nlohmann::json* node = &target;
    for (const auto& token : tokens_) {
        if (const auto* key = std::get_if<std::string>(&token)) {
            if (node->is_null()) *node = nlohmann::json::object();
            if (!node->is_object()) throw std::out_of_range("\"" + text_ + "\": \"" + *key + "\" is inside a non-object");
            node = &(*node)[*key];
        } else {
            const auto index = std::get<std::size_t>(token);
            if (!node->is_array()) throw std::out_of_range("\"" + text_ + "\": indexing a value that is not an array");
            if (index >= node->size()) {
                throw std::out_of_range("\"" + text_ + "\": index " + std::to_string(index) + " past the end of an array of " +
                                        std::to_string(node->size()));
            }
            node = &(*node)[index];
        }
    }
    *node = value;
}

void deep_merge(nlohmann::json& target, const nlohmann::json& patch) {
    if (!patch.is_object() || !target.is_object()) {
        target = patch;
        return;
    }
    for (const auto& [key, value] : patch.items()) {
        auto it = target.find(key);
        if (it == target.end()) target[key] = value;
        else deep_merge(*it, value);
    }
}

}  // namespace sweep
