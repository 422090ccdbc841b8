#include "models/common/fortran_cards.hpp"

#include <cctype>
#include <cstdlib>

#include "sweep/error.hpp"

namespace sweep::models::fortran {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The field's characters: blanks dropped, or nullopt for a blank between two characters when
// blanks are rejected.
std::optional<std::string> significant(std::string_view field, Blanks blanks) {
    const std::string_view text = trimmed(field);
    std::string out;
    for (char c : text) {
        if (!is_blank(c))
            out.push_back(c);
        else if (blanks == Blanks::rejected)
            return std::nullopt;
    }
    return out;
}

}  // namespace

std::vector<std::string> records(std::string_view text) {
    std::vector<std::string> out;
    for (std::size_t start = 0; start < text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string record(text.substr(start, end - start));
        if (!record.empty() && record.back() == '\r') record.pop_back();
        out.push_back(std::move(record));
        start = end + 1;
    }
    return out;
}

CardDeck::CardDeck(std::string_view text, std::string file) : file_(std::move(file)), cards_(records(text)) {}

bool CardDeck::only_blanks_left() const noexcept {
    for (std::size_t i = next_; i < cards_.size(); ++i) {
        if (!trimmed(cards_[i]).empty()) return false;
    }
    return true;
}

void CardDeck::fail_at(std::size_t line, const std::string& message) const {
    throw FileInputError(file_, "line " + std::to_string(line), message);
}

std::string_view field(std::string_view card, int first_column, int width) {
    const auto first = static_cast<std::size_t>(first_column - 1);
    if (first >= card.size()) return {};
    return card.substr(first, static_cast<std::size_t>(width));
}

std::string_view trimmed(std::string_view text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::optional<double> read_real(std::string_view field, int implied_decimals, Blanks blanks) {
    const auto chars = significant(field, blanks);
    if (!chars) return std::nullopt;
    const std::string& text = *chars;
    if (text.empty()) return 0.0;
    std::size_t i = 0;
    std::string mantissa;
    if (text[i] == '+' || text[i] == '-') mantissa.push_back(text[i++]);
    bool point = false;
    bool any_digit = false;
    for (; i < text.size(); ++i) {
        const char c = text[i];
        if (is_digit(c)) {
            mantissa.push_back(c);
            any_digit = true;
        } else if (c == '.' && !point) {
            mantissa.push_back(c);
            point = true;
        } else {
            break;
        }
    }
    if (!any_digit) return std::nullopt;
    long long exponent = 0;
    if (i < text.size()) {  // E, D or a bare sign, then the exponent's digits
        const char c = text[i];
        if (c == 'E' || c == 'e' || c == 'D' || c == 'd')
            ++i;
        else if (c != '+' && c != '-')
            return std::nullopt;
        std::string exp_text;
        if (i < text.size() && (text[i] == '+' || text[i] == '-')) exp_text.push_back(text[i++]);
        bool exp_digit = false;
        for (; i < text.size(); ++i) {
            if (!is_digit(text[i]) || exp_text.size() > 6) return std::nullopt;
            exp_text.push_back(text[i]);
            exp_digit = true;
        }
        if (!exp_digit) return std::nullopt;
        exponent = std::stoll(exp_text);
    }
    if (!point) exponent -= implied_decimals;
    const std::string normal = mantissa + "e" + std::to_string(exponent);
    return std::strtod(normal.c_str(), nullptr);
}

std::optional<long long> read_integer(std::string_view field, Blanks blanks) {
    const auto chars = significant(field, blanks);
    if (!chars) return std::nullopt;
    const std::string& text = *chars;
    if (text.empty()) return 0;
    std::size_t i = 0;
    if (text[0] == '+' || text[0] == '-') i = 1;
    if (i == text.size()) return std::nullopt;
    for (std::size_t k = i; k < text.size(); ++k) {
        if (!is_digit(text[k])) return std::nullopt;
    }
    if (text.size() - i > 18) return std::nullopt;
    return std::stoll(text);
}

}  // namespace sweep::models::fortran
