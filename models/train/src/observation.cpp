// OUTP and the observations RKGS reports: the print table, the provisional midpoint of a double
// step, the peaks and first times at accepted points, the time budget.
#include "train_system.hpp"

#include <cmath>

namespace sweep::models::train {

// OUTP: print at T >= T1, then XCO = XC and SPO = SP (README, 4).
bool TrainSystem::outp(double t, const std::vector<double>& y, const std::vector<double>&, int ihlf) {
    if (t < t1_) return false;
    if (options_.record_prints) out_.prints.push_back(PrintRecord{t, ihlf, y, f_});
    for (int i = 1; i <= nc_; ++i) {
        xco_[i] = f_.xc[i];
        spo_[i] = f_.sp[i];
    }
    t1_ = t + problem_.integration.print_step_s - constants::print_lead_s;
    return false;
}

void TrainSystem::midpoint(double t) {
    pending_t_ = t;
    for (int i = 1; i <= nc_; ++i) {
        pending_p_[i] = f_.p[i];
        pending_ft_[i] = f_.ft[i];
        pending_rt_[i] = f_.rt[i];
        pending_lading_[i] = lading_offset(i);
        pending_front_lifted_[i] = front_lifted_[i];
        pending_rear_lifted_[i] = rear_lifted_[i];
    }
}

void TrainSystem::accepted(double t) {
    observe(pending_t_, true);
    observe(t, false);
    if (!all_finite()) {
        out_.diverged = true;
        out_.diverged_at_s = t;
    }
}

bool TrainSystem::poll() {
    if (out_.diverged) return true;
    if (options_.context && options_.context->expired()) {
        out_.timed_out = true;
        return true;
    }
    return false;
}

// Peaks and first times at accepted points (README, outputs).
void TrainSystem::observe(double t, bool from_pending) {
    for (int i = 1; i < nc_; ++i) {
        const double p = from_pending ? pending_p_[i + 1] : f_.p[i + 1];
        auto& c = out_.couplers[static_cast<std::size_t>(i - 1)];
        if (p < c.buff.value) c.buff = Peak{p, t};
        if (p > c.draft.value) c.draft = Peak{p, t};
    }
    for (int i = 1; i <= nc_; ++i) {
        auto& car = out_.cars[static_cast<std::size_t>(i - 1)];
        const double ft = from_pending ? pending_ft_[i] : f_.ft[i];
        const double rt = from_pending ? pending_rt_[i] : f_.rt[i];
        const double lad = from_pending ? pending_lading_[i] : lading_offset(i);
        const bool fl = from_pending ? pending_front_lifted_[i] != 0 : front_lifted_[i] != 0;
        const bool rl = from_pending ? pending_rear_lifted_[i] != 0 : rear_lifted_[i] != 0;
        if (ft > car.peak_front_truck_kips) car.peak_front_truck_kips = ft;
        if (rt > car.peak_rear_truck_kips) car.peak_rear_truck_kips = rt;
        if (fl && std::isnan(car.front_liftoff_time_s)) car.front_liftoff_time_s = t;
        if (rl && std::isnan(car.rear_liftoff_time_s)) car.rear_liftoff_time_s = t;
        if (lad > car.max_lading_displacement_in) car.max_lading_displacement_in = lad;
    }
}

bool TrainSystem::all_finite() const {
    for (int i = 1; i <= nc_; ++i) {
        if (!std::isfinite(x_[i]) || !std::isfinite(dx_[i]) || !std::isfinite(yy_[i]) || !std::isfinite(th_[i]) ||
            !std::isfinite(f_.p[i]) || !std::isfinite(f_.ft[i]) || !std::isfinite(f_.rt[i]))
            return false;
    }
    return true;
}

}  // namespace sweep::models::train
