#include "sweep/input.hpp"

#include "sweep/input_declarations.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sweep {
namespace {

std::string quote(std::string_view s) {
    std::string out;
    out.reserve(s.size() + 2);
    out.append(1, '"').append(s).append(1, '"');
    return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// Equality with the cheap tests first: models check every object's keys against their known names
// every run, and most pairs differ in length or first letter.
bool same_name(std::string_view a, std::string_view b) {
    return a.size() == b.size() && (a.empty() || a[0] == b[0]) && a == b;
}

bool needs_escape(std::string_view token) {
    for (char c : token)
        if (c == '~' || c == '/') return true;
    return false;
}

}  // namespace

bool Range::contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (min && (min_exclusive ? !(v > *min) : !(v >= *min))) return false;
    if (max && (max_exclusive ? !(v < *max) : !(v <= *max))) return false;
    return true;
}

std::string Range::describe() const {
    if (min && max) {
        return std::string("in ") + (min_exclusive ? "(" : "[") + format_number(*min) + ", " +
               format_number(*max) + (max_exclusive ? ")" : "]");
    }
    if (min) return (min_exclusive ? "> " : ">= ") + format_number(*min);
    if (max) return (max_exclusive ? "< " : "<= ") + format_number(*max);
    return "";
}

namespace {
// "a number > 0", or just "a number" when unbounded
std::string expected(const char* what, const Range& range) {
    const auto bounds = range.describe();
    return bounds.empty() ? std::string(what) : std::string(what) + " " + bounds;
}
}  // namespace

std::string format_number(double v) {
    std::ostringstream out;
    out.precision(12);
    out << v;
    return out.str();
}

std::string json_type_name(const nlohmann::json& value) {
    switch (value.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned: return "an integer";
    case nlohmann::json::value_t::number_float: return "a number";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::object: return "an object";
    default: return "an unsupported value";
    }
}

std::string escape_pointer_token(std::string_view token) {
    if (!needs_escape(token)) return std::string(token);
    std::string out;
    for (char c : token) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

std::optional<std::string> did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
    std::optional<std::string> best;
    std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
    for (const auto& c : candidates) {
        const std::size_t d = edit_distance(word, c);
        if (d < best_distance) {
            best_distance = d;
            best = c;
        }
    }
    return best;
}

InputView::InputView(const nlohmann::json& value, std::string pointer)
    : value_(&value), pointer_(std::move(pointer)) {}

// Built for every nested object a model reads (each run), so one allocation on the common path.
std::string InputView::pointer_to(std::string_view key) const {
    std::string out;
    out.reserve(pointer_.size() + 1 + key.size());
    out.append(pointer_).append(1, '/');
    if (!needs_escape(key)) return out.append(key);
    return out.append(escape_pointer_token(key));
}

bool InputView::has(std::string_view key) const {
    if (decls_) decls_->child(node_, key);  // asking for an undeclared key is a slip in the model
    return present(key) != nullptr;
}

void InputView::fail(std::string_view key, const std::string& message) const {
    throw InputError(pointer_to(key), message);
}

void InputView::fail(const std::string& message) const { throw InputError(pointer_, message); }

// The field's value; the "expected ..." text is built only when the field is missing (models read
// their whole input every run, so nothing here may format strings on the success path).
template <class Expected>
const nlohmann::json& InputView::field(std::string_view key, Expected&& expected) const {
    if (!value_->is_object()) {
        throw InputError(pointer_, "expected an object, got " + json_type_name(*value_));
    }
    auto it = value_->find(key);
    if (it == value_->end() || it->is_null()) {
        fail(key, "missing required field (expected " + std::string(expected()) + ")");
    }
    return *it;
}

