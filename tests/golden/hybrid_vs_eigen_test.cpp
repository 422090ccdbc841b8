// The obstacle model's restated hybrj (detail/small_hybrid.hpp, stack storage) against the solver it
// restates, Eigen's HybridNonLinearSolver (unsupported/Eigen/NonLinearOptimization), on real OBS78B
// systems: FORCES and MOVEB at positions of M151 and M60A1 crossings (obstacle_systems.hpp).
//
// Both solvers get the same residual, start, maxfev (MAXFUN), xtol (1e-14, as EQSOL), forward-
// difference Jacobian with EQSOL's DSTEP and no variable scaling (diag = 1), and are compared twice:
// run to hybrj's own end from the step bound DMAX, and run as EQSOL runs them (its first step bound,
// the Cauchy step in legacy mode, and its ACC stop, a functor request). The restatement claims
// Eigen's arithmetic statement for statement, so the assertion is equality of every bit (solution,
// residual, its norm) and of the status and the counts nfev, njev and iter; no tolerance. The counts
// are also pinned, as Eigen's own test does (NonLinearOptimization.cpp: VERIFY_IS_EQUAL(info, 1);
// VERIFY_IS_EQUAL(solver.nfev, ...)), so a change of the solver's path shows even where both
// solvers change alike.
//
// One known difference of the two is Eigen's: where r1updt meets w(j) = 0 it applies an
// uninitialised rotation (see detail/small_hybrid.hpp), so its result is undefined there and a system
// taking that branch would be no valid comparison. The 44 systems here agree bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <Eigen/Core>
#include <unsupported/Eigen/NonLinearOptimization>

#include "models/obstacle/eqsol.hpp"
#include "models/obstacle/detail/small_hybrid.hpp"
#include "obstacle_systems.hpp"

namespace {

namespace so = sweep::models::obstacle;
using so::SmallMatrix;
using so::SmallVector;
using golden::ObstacleSystem;

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

template <class A, class B>
bool same_bits(const A& a, const B& b) {
    if (a.size() != b.size()) return false;
    for (Eigen::Index i = 0; i < a.size(); ++i)
        if (!same_bits(a[i], b[i])) return false;
    return true;
}

// The functor both solvers call: residual, the ACC stop (acc < 0: never) and the forward differences.
struct Counting {
    const ObstacleSystem& system;
    double acc = -1.0;
    int evaluations = 0;  // residual evaluations (the Jacobian's included)

    bool evaluate(const SmallVector& x, SmallVector& f) {
        ++evaluations;
        f.resize(x.size());
        system.residual(x, f);
        return acc >= 0.0 && f.squaredNorm() <= acc;  // EQSOL: stop as soon as sum f^2 <= ACC
    }
    // Forward differences with EQSOL's absolute step, from f0 = f(x).
    bool jacobian(const SmallVector& x, const SmallVector& f0, SmallMatrix& jac) {
        const double h = system.settings.dstep;
        SmallVector xp = x, f1(x.size());
        jac.resize(x.size(), x.size());
        for (Eigen::Index j = 0; j < x.size(); ++j) {
            xp[j] = x[j] + h;
            if (evaluate(xp, f1)) return true;
            for (Eigen::Index i = 0; i < x.size(); ++i) jac(i, j) = (f1[i] - f0[i]) / h;
            xp[j] = x[j];
        }
        return false;
    }
};

// The restated solver's functor protocol (operator(), recall, df with f at x when known).
struct SmallFunctor {
    Counting& c;
    int operator()(const SmallVector& x, SmallVector& f) { return c.evaluate(x, f) ? -1 : 0; }
    int recall(const SmallVector& known, SmallVector& f) {
        f = known;
        return 0;
    }
    int df(const SmallVector& x, const SmallVector* f_at_x, SmallMatrix& jac) {
        SmallVector f0;
        if (f_at_x) f0 = *f_at_x;
        else if (c.evaluate(x, f0)) return -1;
        return c.jacobian(x, f0, jac) ? -1 : 0;
    }
};

// Eigen's functor protocol: df(x, jac) recomputes f(x) (the residual is pure: the same bits).
struct EigenFunctor {
    Counting& c;
    int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) {
        SmallVector xs = x, fs;
        const bool stop = c.evaluate(xs, fs);
        f = fs;
        return stop ? -1 : 0;
    }
    int df(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) {
        SmallVector xs = x, f0;
        SmallMatrix js;
        c.evaluate(xs, f0);
        const bool stop = c.jacobian(xs, f0, js);
        jac = js;
        return stop ? -1 : 0;
    }
};

