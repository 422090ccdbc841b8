#include "models/analytic/indices.hpp"

#include <cmath>
#include <numbers>

namespace sweep::models::analytic {

double ishigami(double x1, double x2, double x3, double a, double b) {
    const double s2 = std::sin(x2);
    return std::sin(x1) + a * s2 * s2 + b * std::pow(x3, 4) * std::sin(x1);
}

Indices ishigami_indices(double a, double b) {
    constexpr double pi = std::numbers::pi;
    const double pi4 = std::pow(pi, 4), pi8 = pi4 * pi4;
    const double v1 = 0.5 * std::pow(1.0 + b * pi4 / 5.0, 2);
    const double v2 = a * a / 8.0;
    const double v13 = 8.0 * b * b * pi8 / 225.0;  // x3 acts only through its interaction with x1
    const double v = v1 + v2 + v13;
    return {{v1 / v, v2 / v, 0.0}, {(v1 + v13) / v, v2 / v, v13 / v}, v};
}

double sobol_g(const std::vector<double>& x, const std::vector<double>& a) {
    double y = 1.0;
    for (std::size_t i = 0; i < a.size(); ++i) y *= (std::abs(4.0 * x[i] - 2.0) + a[i]) / (1.0 + a[i]);
    return y;
}

Indices sobol_g_indices(const std::vector<double>& a) {
    std::vector<double> vi;
    double product = 1.0;
    for (double ai : a) {
        vi.push_back(1.0 / (3.0 * (1.0 + ai) * (1.0 + ai)));
        product *= 1.0 + vi.back();
    }
    Indices out;
    out.variance = product - 1.0;
    for (double v : vi) {
        out.first.push_back(v / out.variance);
        out.total.push_back(v * (product / (1.0 + v)) / out.variance);
    }
    return out;
}

}  // namespace sweep::models::analytic
