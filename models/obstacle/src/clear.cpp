// CLEAR [L2914-3149]. Both profiles are polylines, so the extremes of the
// vertical gap are at breakpoints of one or the other: (a) the vehicle above each obstacle
// breakpoint, (b) the obstacle below each vehicle breakpoint, (c) the hitch.
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "models/obstacle/clear.hpp"

namespace sweep::models::obstacle {
namespace {

inline constexpr double no_point_below = 1000.0;  // U3: CLO sentinel (the only one that can survive)

// Vehicle points of one position: on the stack for the usual few points (CLEAR runs at every
// position, a heap block per array there was measurable), on the heap beyond.
class Points {
public:
    explicit Points(std::size_t n) {
        if (n > inline_points) {
            heap_.resize(n);
            data_ = heap_.data();
        }
    }
    Points(const Points&) = delete;
    Points& operator=(const Points&) = delete;
    double& operator[](std::size_t i) { return data_[i]; }
    double operator[](std::size_t i) const { return data_[i]; }

private:
    static constexpr std::size_t inline_points = 32;
    std::array<double, inline_points> stack_;  // written before read
    std::vector<double> heap_;
    double* data_ = stack_.data();
};

double lerp(double x, double x0, double z0, double x1, double z1) {
    const double dx = x1 - x0;
    return dx == 0.0 ? z0 : z0 + (z1 - z0) * (x - x0) / dx;
}

}  // namespace

double obstacle_height(const Geometry& g, double x) {
    if (x < g.ox[0]) return lerp(x, g.ox[0], g.oz[0], g.ox[1], g.oz[1]);
    for (int io = 1; io < breakpoints; ++io)
        if (x < g.ox[io]) return lerp(x, g.ox[io - 1], g.oz[io - 1], g.ox[io], g.oz[io]);
    return lerp(x, g.ox[8], g.oz[8], g.ox[9], g.oz[9]);
}

Clearance clear(const Vehicle& v, const Geometry& g, const State& s, ClearMemo* memo) {
    const double xh = s.x_hitch, zh = s.z_hitch;
    const std::size_t n1 = v.bottom1.size(), n2 = v.bottom2.size();
    Points xv1(n1), zv1(n1), xv2(n2), zv2(n2);
    ClearMemo local;
    ClearMemo& m = memo ? *memo : local;
    m.bottom1.resize(n1);
    m.bottom2.resize(n2);
    for (std::size_t i = 0; i < n1; ++i) {
        const auto d = m.bottom1[i](s.pitch[0] + v.bottom1[i].angle);
        xv1[i] = xh + v.bottom1[i].r * d.cos;
        zv1[i] = zh + v.bottom1[i].r * d.sin;
    }
    const bool two_units = v.unit_count == 2 && n2 > 0;
    for (std::size_t i = 0; i < n2; ++i) {
        const auto d = m.bottom2[i](s.pitch[1] + v.bottom2[i].angle);
        xv2[i] = xh + v.bottom2[i].r * d.cos;
        zv2[i] = zh + v.bottom2[i].r * d.sin;
    }

    // (a) the vehicle above each obstacle breakpoint
    std::array<double, breakpoints> clo{};
    for (int io = 0; io < breakpoints; ++io) {
        clo[io] = no_point_below;
        const double x = g.ox[io], z = g.oz[io];
        if (n1 == 0 || xv1[0] < x) continue;  // ahead of the vehicle
        if (xh <= x) {  // under unit 1
            double vpz = 0.0;
            std::size_t iv = 1;
            while (iv < n1 && xv1[iv] > x) ++iv;
            if (iv < n1) vpz = lerp(x, xv1[iv], zv1[iv], xv1[iv - 1], zv1[iv - 1]);
            else vpz = lerp(x, xh, zh, xv1[n1 - 1], zv1[n1 - 1]);  // last point -> hitch
            clo[io] = vpz - z;
            continue;
        }
        if (!two_units) continue;
        if (xv2[n2 - 1] >= x) continue;  // behind the trailer
        double vpz = 0.0;
        if (xv2[0] < x) {
            vpz = lerp(x, xh, zh, xv2[0], zv2[0]);  // between hitch and first trailer point
        } else {
            std::size_t iv = 1;
            while (iv < n2 && xv2[iv] > x) ++iv;
            if (iv == n2) throw std::runtime_error("CLERR: trailer bottom profile does not bracket an obstacle point");
            vpz = lerp(x, xv2[iv], zv2[iv], xv2[iv - 1], zv2[iv - 1]);
        }
        clo[io] = vpz - z;
    }

    // (b) the obstacle below each vehicle breakpoint, (c) the hitch; minimum in the listing's order
    Clearance out{clo[0], 1};
    for (int io = 1; io < breakpoints; ++io)
        if (clo[io] < out.clearance_in) out = {clo[io], io + 1};
    for (std::size_t iv = 0; iv < n1; ++iv) {
        const double c = zv1[iv] - obstacle_height(g, xv1[iv]);
        if (c < out.clearance_in) out = {c, 10000 * static_cast<int>(iv + 1)};
    }
    const double clh = zh - obstacle_height(g, xh);
    if (clh < out.clearance_in) out = {clh, 1111};
    if (two_units) {
        for (std::size_t iv = 0; iv < n2; ++iv) {
            const double c = zv2[iv] - obstacle_height(g, xv2[iv]);
            if (c < out.clearance_in) out = {c, 100 * static_cast<int>(iv + 1)};
        }
    }
    return out;
}

}  // namespace sweep::models::obstacle