struct Outcome {
    int status = 0;
    Eigen::Index nfev = 0, njev = 0, iter = 0;
    double fnorm = 0.0;
    Eigen::VectorXd x, fvec;
    int evaluations = 0;
};

// The first step bound as a factor of |x0|: DMAX, or (EQSOL's legacy first step, NS01A's) the
// Cauchy step where it is shorter.
double step_factor(const ObstacleSystem& s, bool cauchy) {
    double bound = s.settings.dmax;
    if (cauchy) {
        Counting counting{s};
        SmallVector f0, g, jg;
        SmallMatrix jac;
        counting.evaluate(s.x0, f0);
        counting.jacobian(s.x0, f0, jac);
        so::small_kernels::transpose_times(jac, f0, g);  // as eqsol.hpp: g = J^T f, then J g
        so::small_kernels::times(jac, g, jg);
        const double jg2 = so::small_kernels::squared_norm(jg.data(), jg.size());
        const double g_norm = std::sqrt(so::small_kernels::squared_norm(g.data(), g.size()));
        if (jg2 > 0.0) bound = std::min(bound, std::pow(g_norm, 3) / jg2);
    }
    const double xnorm = std::sqrt(so::small_kernels::squared_norm(s.x0.data(), s.x0.size()));
    return xnorm > 0.0 ? bound / xnorm : bound;
}

// The two runs compared: hybrj to its own end from the DMAX bound, and as EQSOL runs it (its ACC
// stop and first step bound).
struct Run {
    double acc, factor;
};
Run own_end(const ObstacleSystem& s) { return {-1.0, step_factor(s, false)}; }
Run as_eqsol(const ObstacleSystem& s) { return {s.settings.acc, step_factor(s, s.settings.cauchy_first_step)}; }

template <int N>
Outcome run_small(const ObstacleSystem& s, const Run& run) {
    Counting counting{s, run.acc};
    SmallFunctor functor{counting};
    so::SmallHybridSolver<SmallFunctor, N> solver(functor);
    solver.parameters.maxfev = s.settings.maxfun;
    solver.parameters.xtol = 1e-14;
    solver.parameters.factor = run.factor;
    SmallVector x = s.x0;
    auto status = solver.solveInit(x);
    while (status == Eigen::HybridNonLinearSolverSpace::Running) status = solver.solveOneStep(x);
    return {static_cast<int>(status), solver.nfev, solver.njev, solver.iter, solver.fnorm, x, solver.fvec, counting.evaluations};
}

Outcome run_small_sized(const ObstacleSystem& s, const Run& run) {
    switch (s.x0.size()) {  // the sizes the model instantiates (eqsol.hpp)
    case 3: return run_small<3>(s, run);
    case 4: return run_small<4>(s, run);
    case 5: return run_small<5>(s, run);
    case 6: return run_small<6>(s, run);
    }
    throw std::logic_error(s.name + ": " + std::to_string(s.x0.size()) + " unknowns (the model solves 3 to 6)");
}

