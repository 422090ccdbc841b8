// Reading a model's JSON input into typed structs, with errors that name the JSON pointer and the
// expected type or range. Models use this at their boundary (one parse function per model); the
// physics takes the resulting structs.
//
//   sweep::InputView in(json, "");              // root of the model input
//   double h = in.number("height_in", {.min = 0.0, .min_exclusive = true});
//   auto cars = in.array("consist");           // vector<InputView>, pointers "/consist/0", ...
//
// A model reads its own input through its declarations instead (sweep/input_declarations.hpp): a
// view built by InputDeclarations::view() takes each field's range, default and choices from the
// ParameterDecl of its path, so the model writes `in.number("height_in")` and states no bound.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/error.hpp"

namespace sweep {

class InputDeclarations;
struct ParameterDecl;
enum class ValueType;

struct Range {
    std::optional<double> min;
    std::optional<double> max;
    bool min_exclusive = false;
    bool max_exclusive = false;

    bool contains(double v) const;
    std::string describe() const;  // e.g. "> 0", "in [0, 90]"
};

class InputView {
public:
    InputView(const nlohmann::json& value, std::string pointer);
    // A view read through declarations (see InputDeclarations::view); `node` is its path's entry.
    InputView(const nlohmann::json& value, std::string pointer, const InputDeclarations* decls, std::uint32_t node);

    const nlohmann::json& json() const noexcept { return *value_; }
    const std::string& pointer() const noexcept { return pointer_; }
    std::string pointer_to(std::string_view key) const;  // pointer + "/" + escaped key

    bool has(std::string_view key) const;
    bool declared() const noexcept { return decls_ != nullptr; }

    // Required fields (throw InputError "/p/key: missing required field (expected a number ...)").
    // Read through declarations, a range or choice list comes from the declaration (giving one
    // too is a std::logic_error) and a declared default is returned for an absent field.
    double number(std::string_view key, const Range& range = {}) const;
    long long integer(std::string_view key, const Range& range = {}) const;
    bool boolean(std::string_view key) const;
    std::string string(std::string_view key) const;
    std::string choice(std::string_view key, const std::vector<std::string>& choices = {}) const;

    // Optional fields with a default the code computes (a declared default is read with the
    // required readers above: giving another here is a std::logic_error).
    double number_or(std::string_view key, double fallback, const Range& range = {}) const;
    long long integer_or(std::string_view key, long long fallback, const Range& range = {}) const;
    bool boolean_or(std::string_view key, bool fallback) const;
    std::string string_or(std::string_view key, std::string fallback) const;

    InputView object(std::string_view key) const;
    std::optional<InputView> optional_object(std::string_view key) const;
    std::vector<InputView> array(std::string_view key, std::size_t min_size = 0) const;
    std::vector<double> numbers(std::string_view key, const Range& range = {}, std::size_t min_size = 0) const;

    // This view as a value (for array elements that are plain numbers).
    double as_number(const Range& range = {}) const;
    // A field declared `any`: its value, else its declared default, else nullptr.
    const nlohmann::json* value(std::string_view key) const;
    // This view's JSON read through the declarations of `like` (a car type holding the fields of
    // a consist entry).
    InputView declared_like(const InputView& like) const;
    // The declaration of `key` (for a message that names its bounds with another field's value);
    // std::logic_error when this view is undeclared or `key` is not declared.
    const ParameterDecl& declaration(std::string_view key) const;

    // Rejects any key not in `known` (with a did-you-mean), so typos never pass silently.
    void only(const std::vector<std::string_view>& known) const;
    // Read through declarations: rejects any key not declared below this view's path.
    void only() const;

    [[noreturn]] void fail(std::string_view key, const std::string& message) const;
    [[noreturn]] void fail(const std::string& message) const;

private:
    // What a read of `key` checks: the declared range, default and choices, or the caller's.
    struct Read {
        const Range* range;
        const nlohmann::json* fallback;  // the declared default (nullptr: none)
        const std::vector<std::string>* choices;
        std::uint32_t node;
    };
    Read read(std::string_view key, ValueType type, const Range& given) const;
    [[noreturn]] void misuse(std::uint32_t node, const std::string& what) const;
    InputView child(const nlohmann::json& value, std::string pointer, std::uint32_t node) const;
    const nlohmann::json* container(std::string_view key, ValueType type, std::uint32_t& node) const;

    template <class Expected>
    const nlohmann::json& field(std::string_view key, Expected&& expected) const;
    const nlohmann::json* present(std::string_view key) const;  // the value, or nullptr when absent or null

    const nlohmann::json* value_;
    std::string pointer_;
    const InputDeclarations* decls_ = nullptr;  // nullptr: an undeclared view (the engine's, or an open container)
    std::uint32_t node_ = 0;
};

std::string json_type_name(const nlohmann::json& value);
std::string format_number(double value);  // 12 significant digits, %g style: 2, 0.005, -1.5e-07
std::string escape_pointer_token(std::string_view token);
// The closest candidate by edit distance, if it is close enough to be a plausible typo.
std::optional<std::string> did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sweep
