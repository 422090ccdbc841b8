#include "models/obstacle/table/fortran_io.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace sweep::obstacle_table {

namespace {

std::string right_justify(const std::string& text, int width) {
    const auto w = static_cast<std::size_t>(width);
    if (text.size() > w) return std::string(w, '*');
    return std::string(w - text.size(), ' ') + text;
}

std::string without_blanks(std::string_view field) {
    std::string out;
    for (char c : field) {
        if (c != ' ' && c != '\t') out.push_back(c);
    }
    return out;
}

}  // namespace

std::string fortran_f(double value, int width, int decimals) {
    if (!std::isfinite(value)) return std::string(static_cast<std::size_t>(width), '*');
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::fabs(value));
    std::string digits = buffer;  // magnitude, rounded to `decimals`
    bool rounds_to_zero = true;
    for (char c : digits) {
        if (c >= '1' && c <= '9') rounds_to_zero = false;
    }
    // Leading zero dropped for 0 < |v| < 1 (what the Appendix D tables print); kept for a zero.
    if (!rounds_to_zero && digits.size() > 1 && digits[0] == '0' && digits[1] == '.') digits.erase(0, 1);
    const std::string text = (value < 0.0 ? "-" : "") + digits;
    return right_justify(text, width);
}

std::string fortran_i(long long value, int width) { return right_justify(std::to_string(value), width); }

std::string_view fortran_field(std::string_view line, int first_column, int width) {
    const auto first = static_cast<std::size_t>(first_column - 1);
    if (first >= line.size()) return {};
    return line.substr(first, static_cast<std::size_t>(width));
}

std::optional<double> read_fortran_real(std::string_view field, int decimals) {
    const std::string text = without_blanks(field);
    if (text.empty()) return 0.0;
    // sign, digits with at most one '.', optional exponent E/D[sign]digits
    std::size_t i = 0;
    std::string mantissa;
    if (text[i] == '+' || text[i] == '-') mantissa.push_back(text[i++]);
    bool point = false;
    bool any_digit = false;
    for (; i < text.size(); ++i) {
        const char c = text[i];
        if (std::isdigit(static_cast<unsigned char>(c))) {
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
    if (i < text.size()) {
        const char c = text[i];
        if (c == 'E' || c == 'e' || c == 'D' || c == 'd') ++i;
        else if (c != '+' && c != '-') return std::nullopt;
        std::string exp_text;
        if (i < text.size() && (text[i] == '+' || text[i] == '-')) exp_text.push_back(text[i++]);
        bool exp_digit = false;
        for (; i < text.size(); ++i) {
            if (!std::isdigit(static_cast<unsigned char>(text[i]))) return std::nullopt;
            exp_text.push_back(text[i]);
            exp_digit = true;
        }
        if (!exp_digit) return std::nullopt;
        exponent = std::stoll(exp_text);
    }
    if (!point) exponent -= decimals;  // implied decimals
    const std::string normal = mantissa + "e" + std::to_string(exponent);
    return std::strtod(normal.c_str(), nullptr);
}

std::optional<long long> read_fortran_int(std::string_view field) {
    const std::string text = without_blanks(field);
    if (text.empty()) return 0;
    std::size_t i = 0;
    if (text[0] == '+' || text[0] == '-') i = 1;
    if (i == text.size()) return std::nullopt;
    for (std::size_t k = i; k < text.size(); ++k) {
        if (!std::isdigit(static_cast<unsigned char>(text[k]))) return std::nullopt;
    }
    if (text.size() - i > 18) return std::nullopt;
    return std::stoll(text);
}

}  // namespace sweep::obstacle_table
