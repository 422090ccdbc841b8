#include "decimal_grid.hpp"

#include <charconv>
#include <cmath>
#include <algorithm>
#include <string>

namespace sweep::decimal_grid {
namespace {

struct Decimal {
    Int mantissa = 0;  // value = mantissa * 10^exponent
    int exponent = 0;
};

// The shortest decimal that reads back as `v` (std::to_chars' round-trip guarantee).
std::optional<Decimal> shortest(double v) {
    if (!std::isfinite(v)) return std::nullopt;
    char buffer[40];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::scientific).ptr;
    const std::string text(buffer, end);  // "-1.2345e+02"
    const auto e = text.find('e');
    Decimal d;
    int fraction_digits = 0;
    bool after_point = false;
    for (std::size_t i = 0; i < e; ++i) {
        const char c = text[i];
        if (c == '.') after_point = true;
        if (c < '0' || c > '9') continue;
        d.mantissa = d.mantissa * 10 + (c - '0');
        if (after_point) ++fraction_digits;
    }
    if (text[0] == '-') d.mantissa = -d.mantissa;
    d.exponent = std::stoi(text.substr(e + 1)) - fraction_digits;
    return d;
}

std::optional<Int> scaled(const Decimal& d, int exponent) {
    Int m = d.mantissa;
    for (int i = exponent; i < d.exponent; ++i) {
        if (__builtin_mul_overflow(m, Int{10}, &m)) return std::nullopt;
    }
    return m;
}

std::string digits(Int v) {  // v >= 0
    std::string out;
    do {
        out.push_back(static_cast<char>('0' + static_cast<int>(v % 10)));
        v /= 10;
    } while (v != 0);
    return {out.rbegin(), out.rend()};
}

// The double nearest to numerator / denominator * 10^exponent (denominator > 0): the quotient's
// digits, 30 more, and a final 1 when the division is inexact, so that rounding the text is
// rounding the exact value.
double nearest(Int numerator, Int denominator, int exponent) {
    // Fast path: an integer and a power of ten both exact in a double, one correctly rounded operation.
    static constexpr double powers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    constexpr Int exact_limit = Int{1} << 53;
    if (numerator % denominator == 0 && exponent >= -22 && exponent <= 22) {
        const Int q = numerator / denominator;
        if (q < exact_limit && -q < exact_limit) {
            const double m = static_cast<double>(q);
            return exponent >= 0 ? m * powers[exponent] : m / powers[-exponent];
        }
    }
    const bool negative = numerator < 0;
    if (negative) numerator = -numerator;
    std::string text = (negative ? "-" : "") + digits(numerator / denominator) + ".";
    Int rest = numerator % denominator;
    for (int i = 0; i < 30 && rest != 0; ++i) {
        rest *= 10;
        text += static_cast<char>('0' + static_cast<int>(rest / denominator));
        rest %= denominator;
    }
    if (rest != 0) text += '1';
    text += "e" + std::to_string(exponent);
    double v = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), v);
    return v;
}

}  // namespace

std::optional<Grid> Grid::range(double start, double step) {
    const auto a = shortest(start), s = shortest(step);
    if (!a || !s) return std::nullopt;
    Grid g;
    g.exponent_ = std::min(a->exponent, s->exponent);
    const auto ma = scaled(*a, g.exponent_), ms = scaled(*s, g.exponent_);
    if (!ma || !ms) return std::nullopt;
    g.base_ = *ma;
    g.slope_ = *ms;
    return g;
}

// start * (intervals - k) / intervals + stop * k / intervals = (start * intervals + k * (stop - start)) / intervals
std::optional<Grid> Grid::linspace(double start, double stop, std::uint64_t intervals) {
    const auto a = shortest(start), b = shortest(stop);
    if (!a || !b || intervals == 0) return std::nullopt;
    Grid g;
    g.exponent_ = std::min(a->exponent, b->exponent);
    const auto ma = scaled(*a, g.exponent_), mb = scaled(*b, g.exponent_);
    g.denominator_ = static_cast<Int>(intervals);
    if (!ma || !mb || __builtin_mul_overflow(*ma, g.denominator_, &g.base_) || __builtin_sub_overflow(*mb, *ma, &g.slope_)) {
        return std::nullopt;
    }
    return g;
}

std::optional<double> Grid::value(std::uint64_t k) const {
    Int n = 0;
    if (__builtin_mul_overflow(slope_, static_cast<Int>(k), &n) || __builtin_add_overflow(n, base_, &n)) return std::nullopt;
    return nearest(n, denominator_, exponent_);
}

}  // namespace sweep::decimal_grid
