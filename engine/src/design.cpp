#include "sweep/design.hpp"

#include <numeric>

#include "sweep/sampling.hpp"

namespace sweep {
namespace {

// Random streams of the morris design, apart from each other and from the sample axis's.
constexpr std::uint64_t morris_level_stream = 0x6d6f727269730000ULL;
constexpr std::uint64_t morris_order_stream = 0x6d6f727269730001ULL;
constexpr std::uint64_t shift_stream = 0x736869667400ULL;

std::vector<std::vector<double>> saltelli_values(const DesignSettings& s, const AxisDesign& design) {
    const std::size_t d_count = design.dimensions();
    const std::size_t per_block = design.runs_per_block();
    std::vector<std::uint32_t> shift(2 * d_count, 0);
    if (s.seeded) {
        for (std::size_t d = 0; d < shift.size(); ++d) shift[d] = static_cast<std::uint32_t>(counter_bits(s.seed, shift_stream, d) >> 32);
    }
    std::vector<std::vector<double>> out(d_count, std::vector<double>(s.blocks * per_block));
    std::vector<double> a(d_count), b(d_count);
    for (std::size_t j = 0; j < s.blocks; ++j) {
        for (std::size_t d = 0; d < d_count; ++d) {
            a[d] = static_cast<double>(sobol_bits(j + 1, d) ^ shift[d]) * 0x1.0p-32;
            b[d] = static_cast<double>(sobol_bits(j + 1, d_count + d) ^ shift[d_count + d]) * 0x1.0p-32;
        }
        for (std::size_t p = 0; p < per_block; ++p) {
            const int swapped = design.saltelli_input(p);
            const bool from_b = design.is_b(p) || design.is_ba(p);
            for (std::size_t d = 0; d < d_count; ++d) {
                const bool take_other = static_cast<int>(d) == swapped;
                out[d][j * per_block + p] = (from_b != take_other) ? b[d] : a[d];
            }
        }
    }
    return out;
}

std::vector<std::vector<double>> morris_values(const DesignSettings& s, AxisDesign& design) {
    const std::size_t d_count = design.dimensions();
    const std::size_t per_block = design.runs_per_block();
    const double step = 1.0 / static_cast<double>(s.levels - 1);
    std::vector<std::vector<double>> out(d_count, std::vector<double>(s.blocks * per_block));
    design.moved.assign(s.blocks * per_block, 0);
    std::vector<unsigned> level;
    for (std::size_t r = 0; r < s.blocks; ++r) {
        const auto steps = morris_steps(s, d_count, r, &level);
        for (std::size_t p = 0; p < per_block; ++p) {
            if (p > 0) {
                const auto& move = steps[p - 1];
                level[move.input] = move.direction > 0 ? level[move.input] + s.levels / 2 : level[move.input] - s.levels / 2;
                design.moved[r * per_block + p] = static_cast<std::uint8_t>(move.input);
            }
            for (std::size_t d = 0; d < d_count; ++d) out[d][r * per_block + p] = static_cast<double>(level[d]) * step;
        }
    }
    return out;
}

}  // namespace

std::vector<MorrisStep> morris_steps(const DesignSettings& s, std::size_t dimensions, std::size_t r, std::vector<unsigned>* start) {
    const unsigned half = s.levels / 2;  // delta in grid steps
    std::vector<unsigned> level(dimensions);
    for (std::size_t d = 0; d < dimensions; ++d) {
        const auto pick = static_cast<unsigned>(counter_uniform(s.seed, morris_level_stream + 2 * d, r) * s.levels);
        level[d] = std::min(pick, s.levels - 1);
    }
    std::vector<std::size_t> order(dimensions);
    std::iota(order.begin(), order.end(), std::size_t{0});
    for (std::size_t k = dimensions; k > 1; --k) {  // Fisher-Yates: the order the inputs move in
        const auto pick =
            static_cast<std::size_t>(counter_uniform(s.seed, morris_order_stream, r * dimensions + k) * static_cast<double>(k));
        std::swap(order[k - 1], order[std::min(pick, k - 1)]);
    }
    std::vector<MorrisStep> steps;
    for (std::size_t d : order) steps.push_back({d, level[d] < half ? 1 : -1});  // up from the lower half, down from the upper
    if (start) *start = std::move(level);
    return steps;
}

std::size_t AxisDesign::runs_per_block() const {
    if (method == Method::morris) return dimensions() + 1;
    return second_order ? 2 * dimensions() + 2 : dimensions() + 2;
}

int AxisDesign::saltelli_input(std::size_t p) const {
    if (is_a(p) || is_b(p)) return -1;
    return static_cast<int>(p <= dimensions() ? p - 1 : p - 1 - dimensions());
}

std::string AxisDesign::matrix(std::size_t index) const {
    const std::size_t p = position(index);
    if (method == Method::morris) return p == 0 ? "base" : "move_" + std::to_string(moved[index] + 1);
    if (is_a(p)) return "A";
    if (is_b(p)) return "B";
    return (is_ba(p) ? "BA_" : "AB_") + std::to_string(saltelli_input(p) + 1);
}

std::vector<std::vector<double>> design_unit_values(const DesignSettings& settings, AxisDesign& design) {
    design.method = settings.method;
    design.blocks = settings.blocks;
    design.second_order = settings.second_order;
    design.levels = settings.levels;
    if (settings.method == AxisDesign::Method::morris) return morris_values(settings, design);
    return saltelli_values(settings, design);
}

}  // namespace sweep
