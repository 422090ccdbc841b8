// The train system as RKGS sees it: MAIN1's initial conditions, FCT (the derivatives, calling the
// force routines of forces.hpp over the consist) and OUTP with the observations at accepted points.
// Arrays are 1-based like the listing (element 0 unused). Private to the model's sources.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "models/train/forces.hpp"
#include "models/train/simulation.hpp"

namespace sweep::models::train {

class TrainSystem {
public:
    TrainSystem(const Problem& problem, const SimulationOptions& options, Simulation& out);

    int ndim() const { return nc_ * states_per_car(dof_); }

    // MAIN1 labels 27-38.
    void initial_state(std::vector<double>& y, std::vector<double>& dery);

    // FCT: derivatives of the state, reading back the previous call's DERY (lagged accelerations).
    void fct(double t, std::vector<double>& y, std::vector<double>& dery);

    // FCT 4-14: the lading and truck states of the chosen degrees of freedom, and the horizontal
    // forces FL, FH, RH on each car.
    void horizontal_forces(const std::vector<double>& y, const std::vector<double>& dery);

    // OUTP: print at T >= T1, then XCO = XC and SPO = SP (README, 4).
    bool outp(double t, const std::vector<double>& y, const std::vector<double>&, int ihlf);
    void midpoint(double t);
    void accepted(double t);
    bool poll();

private:
    std::size_t at(int k) const { return static_cast<std::size_t>(k); }

    double lading_offset(int i) const { return has_lading(dof_) && wl_[i] != 0.0 ? std::abs(xl_[i] - x_[i]) : 0.0; }

    // HCF over the consist.
    void hcf();
    // TRUCK over the consist; the separation flags are sticky and set by any call (README, 7).
    void truck(double t);
    // CVFS over the consist (uses this call's horizontal coupler forces).
    void cvfs(double t);
    void lading_forces();
    // FCT labels 15-24: equations (6)-(11) in state form.
    void derivatives(const std::vector<double>& y, std::vector<double>& dery) const;
    // Peaks and first times at accepted points (README, outputs).
    void observe(double t, bool from_pending);
    bool all_finite() const;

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

}  // namespace sweep::models::train
