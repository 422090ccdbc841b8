// MAIN1 (initial conditions), FCT, OUTP and the run loop. Numbers in comments are statement labels
// of Appendix A; see README.md for every place the OCR'd listing was interpreted.
#include "models/train/simulation.hpp"

#include <cmath>
#include <string>

#include "models/train/forces.hpp"
#include "sweep/units.hpp"

namespace sweep::models::train {

void ForceTable::resize(int nc) {
    const auto n = static_cast<std::size_t>(nc) + 2;
    for (auto* a : {&p, &v, &x1, &x2, &xc, &fl, &fh, &rh, &ft, &rt, &fd, &rd, &sp}) a->assign(n, 0.0);
    for (auto* a : {&ift, &irt, &icd}) a->assign(n, 0);
}

namespace {

constexpr double g = sweep::units::g_in_per_s2;

class TrainSystem {
public:
    TrainSystem(const Problem& problem, const SimulationOptions& options, Simulation& out)
        : problem_(problem), options_(options), out_(out), nc_(static_cast<int>(problem.cars.size())),
          dof_(problem.dof) {
        const auto n = static_cast<std::size_t>(nc_) + 2;
        for (auto* a : {&w_, &wl_, &wt_, &c_, &b_, &h_, &e_, &rmi_, &y0_, &x_, &dx_, &ddx_, &yy_, &dy_, &th_,
                        &dth_, &xl_, &dxl_, &xf_, &dxf_, &xr_, &dxr_, &xt_, &dxt_, &ddxt_, &yf_, &yr_, &xco_,
                        &spo_})
            a->assign(n, 0.0);
        gear_.resize(n);
        spring_.resize(n);
        pair_.resize(n);
        lading_.resize(n);
        truck_.resize(n);
        front_lifted_.assign(n, 0);
        rear_lifted_.assign(n, 0);
        for (int i = 1; i <= nc_; ++i) {
            const Car& car = problem.cars[i - 1];
            w_[i] = car.weight_kips;
            wl_[i] = car.lading_weight_kips;
            wt_[i] = car.truck_weight_kips;
            c_[i] = car.half_coupler_span_in;
            b_[i] = car.half_truck_centers_in;
            h_[i] = car.cg_above_center_plate_in;
            e_[i] = car.cg_above_coupler_in;
            rmi_[i] = car.pitch_inertia_kip_in_s2;
            y0_[i] = static_truck_displacement(car);
            gear_[i] = draft_gear(car);
            spring_[i] = TruckSpring{car.truck_vertical_stiffness_kips_per_in, car.bolster_stiffness_kips_per_in,
                                     car.truck_spring_travel_in, car.truck_friction, problem.truck_friction, y0_[i]};
            lading_[i] = RidingMass{car.lading_friction_coeff, car.lading_stiffness_kips_per_in, wl_[i]};
            truck_[i] = RidingMass{car.truck_horizontal_friction_coeff, car.truck_horizontal_stiffness_kips_per_in,
                                   wt_[i]};
        }
        for (int i = 1; i < nc_; ++i) {
            const Car& a = problem.cars[i - 1];
            const Car& b = problem.cars[i];
            pair_[i] = VerticalCouplerPair{a.coupler_vertical_friction_coeff, a.coupler_vertical_stiffness_kips_per_in,
                                           b.coupler_vertical_stiffness_kips_per_in, a.vertical_coupler_slack_in,
                                           b.vertical_coupler_slack_in};
        }
        f_.resize(nc_);
        out_.couplers.assign(static_cast<std::size_t>(std::max(nc_ - 1, 0)), CouplerSummary{});
        out_.cars.assign(static_cast<std::size_t>(nc_), CarSummary{});
        pending_p_.assign(n, 0.0);
        pending_ft_.assign(n, 0.0);
        pending_rt_.assign(n, 0.0);
        pending_lading_.assign(n, 0.0);
        pending_front_lifted_.assign(n, 0);
        pending_rear_lifted_.assign(n, 0);
    }

    int ndim() const { return nc_ * states_per_car(dof_); }

