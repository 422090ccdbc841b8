#include "models/common/number_text.hpp"

#include <cmath>
#include <cstdio>

namespace sweep::models {
namespace {

std::string right_justify(const std::string& text, int width) {
    const auto w = static_cast<std::size_t>(width);
    if (text.size() > w) return std::string(w, '*');
    return std::string(w - text.size(), ' ') + text;
}

}  // namespace

std::string fortran_f(double value, int width, int decimals) {
    if (!std::isfinite(value)) return std::string(static_cast<std::size_t>(width), '*');
    std::string digits = fixed(std::fabs(value), decimals);  // magnitude, rounded to `decimals`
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

std::string fixed(double value, int decimals) {
    char buffer[352];  // the largest double printed with up to 32 decimals
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

std::string general(double value, int significant) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
    return buffer;
}

}  // namespace sweep::models
