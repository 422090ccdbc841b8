// Reading a model's JSON input into typed structs, with errors that name the JSON pointer and the
// expected type or range. Models use this at their boundary (one parse function per model); the
// physics takes the resulting structs.
//
//   sweep::InputView in(json, "");              // root of the model input
//   double h = in.number("height_in", {.min = 0.0, .min_exclusive = true});
//   auto cars = in.array("consist");           // vector<InputView>, pointers "/consist/0", ...
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/error.hpp"

namespace sweep {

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

    const nlohmann::json& json() const noexcept { return *value_; }
    const std::string& pointer() const noexcept { return pointer_; }
    std::string pointer_to(std::string_view key) const;  // pointer + "/" + escaped key

    bool has(std::string_view key) const;

    // Required fields (throw InputError "/p/key: missing required field (expected a number ...)")
    double number(std::string_view key, const Range& range = {}) const;
    long long integer(std::string_view key, const Range& range = {}) const;
    bool boolean(std::string_view key) const;
    std::string string(std::string_view key) const;
    std::string choice(std::string_view key, const std::vector<std::string>& choices) const;

    // Optional fields with a default.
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

    // Rejects any key not in `known` (with a did-you-mean), so typos never pass silently.
    void only(const std::vector<std::string_view>& known) const;

    [[noreturn]] void fail(std::string_view key, const std::string& message) const;
    [[noreturn]] void fail(const std::string& message) const;

private:
    template <class Expected>
    const nlohmann::json& field(std::string_view key, Expected&& expected) const;
    const nlohmann::json* present(std::string_view key) const;  // the value, or nullptr when absent or null

    const nlohmann::json* value_;
    std::string pointer_;
};

std::string json_type_name(const nlohmann::json& value);
std::string format_number(double value);  // 12 significant digits, %g style: 2, 0.005, -1.5e-07
std::string escape_pointer_token(std::string_view token);
// The closest candidate by edit distance, if it is close enough to be a plausible typo.
std::optional<std::string> did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sweep
