// FCT: the derivatives of the state. Numbers in comments are statement labels of Appendix A; see
// README.md for every place the OCR'd listing was interpreted.
#include "train_system.hpp"

#include <cmath>

#include "sweep/units.hpp"

namespace sweep::models::train {

namespace {

constexpr double g = sweep::units::g_in_per_s2;

}  // namespace

// FCT: derivatives of the state, reading back the previous call's DERY (lagged accelerations).
void TrainSystem::fct(double t, std::vector<double>& y, std::vector<double>& dery) {
    const bool first_call = !(t > problem_.integration.t_start_s + constants::first_call_window_s);
    for (int i = 1; i <= nc_; ++i) {  // DO 3
        const std::size_t i1 = at(6 * (i - 1));
        x_[i] = y[i1];
        dx_[i] = y[i1 + 1];
        if (first_call) {  // 1: the slots read back as previous accelerations (README, 2)
            dery[i1 + 1] = 0.;
            dery[i1 + 5] = 0.;
        }
        ddx_[i] = dery[i1 + 1];  // 2
        yy_[i] = y[i1 + 2];
        dy_[i] = y[i1 + 3];
        th_[i] = y[i1 + 4];
        dth_[i] = y[i1 + 5];
    }
    hcf();
    truck(t);
    cvfs(t);
    horizontal_forces(y, dery);
    derivatives(y, dery);
    for (auto& d : dery) {  // DO 25
        if (std::abs(d) < constants::derivative_flush) d = 0.0;
    }
    if (++fct_calls_ == 1) observe(t, false);
}

// FCT 4-14: the lading and truck states of the chosen degrees of freedom, and the horizontal
// forces FL, FH, RH on each car.
void TrainSystem::horizontal_forces(const std::vector<double>& y, const std::vector<double>& dery) {
    const int base = 6 * nc_;
    switch (dof_) {
    case DegreesOfFreedom::body:  // 13-14
        for (int i = 1; i <= nc_; ++i) {
            f_.fl[i] = 0.;
            f_.fh[i] = wt_[i] / g * ddx_[i];
            f_.rh[i] = f_.fh[i];
        }
        break;
    case DegreesOfFreedom::lading:  // 4-5
        for (int i = 1; i <= nc_; ++i) {
            const std::size_t j = at(base + 2 * (i - 1));
            xl_[i] = y[j];
            dxl_[i] = y[j + 1];
            f_.fh[i] = wt_[i] / g * ddx_[i];
            f_.rh[i] = f_.fh[i];
        }
        lading_forces();
        break;
    case DegreesOfFreedom::trucks:
    case DegreesOfFreedom::lading_and_trucks:
        for (int i = 1; i <= nc_; ++i) {  // 6-7: the centre plate
            const std::size_t i1 = at(6 * (i - 1));
            xt_[i] = x_[i] + h_[i] * th_[i];
            dxt_[i] = dx_[i] + h_[i] * dth_[i];
            ddxt_[i] = ddx_[i] + h_[i] * dery[i1 + 5];
        }
        if (dof_ == DegreesOfFreedom::trucks) {  // 8-9
            for (int i = 1; i <= nc_; ++i) {
                const std::size_t j = at(base + 4 * (i - 1));
                xf_[i] = y[j];
                dxf_[i] = y[j + 1];
                xr_[i] = y[j + 2];
                dxr_[i] = y[j + 3];
                f_.fl[i] = 0.;
            }
        } else {  // 10-11
            for (int i = 1; i <= nc_; ++i) {
                const std::size_t j = at(base + 6 * (i - 1));
                xl_[i] = y[j];
                dxl_[i] = y[j + 1];
                xf_[i] = y[j + 2];
                dxf_[i] = y[j + 3];
                xr_[i] = y[j + 4];
                dxr_[i] = y[j + 5];
            }
            lading_forces();
        }
        for (int i = 1; i <= nc_; ++i) {  // 12
            f_.fh[i] = riding_mass_force(ddxt_[i], dxt_[i], dxf_[i], xt_[i], xf_[i], f_.ft[i], truck_[i]).force_kips;
        }
        for (int i = 1; i <= nc_; ++i) {
            f_.rh[i] = riding_mass_force(ddxt_[i], dxt_[i], dxr_[i], xt_[i], xr_[i], f_.rt[i], truck_[i]).force_kips;
        }
        break;
    }
}

// HCF over the consist.
void TrainSystem::hcf() {
    for (int i = 1; i < nc_; ++i) f_.xc[i] = x_[i] - x_[i + 1] + e_[i] * th_[i] - e_[i + 1] * th_[i + 1];
    for (int i = 1; i < nc_; ++i) {
        const bool tension_free = i == problem_.impacted_car - 1 && !problem_.impacted_end_coupled;
        const CouplerForce r = horizontal_coupler_force(f_.xc[i], xco_[i], gear_[i], gear_[i + 1], tension_free);
        f_.p[i + 1] = r.force_kips;
        f_.x1[i] = r.x1_in;
        f_.x2[i] = r.x2_in;
    }
}

// TRUCK over the consist; the separation flags are sticky and set by any call (README, 7).
void TrainSystem::truck(double t) {
    for (int i = 1; i <= nc_; ++i) {
        const TruckForce front = truck_vertical_force(yy_[i], th_[i], dy_[i], dth_[i], b_[i], spring_[i]);
        f_.ft[i] = front.force_kips;
        f_.fd[i] = front.plate_displacement_in;
        front_lifted_[i] = front.lifted ? 1 : 0;
        if (front.separated && f_.ift[i] == 0) {
            f_.ift[i] = 1;
            out_.cars[static_cast<std::size_t>(i - 1)].front_separation_time_s = t;
        }
        const TruckForce rear = truck_vertical_force(yy_[i], th_[i], dy_[i], dth_[i], -b_[i], spring_[i]);
        f_.rt[i] = rear.force_kips;
        f_.rd[i] = rear.plate_displacement_in;
        rear_lifted_[i] = rear.lifted ? 1 : 0;
        if (rear.separated && f_.irt[i] == 0) {
            f_.irt[i] = 1;
            out_.cars[static_cast<std::size_t>(i - 1)].rear_separation_time_s = t;
        }
    }
}

// CVFS over the consist (uses this call's horizontal coupler forces).
void TrainSystem::cvfs(double t) {
    for (int i = 1; i <= nc_; ++i) {
        yf_[i] = yy_[i] + c_[i] * th_[i] + y0_[i];
        yr_[i] = yy_[i] - c_[i] * th_[i] + y0_[i];
    }
    for (int i = 1; i < nc_; ++i) {
        const VerticalCoupler r = vertical_coupler_force(yr_[i], yf_[i + 1], spo_[i], f_.p[i + 1], pair_[i]);
        f_.v[i + 1] = r.force_kips;
        f_.sp[i] = r.offset_in;
        if (r.disengaged && f_.icd[i] == 0) {
            f_.icd[i] = 1;
            out_.couplers[static_cast<std::size_t>(i - 1)].disengaged = true;
            out_.couplers[static_cast<std::size_t>(i - 1)].disengagement_time_s = t;
        }
    }
}

void TrainSystem::lading_forces() {
    for (int i = 1; i <= nc_; ++i) {
        f_.fl[i] = riding_mass_force(ddx_[i], dx_[i], dxl_[i], x_[i], xl_[i], wl_[i], lading_[i]).force_kips;
    }
}

// FCT labels 15-24: equations (6)-(11) in state form.
void TrainSystem::derivatives(const std::vector<double>& y, std::vector<double>& dery) const {
    const int base = 6 * nc_;
    const auto& p = f_.p;
    const auto& v = f_.v;
    for (int i = 1; i <= nc_; ++i) {
        const std::size_t i1 = at(6 * (i - 1));
        const double th = y[i1 + 4];
        dery[i1] = y[i1 + 1];
        dery[i1 + 1] = (p[i] - p[i + 1] - f_.fl[i] - f_.fh[i] - f_.rh[i]) / w_[i] * g;
        dery[i1 + 2] = y[i1 + 3];
        dery[i1 + 3] = (v[i] - v[i + 1] - w_[i] - wl_[i] + f_.ft[i] + f_.rt[i]) / (w_[i] + wl_[i]) * g;
        dery[i1 + 4] = y[i1 + 5];
        dery[i1 + 5] = (p[i] * (e_[i] - c_[i] * th) - p[i + 1] * (e_[i] + c_[i] * th) + v[i] * (c_[i] + e_[i] * th) +
                        v[i + 1] * (c_[i] - e_[i] * th) + f_.ft[i] * (b_[i] + h_[i] * th) - f_.rt[i] * (b_[i] - h_[i] * th) -
                        f_.fh[i] * (h_[i] - b_[i] * th) - f_.rh[i] * (h_[i] + b_[i] * th)) /
                       rmi_[i];
        std::size_t j1 = 0;
        switch (dof_) {
        case DegreesOfFreedom::body: continue;
        case DegreesOfFreedom::lading: j1 = at(base + 2 * (i - 1)); break;
        case DegreesOfFreedom::trucks: j1 = at(base + 4 * (i - 1)); break;
        case DegreesOfFreedom::lading_and_trucks: j1 = at(base + 6 * (i - 1)); break;
        }
        if (has_lading(dof_)) {  // 16-18 / 20-22
            if (wl_[i] != 0.0) {
                dery[j1] = y[j1 + 1];
                dery[j1 + 1] = f_.fl[i] / wl_[i] * g;
            } else {  // no lading: it follows the body
                dery[j1] = dery[i1];
                dery[j1 + 1] = dery[i1 + 1];
            }
            j1 += 2;
        }
        if (has_trucks(dof_)) {  // 19 / 23
            dery[j1] = y[j1 + 1];
            dery[j1 + 1] = f_.fh[i] / wt_[i] * g;
            dery[j1 + 2] = y[j1 + 3];
            dery[j1 + 3] = f_.rh[i] / wt_[i] * g;
        }
    }
}

}  // namespace sweep::models::train