Outcome run_eigen(const ObstacleSystem& s, const Run& run) {
    Counting counting{s, run.acc};
    EigenFunctor functor{counting};
    Eigen::HybridNonLinearSolver<EigenFunctor> solver(functor);
    solver.useExternalScaling = true;
    solver.diag.setConstant(s.x0.size(), 1.0);
    solver.parameters.maxfev = s.settings.maxfun;
    solver.parameters.xtol = 1e-14;
    solver.parameters.factor = run.factor;
    Eigen::VectorXd x = s.x0;
    auto status = solver.solveInit(x);
    while (status == Eigen::HybridNonLinearSolverSpace::Running) status = solver.solveOneStep(x);
    return {static_cast<int>(status), solver.nfev, solver.njev, solver.iter, solver.fnorm, x, solver.fvec, counting.evaluations};
}

// What one solve took: Eigen's status (1 RelativeErrorTooSmall, 3 TolTooSmall, 5
// NotMakingProgressIterations, 6 UserAsked: here EQSOL's ACC stop, ...), nfev and njev.
struct Work {
    int status;
    Eigen::Index nfev, njev;
    friend bool operator==(const Work&, const Work&) = default;
};
std::ostream& operator<<(std::ostream& out, const Work& w) { return out << "{" << w.status << ", " << w.nfev << ", " << w.njev << "}"; }

void expect_same(const Outcome& small, const Outcome& eigen, const std::string& name) {
    EXPECT_EQ(small.status, eigen.status) << name;
    EXPECT_EQ(small.nfev, eigen.nfev) << name;
    EXPECT_EQ(small.njev, eigen.njev) << name;
    EXPECT_EQ(small.iter, eigen.iter) << name;
    EXPECT_TRUE(same_bits(small.fnorm, eigen.fnorm)) << name << ": fnorm " << small.fnorm << " vs " << eigen.fnorm;
    EXPECT_TRUE(same_bits(small.x, eigen.x)) << name << ": x\n" << small.x.transpose() << "\nvs\n" << eigen.x.transpose();
    EXPECT_TRUE(same_bits(small.fvec, eigen.fvec)) << name << ": fvec\n" << small.fvec.transpose() << "\nvs\n" << eigen.fvec.transpose();
    // Eigen's df evaluates f(x) again where the restated one reuses the f it has: one evaluation more per Jacobian.
    EXPECT_EQ(eigen.evaluations, small.evaluations + eigen.njev) << name;
}

// The systems: two M151 crossings (3 unknowns in both solves) and two M60A1 ones (two bogies: MOVEB
// has 5 unknowns; the second is the tight table's one flagged row), each in both tolerance modes, at
// a few positions from the start to the far side.
std::vector<ObstacleSystem> systems() {
    std::vector<ObstacleSystem> out;
    auto add = [&](const std::string& vehicle, so::Obstacle o, const std::vector<int>& positions) {
        for (so::ToleranceMode mode : {so::ToleranceMode::legacy, so::ToleranceMode::tight})
            for (auto& s : golden::crossing_systems(vehicle, o, mode, positions)) out.push_back(std::move(s));
    };
    add("m151", {15.75, 142.0, 29.88}, {1, 12, 24, 36});  // 38 positions
    add("m151", {33.46, 248.0, 141.6}, {10, 30});         // 34 (legacy), 35 (tight)
    add("m60a1", {33.46, 112.0, 5.88}, {1, 40, 80});      // 207, 208
    add("m60a1", {33.46, 248.0, 141.6}, {50, 100});       // 249; tight: 103, then MOVEB gives up (flag 3)
    return out;
}

const std::vector<ObstacleSystem>& captured() {
    static const std::vector<ObstacleSystem> s = systems();
    return s;
}

TEST(HybridVsEigen, TheRebuiltSystemsAreTheModelsOwn) {
    // Each system is at a position of the model's own crossing, and EQSOL on it gives the point and
    // call count of the model's own solve.
    ASSERT_EQ(captured().size(), 2u * 2u * (4u + 2u + 3u + 2u));
    int known = 0;
    for (const ObstacleSystem& s : captured()) {
        EXPECT_TRUE(s.on_the_models_path) << s.name;
        const so::EqsolResult r = so::eqsol(s.residual, s.x0, s.settings);
        if (!s.model_x_known) continue;
        ++known;
        EXPECT_EQ(r.calls, s.model_calls) << s.name;
        EXPECT_TRUE(same_bits(r.x, s.model_x)) << s.name << "\n" << r.x.transpose() << "\nvs\n" << s.model_x.transpose();
    }
    EXPECT_GE(known, 30);
}