    // MAIN1 labels 27-38.
    void initial_state(std::vector<double>& y, std::vector<double>& dery) {
        const auto n = static_cast<std::size_t>(ndim());
        const double rndim = static_cast<double>(n);
        dery.assign(n, 1. / rndim);
        y.assign(n, 0.);
        for (int i = 1; i < nc_; ++i) spo_[i] = y0_[i] - y0_[i + 1];  // 30
        const double speed = -problem_.impact_speed_mph * sweep::units::mph_to_in_per_s;
        const int nim = problem_.impacted_car - 1;
        const int base = 6 * nc_;
        for (int i = 1; i <= nim; ++i) {
            y[at(6 * (i - 1) + 1)] = speed;  // 31
            switch (dof_) {
            case DegreesOfFreedom::body: break;
            case DegreesOfFreedom::lading: y[at(base + 2 * (i - 1) + 1)] = speed; break;  // 33
            case DegreesOfFreedom::trucks: {  // 35
                const int j = base + 4 * (i - 1) + 1;
                y[at(j)] = speed;
                y[at(j + 2)] = speed;
                break;
            }
            case DegreesOfFreedom::lading_and_trucks: {  // 37
                const int j = base + 6 * (i - 1) + 1;
                y[at(j)] = speed;
                y[at(j + 2)] = speed;
                y[at(j + 4)] = speed;
                break;
            }
            }
        }
        t1_ = problem_.integration.t_start_s;
    }

