// cos and sin of the last angle asked for. The residuals inside EQSOL are evaluated at points that
// differ in one unknown only (the difference probes of the Jacobian): a probe of x' or z' leaves the
// pitch, and so every wheel direction, unchanged. The same argument (bit for bit) gives the same
// results, so this only skips work.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace sweep::models::obstacle {

class SinCosMemo {
public:
    struct Value {
        double cos, sin;
    };
    Value operator()(double angle) {
        const auto bits = std::bit_cast<std::uint64_t>(angle);
        if (!valid_ || bits != bits_) {
            value_ = {std::cos(angle), std::sin(angle)};
            bits_ = bits;
            valid_ = true;
        }
        return value_;
    }

private:
    bool valid_ = false;
    std::uint64_t bits_ = 0;
    Value value_{};
};

}  // namespace sweep::models::obstacle