TEST(HybridVsEigen, SameBitsAndCountsToHybrjsOwnEnd) {
    for (const ObstacleSystem& s : captured()) expect_same(run_small_sized(s, own_end(s)), run_eigen(s, own_end(s)), s.name);
}

TEST(HybridVsEigen, SameBitsAndCountsRunAsEqsolRunsThem) {
    for (const ObstacleSystem& s : captured()) expect_same(run_small_sized(s, as_eqsol(s)), run_eigen(s, as_eqsol(s)), s.name);
}

TEST(HybridVsEigen, WorkIsPinned) {
    // per system: {status, nfev, njev} to hybrj's own end, then as EQSOL runs it
    const std::map<std::string, std::pair<Work, Work>> pinned = {
        {"m151 15.75/142/29.88 legacy: FORCES at position 1", {{1, 3, 1}, {6, 3, 1}}},
        {"m151 15.75/142/29.88 legacy: MOVEB at position 1", {{3, 16, 2}, {6, 6, 1}}},
        {"m151 15.75/142/29.88 legacy: FORCES at position 12", {{5, 13, 2}, {6, 1, 0}}},
        {"m151 15.75/142/29.88 legacy: MOVEB at position 12", {{3, 16, 3}, {6, 1, 0}}},
        {"m151 15.75/142/29.88 legacy: FORCES at position 24", {{1, 10, 1}, {6, 4, 1}}},
        {"m151 15.75/142/29.88 legacy: MOVEB at position 24", {{1, 9, 1}, {6, 5, 1}}},
        {"m151 15.75/142/29.88 legacy: FORCES at position 36", {{1, 8, 1}, {6, 4, 1}}},
        {"m151 15.75/142/29.88 legacy: MOVEB at position 36", {{3, 12, 2}, {6, 5, 1}}},
        {"m151 15.75/142/29.88 tight: FORCES at position 1", {{1, 4, 1}, {6, 1, 1}}},
        {"m151 15.75/142/29.88 tight: MOVEB at position 1", {{3, 16, 2}, {6, 5, 1}}},
        {"m151 15.75/142/29.88 tight: FORCES at position 12", {{5, 12, 2}, {6, 1, 0}}},
        {"m151 15.75/142/29.88 tight: MOVEB at position 12", {{1, 10, 2}, {6, 1, 0}}},
        {"m151 15.75/142/29.88 tight: FORCES at position 24", {{1, 7, 1}, {6, 4, 1}}},
        {"m151 15.75/142/29.88 tight: MOVEB at position 24", {{3, 12, 1}, {6, 6, 1}}},
        {"m151 15.75/142/29.88 tight: FORCES at position 36", {{1, 9, 1}, {6, 4, 1}}},
        {"m151 15.75/142/29.88 tight: MOVEB at position 36", {{3, 13, 1}, {6, 5, 1}}},
        {"m151 33.46/248/141.6 legacy: FORCES at position 10", {{5, 13, 2}, {6, 1, 0}}},
        {"m151 33.46/248/141.6 legacy: MOVEB at position 10", {{3, 13, 2}, {6, 1, 0}}},
        {"m151 33.46/248/141.6 legacy: FORCES at position 30", {{5, 12, 2}, {6, 1, 0}}},
        {"m151 33.46/248/141.6 legacy: MOVEB at position 30", {{1, 9, 1}, {6, 6, 1}}},
        {"m151 33.46/248/141.6 tight: FORCES at position 10", {{5, 12, 2}, {6, 1, 0}}},
        {"m151 33.46/248/141.6 tight: MOVEB at position 10", {{5, 15, 2}, {6, 1, 0}}},
        {"m151 33.46/248/141.6 tight: FORCES at position 30", {{1, 3, 1}, {6, 1, 0}}},
        {"m151 33.46/248/141.6 tight: MOVEB at position 30", {{3, 18, 2}, {6, 5, 1}}},
        {"m60a1 33.46/112/5.88 legacy: FORCES at position 1", {{1, 4, 1}, {6, 8, 2}}},
        {"m60a1 33.46/112/5.88 legacy: MOVEB at position 1", {{1, 12, 1}, {6, 4, 1}}},
        {"m60a1 33.46/112/5.88 legacy: FORCES at position 40", {{1, 10, 2}, {6, 3, 1}}},
        {"m60a1 33.46/112/5.88 legacy: MOVEB at position 40", {{1, 8, 1}, {6, 5, 1}}},
        {"m60a1 33.46/112/5.88 legacy: FORCES at position 80", {{1, 10, 1}, {6, 7, 1}}},
        {"m60a1 33.46/112/5.88 legacy: MOVEB at position 80", {{1, 15, 1}, {6, 9, 1}}},
        {"m60a1 33.46/112/5.88 tight: FORCES at position 1", {{1, 4, 1}, {6, 2, 1}}},
        {"m60a1 33.46/112/5.88 tight: MOVEB at position 1", {{3, 14, 1}, {6, 7, 1}}},
        {"m60a1 33.46/112/5.88 tight: FORCES at position 40", {{1, 11, 2}, {6, 5, 1}}},
        {"m60a1 33.46/112/5.88 tight: MOVEB at position 40", {{1, 8, 1}, {6, 4, 1}}},
        {"m60a1 33.46/112/5.88 tight: FORCES at position 80", {{3, 8, 1}, {6, 5, 1}}},
        {"m60a1 33.46/112/5.88 tight: MOVEB at position 80", {{4, 28, 8}, {4, 28, 8}}},
        {"m60a1 33.46/248/141.6 legacy: FORCES at position 50", {{1, 7, 1}, {6, 8, 1}}},
        {"m60a1 33.46/248/141.6 legacy: MOVEB at position 50", {{1, 15, 1}, {6, 10, 2}}},
        {"m60a1 33.46/248/141.6 legacy: FORCES at position 100", {{3, 13, 2}, {6, 4, 1}}},
        {"m60a1 33.46/248/141.6 legacy: MOVEB at position 100", {{1, 12, 1}, {6, 7, 1}}},
        {"m60a1 33.46/248/141.6 tight: FORCES at position 50", {{3, 16, 2}, {6, 5, 1}}},
        {"m60a1 33.46/248/141.6 tight: MOVEB at position 50", {{4, 31, 7}, {4, 31, 7}}},
        {"m60a1 33.46/248/141.6 tight: FORCES at position 100", {{1, 8, 1}, {6, 4, 1}}},
        {"m60a1 33.46/248/141.6 tight: MOVEB at position 100", {{4, 249, 7}, {4, 249, 7}}},
    };
    std::ostringstream table;
    for (const ObstacleSystem& s : captured()) {
        const Outcome own = run_small_sized(s, own_end(s)), acc = run_small_sized(s, as_eqsol(s));
        const Work own_work{own.status, own.nfev, own.njev}, acc_work{acc.status, acc.nfev, acc.njev};
        table << "        {\"" << s.name << "\", {" << own_work << ", " << acc_work << "}},\n";
        const auto it = pinned.find(s.name);
        if (it == pinned.end()) {
            ADD_FAILURE() << "no pinned work for " << s.name;
            continue;
        }
        EXPECT_EQ(own_work, it->second.first) << s.name << " (to hybrj's end)";
        EXPECT_EQ(acc_work, it->second.second) << s.name << " (as EQSOL runs it)";
    }
    if (HasFailure()) std::cout << "the work now:\n" << table.str();
}

}  // namespace