namespace {

template <class Pointer>
double checked_number(const nlohmann::json& v, Pointer&& pointer, const Range& range) {
    if (!v.is_number()) {
        throw InputError(pointer(), "expected " + expected("a number", range) + ", got " + json_type_name(v));
    }
    const double x = v.get<double>();
    if (!range.contains(x)) {
        throw InputError(pointer(), "value " + format_number(x) + " out of range (expected " + expected("a number", range) + ")");
    }
    return x;
}

template <class Pointer>
long long checked_integer(const nlohmann::json& v, Pointer&& pointer, const Range& range) {
    const bool integral_float = v.is_number_float() && std::floor(v.get<double>()) == v.get<double>();
    if (!v.is_number_integer() && !v.is_number_unsigned() && !integral_float) {
        throw InputError(pointer(), "expected " + expected("an integer", range) + ", got " + json_type_name(v));
    }
    const double x = v.get<double>();
    if (!range.contains(x)) {
        throw InputError(pointer(), "value " + format_number(x) + " out of range (expected " + expected("an integer", range) + ")");
    }
    return static_cast<long long>(x);
}

std::string choice_list(const std::vector<std::string>& choices) {
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + quote(c);
    return list;
}

}  // namespace

double InputView::number(std::string_view key, const Range& range) const {
    const Read r = read(key, ValueType::number, range);
    const nlohmann::json* v = present(key);
    if (!v && r.fallback) return r.fallback->get<double>();
    const auto& value = v ? *v : field(key, [&] { return expected("a number", *r.range); });
    return checked_number(value, [&] { return pointer_to(key); }, *r.range);
}

long long InputView::integer(std::string_view key, const Range& range) const {
    const Read r = read(key, ValueType::integer, range);
    const nlohmann::json* v = present(key);
    if (!v && r.fallback) return r.fallback->get<long long>();
    const auto& value = v ? *v : field(key, [&] { return expected("an integer", *r.range); });
    return checked_integer(value, [&] { return pointer_to(key); }, *r.range);
}

bool InputView::boolean(std::string_view key) const {
    const Read r = read(key, ValueType::boolean, {});
    const nlohmann::json* v = present(key);
    if (!v && r.fallback) return r.fallback->get<bool>();
    const auto& value = v ? *v : field(key, [] { return "a boolean"; });
    if (!value.is_boolean()) fail(key, "expected a boolean, got " + json_type_name(value));
    return value.get<bool>();
}

std::string InputView::string(std::string_view key) const {
    const Read r = read(key, ValueType::string, {});
    if (r.choices && !r.choices->empty()) return choice(key);
    const nlohmann::json* v = present(key);
    if (!v && r.fallback) return r.fallback->get<std::string>();
    const auto& value = v ? *v : field(key, [] { return "a string"; });
    if (!value.is_string()) fail(key, "expected a string, got " + json_type_name(value));
    return value.get<std::string>();
}

std::string InputView::choice(std::string_view key, const std::vector<std::string>& given) const {
    const Read r = read(key, ValueType::string, {});
    if (decls_ && !given.empty()) misuse(r.node, "its choices are declared: read it without them");
    if (decls_ && r.choices->empty()) misuse(r.node, "declares no choices: read it with string()");
    if (!decls_ && given.empty()) throw std::logic_error("choice(\"" + std::string(key) + "\") without choices, read without declarations");
    const auto& choices = decls_ ? *r.choices : given;
    const nlohmann::json* present_value = present(key);
    if (!present_value && r.fallback) return r.fallback->get<std::string>();
    const auto& v = present_value ? *present_value : field(key, [&] { return "one of " + choice_list(choices); });
    if (!v.is_string()) fail(key, "expected one of " + choice_list(choices) + ", got " + json_type_name(v));
    const auto& s = v.get_ref<const std::string&>();
    if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
        fail(key, "unknown value " + quote(s) + " (expected one of " + choice_list(choices) + ")");
    }
    return s;
}

// The optional fields look the key up once (not has() and then number()): models read them every run.
const nlohmann::json* InputView::present(std::string_view key) const {
    if (!value_->is_object()) return nullptr;
    const auto it = value_->find(key);
    return it == value_->end() || it->is_null() ? nullptr : &*it;
}

double InputView::number_or(std::string_view key, double fallback, const Range& range) const {
    const Read r = read(key, ValueType::number, range);
    if (r.fallback) misuse(r.node, "its default is declared: read it with number()");
    const nlohmann::json* v = present(key);
    return v ? checked_number(*v, [&] { return pointer_to(key); }, *r.range) : fallback;
}

