// Whole-run behaviour of the port: equilibrium, momentum, the documented dependence on the print
// step (XCO and SPO advance only at prints), every option, failures and the outputs' shape.
#include <gtest/gtest.h>

#include "run_outputs.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "models/train/input.hpp"
#include "models/train/plugin.hpp"
#include "models/train/simulation.hpp"

namespace {

using nlohmann::json;
using namespace sweep::models::train;

json read_json(const std::string& path) {
    std::ifstream in(path);
    return json::parse(in);
}

// The Figure 8 consist (configs/cars): five loaded tank cars and an empty box car.
json figure8(double speed_mph, double t_end_s) {
    const std::string cars = SWEEP_SOURCE_DIR "/configs/cars/";
    return {{"car_types",
             {{"tank", read_json(cars + "train-tank-car-loaded.json")}, {"box", read_json(cars + "train-box-car-empty.json")}}},
            {"consist", {"tank", "tank", "tank", "tank", "tank", "box"}},
            {"impact_speed_mph", speed_mph},
            {"impacted_car", 6},
            {"integration", {{"t_end_s", t_end_s}}}};
}

Simulation run(const json& input, bool prints = true) {
    SimulationOptions options;
    options.record_prints = prints;
    return simulate(parse_problem(input), options);
}

using sweep::testing::scalar;

TEST(TrainSimulation, StandingConsistStaysInStaticEquilibrium) {
    const Simulation sim = run(figure8(0.0, 0.1));
    ASSERT_EQ(sim.rkgs.status, RkgsStatus::ok);
    const PrintRecord& last = sim.prints.back();
    // FT + RT = W + WL to round-off (TVK * (W+WL)/(2 TVK)); nothing else acts: the state stays at 0
    // to a few ulps of the 109.2 kips static load.
    for (double v : last.y) EXPECT_NEAR(v, 0.0, 1e-9);
    for (int i = 1; i <= 5; ++i) EXPECT_NEAR(last.forces.ft[i], 109.2, 1e-9);
    for (int i = 2; i <= 6; ++i) EXPECT_EQ(last.forces.p[i], 0.0);
}

TEST(TrainSimulation, LongitudinalMomentumIsNearlyConserved) {
    // No external horizontal force acts on the consist. The truck inertia force FH = RH = WT/g * DDX
    // uses the previous call's acceleration (the lag of the original), so the momentum of bodies,
    // lading and trucks is conserved only to the lag error: a 1e-3 relative bound over 0.4 s.
    const json input = figure8(12.0, 0.4);
    const Problem problem = parse_problem(input);
    const Simulation sim = run(input);
    ASSERT_EQ(sim.rkgs.status, RkgsStatus::ok);
    const auto momentum = [&](const PrintRecord& rec) {
        double m = 0;
        for (int i = 1; i <= 6; ++i) {
            const Car& c = problem.cars[static_cast<std::size_t>(i - 1)];
            m += (c.weight_kips + 2 * c.truck_weight_kips) * printed_value(rec, problem.dof, 6, "DX", i) +
                 c.lading_weight_kips * printed_value(rec, problem.dof, 6, "DXL", i);
        }
        return m;
    };
    const double m0 = momentum(sim.prints.front());
    const double m1 = momentum(sim.prints.back());
    EXPECT_NEAR(m1 / m0, 1.0, 1e-3);
    EXPECT_NE(m1, m0);  // and the lag is really there (an exact balance would mean it was lost)
}

TEST(TrainSimulation, ResultsDependOnThePrintStepAsInTheOriginal) {
    // XCO (loading vs unloading in HCF) and SPO advance only in OUTP, every print_step_s.
    json a = figure8(12.0, 0.8);
    json b = a;
    a["integration"]["print_step_s"] = 0.004;
    b["integration"]["print_step_s"] = 0.02;
    const Simulation sa = run(a, false);
    const Simulation sb = run(b, false);
    // coupler 4-5 in its rebound: -317.2 kips with prints every 4 ms, -302.0 every 20 ms
    EXPECT_GT(std::abs(sa.couplers[3].buff.value - sb.couplers[3].buff.value), 10.0);
    // the first impact does not depend on it (both load the gears monotonically)
    EXPECT_NEAR(sa.couplers[4].buff.value, sb.couplers[4].buff.value, 1e-6 * std::abs(sa.couplers[4].buff.value));
}

TEST(TrainSimulation, EveryDegreeOfFreedomOptionAndViscousFrictionRun) {
    const auto model = sweep::models::make_train_model();
    std::vector<double> peaks;
    for (const char* dof : {"body", "lading", "trucks", "lading_and_trucks"}) {
        json in = figure8(10.0, 0.2);
        in["options"] = {{"degrees_of_freedom", dof}, {"truck_friction", "viscous"}};
        in["car_types"]["tank"]["truck_damping_kip_s_per_in"] = 0.5;
        in["car_types"]["tank"]["truck_horizontal_stiffness_kips_per_in"] = 500.0;
        in["car_types"]["tank"]["truck_horizontal_friction_coeff"] = 0.3;
        const sweep::RunResult r = model->run(in, sweep::RunContext{});
        ASSERT_TRUE(r.ok()) << dof << ": " << r.message;
        peaks.push_back(scalar(*model, r, "impacted_coupler_peak_buff_force_kips"));
        const bool lading = std::string(dof).find("lading") != std::string::npos;
        EXPECT_EQ(std::isnan(scalar(*model, r, "car_{i}_max_lading_displacement_in", 5)), !lading) << dof;
    }
    for (std::size_t k = 1; k < peaks.size(); ++k) EXPECT_NE(peaks[k], peaks[0]);
}

TEST(TrainSimulation, OverrideAndSeparationAtFourteenMph) {
    // With truck degrees of freedom (free trucks: no THK/THF in the Figure 8 data) the box car's front
    // end climbs: the impacted coupler disengages and the front truck separates.
    json in = figure8(14.0, 0.8);
    in["options"] = {{"degrees_of_freedom", "lading_and_trucks"}, {"impacted_end_coupled", true}};
    const Simulation sim = run(in, false);
    ASSERT_EQ(sim.rkgs.status, RkgsStatus::ok);
    EXPECT_TRUE(sim.couplers[4].disengaged);
    EXPECT_GT(sim.couplers[4].disengagement_time_s, 0.0);
    EXPECT_FALSE(std::isnan(sim.cars[5].front_separation_time_s));
    EXPECT_FALSE(std::isnan(sim.cars[5].rear_liftoff_time_s));
    EXPECT_TRUE(std::isnan(sim.cars[0].front_liftoff_time_s));
}

TEST(TrainSimulation, ErrorElevenIsAFailedRunWithTheNumbers) {
    const auto model = sweep::models::make_train_model();
    json in = figure8(12.0, 0.1);
    in["integration"]["accuracy"] = 1e-300;
    const sweep::RunResult r = model->run(in, sweep::RunContext{});
    EXPECT_EQ(r.outcome, sweep::Outcome::step_underflow);
    EXPECT_EQ(r.message.rfind("RKGS IHLF = 11: error ", 0), 0u) << r.message;
    EXPECT_NE(r.message.find("after 10 halvings (increment 1.95313e-06 s) at t = 3.90625e-06 s"), std::string::npos)
        << r.message;
}

TEST(TrainSimulation, TimeBudgetGivesTimeout) {
    const auto model = sweep::models::make_train_model();
    sweep::RunContext context;
    context.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    const sweep::RunResult r = model->run(figure8(12.0, 0.8), context);
    EXPECT_EQ(r.outcome, sweep::Outcome::timeout);
    EXPECT_EQ(r.message, "time budget exceeded at t = 0 s of 0.8 s");
}

TEST(TrainSimulation, SeriesOnlyWhenAskedAndShapedPrintByCar) {
    const auto model = sweep::models::make_train_model();
    const json in = figure8(12.0, 0.04);
    EXPECT_TRUE(model->run(in, sweep::RunContext{}).series.empty());
    sweep::RunContext context;
    context.want_series = true;
    const sweep::RunResult r = model->run(in, context);
    ASSERT_TRUE(r.ok());
    std::map<std::string, std::size_t> sizes;
    for (const auto& s : r.series) sizes[model->series()[s.series].name] = s.values.size();
    EXPECT_EQ(sizes["print_time_s"], 11u);
    EXPECT_EQ(sizes["car_x_in"], 66u);         // 11 prints x 6 cars
    EXPECT_EQ(sizes["lading_x_in"], 66u);
    EXPECT_EQ(sizes["coupler_force_kips"], 66u);
    EXPECT_EQ(sizes.count("front_truck_x_in"), 0u);  // no truck states with IJK = 2
    for (const auto& s : r.series) {
        if (model->series()[s.series].name == "coupler_force_kips") {
            EXPECT_NEAR(s.values[10 * 6 + 4], -1059.8, 0.05);  // P(6) at the last print, T = 0.040
        }
    }
}

TEST(TrainSimulation, EveryScalarIsDeclaredAndIndexedOnesCoverTheConsist) {
    const auto model = sweep::models::make_train_model();
    const sweep::RunResult r = model->run(figure8(12.0, 0.04), sweep::RunContext{});
    ASSERT_TRUE(r.ok());
    for (const auto& s : r.scalars) {
        ASSERT_LT(s.output, model->outputs().size());
        EXPECT_EQ(model->outputs()[s.output].indexed, s.index >= 1);
    }
    EXPECT_FALSE(std::isnan(scalar(*model, r, "coupler_{i}_peak_buff_force_kips", 5)));
    EXPECT_TRUE(std::isnan(scalar(*model, r, "coupler_{i}_peak_buff_force_kips", 6)));  // 5 couplers
    EXPECT_EQ(scalar(*model, r, "impacted_coupler_peak_buff_force_kips"),
              scalar(*model, r, "coupler_{i}_peak_buff_force_kips", 5));
    EXPECT_EQ(scalar(*model, r, "derivative_calls"), 111.0);
}

}  // namespace
