// The vehicle's configuration at one position, in the ground-fixed frame of geometry.hpp (listing
// COMMON names in comments). Support indices as in vehicle.hpp, wheel index 0 = front wheel of a
// bogie (the only wheel of a single support), 1 = rear wheel.
#pragma once

#include <array>

#include "models/obstacle/vehicle.hpp"

namespace sweep::models::obstacle {

// NW: which wheels of a bogie carry load.
enum class BogieState : int { both = 0, front_only = 1, rear_only = 2, spridler = 3 };

template <class T>
using PerWheel = std::array<std::array<T, 2>, support_slots>;

struct State {
    std::array<double, 2> x_cg{}, z_cg{};  // XPCG, ZPCG per unit
    std::array<double, 2> pitch{};         // THETA: CCW, nose up
    double x_hitch = 0.0, z_hitch = 0.0;   // XPH, ZPH
    std::array<double, support_slots> x_support{}, z_support{};  // XPBC, ZPBC (bogie pivot)
    std::array<double, support_slots> beam{};                    // BETA (relative, see D21/U12)
    PerWheel<double> x_wheel{}, z_wheel{};  // XPW, ZPW
    PerWheel<double> slope{};               // ALPHA: ground slope under each wheel
    PerWheel<int> element{};                // IH
    std::array<BogieState, support_slots> nw{}, nw_previous{};  // NW, NW2
};

}  // namespace sweep::models::obstacle
