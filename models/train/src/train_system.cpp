// MAIN1: the per-car inputs of the consist and the initial conditions (labels 27-38).
#include "train_system.hpp"

#include <algorithm>

#include "sweep/units.hpp"

namespace sweep::models::train {

TrainSystem::TrainSystem(const Problem& problem, const SimulationOptions& options, Simulation& out)
    : problem_(problem), options_(options), out_(out), nc_(static_cast<int>(problem.cars.size())), dof_(problem.dof) {
    const auto n = static_cast<std::size_t>(nc_) + 2;
    for (auto* a : {&w_,   &wl_, &wt_,  &c_,  &b_,   &h_,  &e_,   &rmi_, &y0_,  &x_,    &dx_, &ddx_, &yy_,  &dy_, &th_,
                    &dth_, &xl_, &dxl_, &xf_, &dxf_, &xr_, &dxr_, &xt_,  &dxt_, &ddxt_, &yf_, &yr_,  &xco_, &spo_})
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
        spring_[i] = TruckSpring{car.truck_vertical_stiffness_kips_per_in,
                                 car.bolster_stiffness_kips_per_in,
                                 car.truck_spring_travel_in,
                                 car.truck_friction,
                                 problem.truck_friction,
                                 y0_[i]};
        lading_[i] = RidingMass{car.lading_friction_coeff, car.lading_stiffness_kips_per_in, wl_[i]};
        truck_[i] = RidingMass{car.truck_horizontal_friction_coeff, car.truck_horizontal_stiffness_kips_per_in, wt_[i]};
    }
    for (int i = 1; i < nc_; ++i) {
        const Car& a = problem.cars[i - 1];
        const Car& b = problem.cars[i];
        pair_[i] = VerticalCouplerPair{a.coupler_vertical_friction_coeff, a.coupler_vertical_stiffness_kips_per_in,
                                       b.coupler_vertical_stiffness_kips_per_in, a.vertical_coupler_slack_in, b.vertical_coupler_slack_in};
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

// MAIN1 labels 27-38.
void TrainSystem::initial_state(std::vector<double>& y, std::vector<double>& dery) {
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
        case DegreesOfFreedom::trucks: {                                              // 35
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

}  // namespace sweep::models::train
