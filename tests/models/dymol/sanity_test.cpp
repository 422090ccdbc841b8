// Analytic and physical checks of the DYMOL integrator: a flat road keeps static loads exactly, a
// step up settles back to static, and the free body bounce matches the 11-DOF eigenvalue.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "models/dymol/input.hpp"
#include "models/dymol/plugin.hpp"
#include "models/dymol/profile_pipeline.hpp"
#include "models/dymol/simulation.hpp"
#include "test_support.hpp"

namespace {

using namespace sweep::models::dymol;

TEST(DymolSanity, FlatProfileKeepsStaticLoadsOnEveryStep) {
    auto input = dymol_test::truck_input();
    input["output_every_steps"] = 1;  // every step is an output step
    const Params p = parse_params(input);
    const WheelPaths path = wheel_path_excitation(p, nullptr);
    sweep::RunContext context;
    SimulationOptions options;
    options.want_series = true;
    const auto r = simulate(p, path, context, options);
    ASSERT_EQ(r.outcome, sweep::Outcome::ok) << r.message;
    ASSERT_EQ(r.steps, 1498);
    ASSERT_EQ(r.series.time_s.size(), 1498u);
    for (std::size_t w = 0; w < wheel_count; ++w) {
        for (double load : r.series.load_lb[w]) ASSERT_EQ(load, p.static_load_lb(static_cast<Wheel>(w)));  // exact
    }
    EXPECT_EQ(r.max_passes, 1);
    EXPECT_EQ(r.maysmeter_in, 0.0);
}

TEST(DymolSanity, StepUpSettlesBackToStatic) {
    auto input = dymol_test::truck_input();
    input["crossing"] = {{"approach_length_in", 200.0}, {"departure_length_in", 0.0}, {"middle_length_in", 0.0},
                         {"ramp_toe_step_in", 1.0}, {"exit_ramp_toe_step_in", 0.0}};  // a 1 in step up at x = 200 in
    input["profile"] = {{"spacing_in", 1.0}, {"length_in", 12000.0}};
    input["time_limit_s"] = 20.0;
    const auto model = sweep::models::make_dymol_model();
    sweep::RunContext context;
    context.want_series = true;
    const auto r = model->run(input, context);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto out = dymol_test::scalars(r);
    const Params p = parse_params(input);
    for (std::size_t w = 0; w < wheel_count; ++w) {
        const double stat = p.static_load_lb(static_cast<Wheel>(w));
        // The step really excites the truck: the peak is well above static ...
        EXPECT_GT(out.at(std::string("peak_load_") + wheel_labels[w] + "_lb"), 1.2 * stat);
        // ... and 19 s later (about 9 bounce decay times at 4 % damping) the load is static again.
        // 0.1 % of static is ~5-8 lb, an order of magnitude above the decayed transient (~1 lb).
        const auto& loads = r.series[6 + w].values;
        ASSERT_FALSE(loads.empty());
        EXPECT_NEAR(loads.back(), stat, 1e-3 * stat) << wheel_labels[w];
    }
}

// The undamped 11-DOF system of Appendix B, built here from the input numbers (not from the model).
struct Modal {
    Eigen::MatrixXd mass, stiffness;
};

Modal truck_matrices() {
    const double g = 386.4;
    const double body_weight_1 = 5200.0 + 5000.0 - 1200.0, body_weight_2 = 8200.0 + 7800.0 - 2000.0;
    const double wheelbase = 180.0, w1 = 78.0, w2 = 72.0;
    const double x2 = body_weight_1 * wheelbase / (body_weight_1 + body_weight_2), x3 = wheelbase - x2;
    const double bm0 = (body_weight_1 + body_weight_2) / g;
    Eigen::VectorXd m(11);
    m << bm0, bm0 * (w1 * w1 + w2 * w2) / 24.0, bm0 * wheelbase * wheelbase / 12.0, 600.0 / g, 600.0 / g,
        1000.0 / g, 1000.0 / g, 300.0 / g, 300.0 / g, 300.0 / g, 300.0 / g;
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(11, 11);
    const double suspension[4] = {1500.0, 1600.0, 2500.0, 2400.0};
    const double tire[4] = {4500.0, 4500.0, 5000.0, 5000.0};
    const double roll_arm[4] = {-w1 / 2, w1 / 2, -w2 / 2, w2 / 2};
    const double pitch_arm[4] = {-x3, -x3, x2, x2};
    auto spring = [&](const Eigen::VectorXd& e, double rate) { k += rate * e * e.transpose(); };
    for (int w = 0; w < 4; ++w) {
        Eigen::VectorXd e = Eigen::VectorXd::Zero(11);
        e(0) = 1.0, e(1) = roll_arm[w], e(2) = pitch_arm[w], e(3 + w) = -1.0;  // D - Y
        spring(e, suspension[w]);
        e.setZero();
        e(7 + w) = 1.0, e(3 + w) = -1.0;  // PX - Y
        spring(e, tire[w]);
        e.setZero();
        e(7 + w) = 1.0;  // V - PX with V = 0
        spring(e, 1e5);
    }
    return {m.asDiagonal(), k};
}

TEST(DymolSanity, FreeBounceFrequencyMatchesEigenvalue) {
    const Modal sys = truck_matrices();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(sys.stiffness, sys.mass);
    ASSERT_EQ(eig.info(), Eigen::Success);
    // The bounce mode: the one whose kinetic energy is most in body bounce.
    int bounce = 0;
    double best = 0.0;
    for (int i = 0; i < 11; ++i) {
        const Eigen::VectorXd v = eig.eigenvectors().col(i);
        const double share = sys.mass(0, 0) * v(0) * v(0) / (v.transpose() * sys.mass * v);
        if (share > best) best = share, bounce = i;
    }
    const double omega2 = eig.eigenvalues()(bounce);
    const double f_eigen = std::sqrt(omega2) / (2.0 * M_PI);
    // The reading notes give 1.518 Hz for this truck; the last digit is rounding.
    EXPECT_NEAR(f_eigen, 1.518, 0.0005);

    // Start the model in that mode shape (0.5 in of bounce, accelerations -omega^2 x) on a flat road.
    Eigen::VectorXd shape = eig.eigenvectors().col(bounce);
    shape *= 0.5 / shape(0);
    State start;
    for (int i = 0; i < 11; ++i) {
        start.x[static_cast<std::size_t>(i)] = shape(i);
        start.a[static_cast<std::size_t>(i)] = -omega2 * shape(i);
    }
    auto input = dymol_test::truck_input();
    input["profile"] = {{"spacing_in", 0.5}, {"length_in", 6000.0}};  // 10 s at 30 mph
    const Params p = parse_params(input);
    const WheelPaths path = wheel_path_excitation(p, nullptr);
    SimulationOptions options;
    options.initial = start;
    options.record_bounce = true;
    const auto r = simulate(p, path, sweep::RunContext{}, options);
    ASSERT_EQ(r.outcome, sweep::Outcome::ok) << r.message;
    const auto& y = r.body_bounce_in;
    std::vector<double> upward_crossings;  // times of - to + zero crossings, interpolated
    for (std::size_t i = 1; i < y.size(); ++i) {
        if (y[i - 1] < 0.0 && y[i] >= 0.0) {
            const double frac = -y[i - 1] / (y[i] - y[i - 1]);
            upward_crossings.push_back((static_cast<double>(i) + frac) * r.time_step_s);
        }
    }
    ASSERT_GE(upward_crossings.size(), 10u);
    const double period = (upward_crossings.back() - upward_crossings.front()) / static_cast<double>(upward_crossings.size() - 1);
    const double f_model = 1.0 / period;
    // Acceptance: within 1 %. Suspension damping (about 4 % of critical) lowers the damped frequency
    // by ~0.1 %, the Newmark beta = 1/6 period error at 1.5 Hz with H ~ 1 ms is ~1e-5.
    EXPECT_NEAR(f_model, f_eigen, 0.01 * f_eigen) << "model " << f_model << " Hz, eigenvalue " << f_eigen << " Hz";
    RecordProperty("bounce_hz_model", std::to_string(f_model));
    RecordProperty("bounce_hz_eigen", std::to_string(f_eigen));
    std::printf("free bounce: model %.5f Hz, 11-DOF eigenvalue %.5f Hz\n", f_model, f_eigen);
}

}  // namespace