    // FCT: derivatives of the state, reading back the previous call's DERY (lagged accelerations).
    void fct(double t, std::vector<double>& y, std::vector<double>& dery) {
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
    void horizontal_forces(const std::vector<double>& y, const std::vector<double>& dery) {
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

    // OUTP: print at T >= T1, then XCO = XC and SPO = SP (README, 4).
    bool outp(double t, const std::vector<double>& y, const std::vector<double>&, int ihlf) {
        if (t < t1_) return false;
        if (options_.record_prints) out_.prints.push_back(PrintRecord{t, ihlf, y, f_});
        for (int i = 1; i <= nc_; ++i) {
            xco_[i] = f_.xc[i];
            spo_[i] = f_.sp[i];
        }
        t1_ = t + problem_.integration.print_step_s - constants::print_lead_s;
        return false;
    }

    void midpoint(double t) {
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

    void accepted(double t) {
        observe(pending_t_, true);
        observe(t, false);
        if (!all_finite()) {
            out_.diverged = true;
            out_.diverged_at_s = t;
        }
    }

    bool poll() {
        if (out_.diverged) return true;
        if (options_.context && options_.context->expired()) {
            out_.timed_out = true;
            return true;
        }
        return false;
    }

private:
    std::size_t at(int k) const { return static_cast<std::size_t>(k); }

    double lading_offset(int i) const {
        return has_lading(dof_) && wl_[i] != 0.0 ? std::abs(xl_[i] - x_[i]) : 0.0;
    }

    // HCF over the consist.
    void hcf() {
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
    void truck(double t) {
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
    void cvfs(double t) {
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

    void lading_forces() {
        for (int i = 1; i <= nc_; ++i) {
            f_.fl[i] = riding_mass_force(ddx_[i], dx_[i], dxl_[i], x_[i], xl_[i], wl_[i], lading_[i]).force_kips;
        }
    }

    // FCT labels 15-24: equations (6)-(11) in state form.
    void derivatives(const std::vector<double>& y, std::vector<double>& dery) const {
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
            dery[i1 + 5] = (p[i] * (e_[i] - c_[i] * th) - p[i + 1] * (e_[i] + c_[i] * th) +
                            v[i] * (c_[i] + e_[i] * th) + v[i + 1] * (c_[i] - e_[i] * th) +
                            f_.ft[i] * (b_[i] + h_[i] * th) - f_.rt[i] * (b_[i] - h_[i] * th) -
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

    // Peaks and first times at accepted points (README, outputs).
    void observe(double t, bool from_pending) {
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

    bool all_finite() const {
        for (int i = 1; i <= nc_; ++i) {
            if (!std::isfinite(x_[i]) || !std::isfinite(dx_[i]) || !std::isfinite(yy_[i]) || !std::isfinite(th_[i]) ||
                !std::isfinite(f_.p[i]) || !std::isfinite(f_.ft[i]) || !std::isfinite(f_.rt[i]))
                return false;
        }
        return true;
    }

    const Problem& problem_;
    const SimulationOptions& options_;
    Simulation& out_;
    int nc_;
    DegreesOfFreedom dof_;
    // Per-car inputs (1-based, as the listing).
    std::vector<double> w_, wl_, wt_, c_, b_, h_, e_, rmi_, y0_;
    std::vector<DraftGear> gear_;
    std::vector<TruckSpring> spring_;
    std::vector<VerticalCouplerPair> pair_;
    std::vector<RidingMass> lading_, truck_;
    // FCT's working arrays (X, DX, DDX, YY, ...).
    std::vector<double> x_, dx_, ddx_, yy_, dy_, th_, dth_, xl_, dxl_, xf_, dxf_, xr_, dxr_, xt_, dxt_, ddxt_, yf_, yr_;
    std::vector<int> front_lifted_, rear_lifted_;
    // Carried between calls: the force table, XCO, SPO and the next print time T1.
    ForceTable f_;
    std::vector<double> xco_, spo_;
    double t1_ = 0;
    long fct_calls_ = 0;
    // The provisional midpoint of the current double step.
    double pending_t_ = 0;
    std::vector<double> pending_p_, pending_ft_, pending_rt_, pending_lading_;
    std::vector<int> pending_front_lifted_, pending_rear_lifted_;
};

}  // namespace

Simulation simulate(const Problem& problem, const SimulationOptions& options) {
    Simulation out;
    TrainSystem system(problem, options, out);
    std::vector<double> y;
    std::vector<double> dery;
    system.initial_state(y, dery);
    const auto& c = problem.integration;
    const double prmt[4] = {c.t_start_s, c.t_end_s, c.step_s, c.accuracy};
    out.rkgs = rkgs(prmt, y, dery, system);
    if (out.rkgs.status == RkgsStatus::step_underflow && !std::isfinite(out.rkgs.delt)) {
        out.diverged = true;
        out.diverged_at_s = out.rkgs.x;
    }
    for (std::size_t i = 0; i < out.cars.size(); ++i) out.cars[i].final_velocity_in_per_s = y[6 * i + 1];
    return out;
}

double printed_value(const PrintRecord& record, DegreesOfFreedom dof, int nc, std::string_view name, int index) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (index < 1 || index > nc + 1) return nan;
    const auto i = static_cast<std::size_t>(index);
    static const char* body[] = {"X", "DX", "Y", "DY", "TH", "DTH"};
    for (std::size_t k = 0; k < 6; ++k) {
        if (name == body[k]) return index <= nc ? record.y[6 * (i - 1) + k] : nan;
    }
    const bool coupler_force = name == "P" || name == "V";
    if (index > nc && !coupler_force) return nan;
    const std::size_t per = static_cast<std::size_t>(states_per_car(dof) - 6);
    const std::size_t base = 6 * static_cast<std::size_t>(nc) + per * (i - 1);
    std::size_t lading = 0;
    if (has_lading(dof)) {
        if (name == "XL") return record.y[base];
        if (name == "DXL") return record.y[base + 1];
        lading = 2;
    }
    if (has_trucks(dof)) {
        static const char* trucks[] = {"XF", "DXF", "XR", "DXR"};
        for (std::size_t k = 0; k < 4; ++k) {
            if (name == trucks[k]) return record.y[base + lading + k];
        }
    }
    const ForceTable& f = record.forces;
    const std::pair<const char*, const std::vector<double>*> table[] = {
        {"P", &f.p}, {"V", &f.v}, {"X1", &f.x1}, {"X2", &f.x2}, {"XC", &f.xc}, {"FL", &f.fl}, {"FH", &f.fh},
        {"RH", &f.rh}, {"FT", &f.ft}, {"RT", &f.rt}, {"FD", &f.fd}, {"RD", &f.rd}, {"SP", &f.sp}};
    for (const auto& [key, values] : table) {
        if (name == key) return (*values)[i];
    }
    return nan;
}

}  // namespace sweep::models::train
