// The test functions and their variance-based sensitivity indices in closed form.
//
// Ishigami & Homma (1990): y = sin x1 + a sin^2 x2 + b x3^4 sin x1, x_i ~ U[-pi, pi].
//   V1 = (1 + b pi^4 / 5)^2 / 2, V2 = a^2 / 8, V13 = 8 b^2 pi^8 / 225, V = V1 + V2 + V13 + 0 (x3 alone: 0).
// Sobol' G (Saltelli & Sobol' 1995): y = prod (|4 x_i - 2| + a_i) / (1 + a_i), x_i ~ U[0, 1].
//   V_i = 1 / (3 (1 + a_i)^2), V = prod (1 + V_i) - 1, ST_i = V_i prod_{j != i} (1 + V_j) / V.
#pragma once

#include <vector>

namespace sweep::models::analytic {

struct Indices {
    std::vector<double> first;  // S1 per input
    std::vector<double> total;  // ST per input
    double variance = 0.0;      // of y
};

double ishigami(double x1, double x2, double x3, double a, double b);
Indices ishigami_indices(double a, double b);  // for x_i ~ U[-pi, pi]

double sobol_g(const std::vector<double>& x, const std::vector<double>& a);
Indices sobol_g_indices(const std::vector<double>& a);  // for x_i ~ U[0, 1]

}  // namespace sweep::models::analytic