long long InputView::integer_or(std::string_view key, long long fallback, const Range& range) const {
    const Read r = read(key, ValueType::integer, range);
    if (r.fallback) misuse(r.node, "its default is declared: read it with integer()");
    const nlohmann::json* v = present(key);
    return v ? checked_integer(*v, [&] { return pointer_to(key); }, *r.range) : fallback;
}

bool InputView::boolean_or(std::string_view key, bool fallback) const {
    const Read r = read(key, ValueType::boolean, {});
    if (r.fallback) misuse(r.node, "its default is declared: read it with boolean()");
    return has(key) ? boolean(key) : fallback;
}

std::string InputView::string_or(std::string_view key, std::string fallback) const {
    const Read r = read(key, ValueType::string, {});
    if (r.fallback) misuse(r.node, "its default is declared: read it with string()");
    return has(key) ? string(key) : fallback;
}

InputView InputView::object(std::string_view key) const {
    std::uint32_t node = 0;
    if (const nlohmann::json* fallback = container(key, ValueType::object, node); fallback && !present(key)) {
        return child(*fallback, pointer_to(key), node);
    }
    const auto& v = field(key, [] { return "an object"; });
    if (!v.is_object()) fail(key, "expected an object, got " + json_type_name(v));
    return child(v, pointer_to(key), node);
}

std::optional<InputView> InputView::optional_object(std::string_view key) const {
    if (!has(key)) return std::nullopt;
    return object(key);
}

std::vector<InputView> InputView::array(std::string_view key, std::size_t min_size) const {
    std::uint32_t node = 0;
    const nlohmann::json* fallback = container(key, ValueType::array, node);
    const auto& v = fallback && !present(key) ? *fallback : field(key, [] { return "an array"; });
    if (!v.is_array()) fail(key, "expected an array, got " + json_type_name(v));
    if (v.size() < min_size) {
        fail(key, "expected an array of at least " + std::to_string(min_size) + " elements, got " +
                      std::to_string(v.size()));
    }
    std::optional<std::uint32_t> element;
    if (decls_ && !decls_->open(node)) element = decls_->find_child(node, "[]");
    if (element && !v.empty()) decls_->mark_read(*element);
    std::vector<InputView> out;
    out.reserve(v.size());
    const std::string base = pointer_to(key);
    for (std::size_t i = 0; i < v.size(); ++i) {
        out.emplace_back(v[i], base + "/" + std::to_string(i), element ? decls_ : nullptr, element.value_or(0));
    }
    return out;
}

std::vector<double> InputView::numbers(std::string_view key, const Range& range, std::size_t min_size) const {
    std::vector<double> out;
    for (const auto& element : array(key, min_size)) out.push_back(element.as_number(range));
    return out;
}

double InputView::as_number(const Range& range) const {
    const Range* r = &range;
    if (decls_) {
        const auto& n = decls_->node(node_);
        if (!n.decl || n.decl->type != ValueType::number) misuse(node_, "is not declared a number");
        if (range.min || range.max) misuse(node_, "its range is declared: read it without one");
        decls_->mark_read(node_);
        r = &n.range;
    }
    return checked_number(*value_, [&]() -> const std::string& { return pointer_; }, *r);
}

void InputView::only(const std::vector<std::string_view>& known) const {
    if (!value_->is_object()) throw InputError(pointer_, "expected an object, got " + json_type_name(*value_));
    for (const auto& [key, unused] : value_->items()) {
        const std::string_view field = key;  // clang 14 (the fuzz build) cannot capture a structured binding
        if (std::any_of(known.begin(), known.end(), [&](std::string_view name) { return same_name(name, field); })) continue;
        std::vector<std::string> candidates(known.begin(), known.end());
        std::string message = "unknown field " + quote(key);
        if (auto guess = did_you_mean(key, candidates)) message += " (did you mean " + quote(*guess) + "?)";
        fail(key, message);
    }
}

}  // namespace sweep
