// The run loop: MAIN1's initial conditions, then RKGS over the train system (train_system.hpp).
#include "models/train/simulation.hpp"

#include <cmath>

#include "train_system.hpp"

namespace sweep::models::train {

void ForceTable::resize(int nc) {
    const auto n = static_cast<std::size_t>(nc) + 2;
    for (auto* a : {&p, &v, &x1, &x2, &xc, &fl, &fh, &rh, &ft, &rt, &fd, &rd, &sp}) a->assign(n, 0.0);
    for (auto* a : {&ift, &irt, &icd}) a->assign(n, 0);
}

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

}  // namespace sweep::models::train
