#include "sweep/sampling.hpp"

#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace sweep {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

double unit(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) { return counter_uniform(seed, stream, index); }

// Joe & Kuo, new-joe-kuo-6.21201, dimensions 2..32: degree s, coefficients a, initial m_1..m_s.
struct Direction {
    unsigned s, a;
    std::array<std::uint32_t, 7> m;
};
constexpr std::array<Direction, sobol_max_dimensions - 1> joe_kuo = {{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},
    {7, 7, {1, 1, 3, 13, 7, 35, 63}},
    {7, 8, {1, 3, 5, 9, 1, 25, 53}},
    {7, 14, {1, 3, 1, 13, 9, 35, 107}},
    {7, 19, {1, 3, 1, 5, 27, 61, 31}},
    {7, 21, {1, 1, 5, 11, 19, 41, 61}},
    {7, 28, {1, 3, 5, 3, 3, 13, 69}},
    {7, 31, {1, 1, 7, 13, 1, 19, 1}},
    {7, 32, {1, 3, 7, 5, 13, 19, 59}},
    {7, 37, {1, 1, 3, 9, 25, 29, 41}},
    {7, 41, {1, 3, 5, 13, 23, 1, 55}},
    {7, 42, {1, 3, 7, 3, 13, 59, 17}},
}};

std::array<std::uint32_t, 33> direction_numbers(std::size_t dimension) {
    std::array<std::uint32_t, 33> v{};  // v[1..32], scaled by 2^32
    if (dimension == 0) {
        for (unsigned i = 1; i <= 32; ++i) v[i] = 1u << (32 - i);
        return v;
    }
    const auto& d = joe_kuo.at(dimension - 1);
    for (unsigned i = 1; i <= 32; ++i) {
        if (i <= d.s) {
            v[i] = d.m[i - 1] << (32 - i);
            continue;
        }
        v[i] = v[i - d.s] ^ (v[i - d.s] >> d.s);
        for (unsigned k = 1; k < d.s; ++k) {
            if ((d.a >> (d.s - 1 - k)) & 1u) v[i] ^= v[i - k];
        }
    }
    return v;
}

}  // namespace

std::uint64_t counter_bits(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
    const std::uint64_t key = splitmix64(splitmix64(seed) ^ splitmix64(stream + 0x632be59bd9b4e019ULL)) + index;
    return splitmix64(key);
}

double counter_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
    return static_cast<double>(counter_bits(seed, stream, index) >> 11) * 0x1.0p-53;
}

double sobol_point(std::uint64_t n, std::size_t dimension) { return static_cast<double>(sobol_bits(n, dimension)) * 0x1.0p-32; }

std::uint32_t sobol_bits(std::uint64_t n, std::size_t dimension) {
    if (dimension >= sobol_max_dimensions) throw std::out_of_range("Sobol' dimension past the table");
    const auto v = direction_numbers(dimension);
    // x_n is the XOR of the direction numbers picked by the bits of n's Gray code.
    const std::uint64_t gray = n ^ (n >> 1);
    std::uint32_t x = 0;
    for (unsigned bit = 0; bit < 32; ++bit) {
        if ((gray >> bit) & 1u) x ^= v[bit + 1];
    }
    return x;
}

std::vector<std::vector<double>> unit_samples(SampleMethod method, std::size_t n, std::size_t dimensions, std::uint64_t seed) {
    std::vector<std::vector<double>> out(dimensions, std::vector<double>(n));
    for (std::size_t j = 0; j < dimensions; ++j) {
        switch (method) {
        case SampleMethod::uniform:
            for (std::size_t k = 0; k < n; ++k) out[j][k] = unit(seed, 2 * j, k);
            break;
        case SampleMethod::lhs: {
            // Fisher-Yates on the strata, driven by the same counter-based stream.
            std::vector<std::size_t> stratum(n);
            std::iota(stratum.begin(), stratum.end(), std::size_t{0});
            for (std::size_t k = n; k > 1; --k) {
                const auto pick = static_cast<std::size_t>(unit(seed, 2 * j + 1, k) * static_cast<double>(k));
                std::swap(stratum[k - 1], stratum[std::min(pick, k - 1)]);
            }
            for (std::size_t k = 0; k < n; ++k) {
                const double upper = static_cast<double>(stratum[k] + 1) / static_cast<double>(n);
                const double x = (static_cast<double>(stratum[k]) + unit(seed, 2 * j, k)) / static_cast<double>(n);
                out[j][k] = x < upper ? x : std::nextafter(upper, 0.0);  // rounding must not leave the stratum
            }
            break;
        }
        case SampleMethod::sobol:
            for (std::size_t k = 0; k < n; ++k) out[j][k] = sobol_point(k + 1, j);
            break;
        }
    }
    return out;
}

}  // namespace sweep
