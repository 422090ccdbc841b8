// Dotted parameter paths into a model input: "obstacle.height_in", "cars[5].weight_kips".
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace sweep {

class ParamPath {
public:
    using Token = std::variant<std::string, std::size_t>;  // object key or array index

    // Throws InputError(pointer_for_errors, ...) on a malformed path.
    static ParamPath parse(std::string_view text, const std::string& pointer_for_errors);

    const std::string& text() const noexcept { return text_; }
    const std::vector<Token>& tokens() const noexcept { return tokens_; }
    std::string pattern() const;  // indices replaced by "[]": "cars[].weight_kips"
    std::string pointer() const;  // RFC 6901: "/cars/5/weight_kips"

    // Sets `value` at this path inside `target`, creating objects on the way; array elements must
    // exist. Throws std::out_of_range with a readable message otherwise.
    void assign(nlohmann::json& target, const nlohmann::json& value) const;

private:
    std::string text_;
    std::vector<Token> tokens_;
};

// Objects merge key by key, recursively; anything else (arrays included) replaces.
void deep_merge(nlohmann::json& target, const nlohmann::json& patch);

}  // namespace sweep
