// RKGS: the IBM System/360 Scientific Subroutine Package Runge-Kutta-Gill integrator with step
// doubling and halving, as modified by Yin (RKGSM), statement for statement.
//
// The SSP routine: each double step of length 2h is taken once whole and then as two steps of h;
// DELT = sum_i AUX(8,i) |y_whole - y_halves| (AUX(8,i) = 0.06666667 * the input error weights) must
// not exceed PRMT(4), else h is halved (at most 10 times: IHLF > 10 is error 11). After an accepted
// double step h is doubled back (twice when DELT <= 0.02 PRMT(4) and the step count allows it, never
// past the initial 2 PRMT(3)). Time is accumulated (x += h/2 per stage pair), not computed.
//
// Callbacks (a class with these members):
//   void fct(double x, std::vector<double>& y, std::vector<double>& dery);  // DERY is in/out: the
//       caller sees what the previous call left there (the train model reads it back: lagged accel)
//   bool outp(double x, const std::vector<double>& y, const std::vector<double>& dery, int ihlf);
//       // true = PRMT(5) != 0: stop
//   void midpoint(double x);   // after the FCT at the first half step (provisional; label 21)
//   void accepted(double x);   // after the FCT at the end of an accepted double step (label 28)
//   bool poll();               // once per double step (label 7); true = stop (time budget)
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace sweep::models::train {

struct RkgsStats {
    long derivative_calls = 0;   // FCT calls
    long error_halvings = 0;     // halvings forced by DELT > PRMT(4) (labels 25-26)
    long accepted_steps = 0;     // accepted double steps
    int max_ihlf = 0;            // largest IHLF reached
};

enum class RkgsStatus {
    ok = 0,
    step_underflow = 11,  // IHLF > 10
    zero_step = 12,       // PRMT(3) = 0 or PRMT(1) = PRMT(2)
    wrong_sign = 13,      // SIGN(PRMT(3)) != SIGN(PRMT(2) - PRMT(1))
    stopped = 1,          // outp or poll asked to stop
};

struct RkgsResult {
    RkgsStatus status = RkgsStatus::ok;
    double x = 0;     // where it ended
    double h = 0;     // the increment at the end (the failing one for step_underflow)
    double delt = 0;  // last error measure
    RkgsStats stats;
};

// prmt = {PRMT(1), PRMT(2), PRMT(3), PRMT(4)}. `dery` holds the error weights on entry (sum 1).
template <class Callbacks>
RkgsResult rkgs(const double (&prmt)[4], std::vector<double>& y, std::vector<double>& dery, Callbacks& cb) {
    const std::size_t n = y.size();
    RkgsResult r;
    std::vector<double> aux(8 * n);
    auto AUX = [&](int row, std::size_t i) -> double& { return aux[static_cast<std::size_t>(row - 1) * n + i]; };
    auto fct = [&](double at) {
        cb.fct(at, y, dery);
        ++r.stats.derivative_calls;
    };

    for (std::size_t i = 0; i < n; ++i) AUX(8, i) = .06666667 * dery[i];
    double x = prmt[0];
    const double xend = prmt[1];
    double h = prmt[2];
    fct(x);
    const double test = h * (xend - x);
    if (!(test > 0.0)) {  // labels 37, 38 -> 39
        r.status = test < 0.0 ? RkgsStatus::wrong_sign : RkgsStatus::zero_step;
        cb.outp(x, y, dery, static_cast<int>(r.status));
        r.x = x;
        r.h = h;
        return r;
    }
    const double a[4] = {.5, .2928932, 1.707107, .1666667};
    const double b[4] = {2., 1., 1., 2.};
    const double c[4] = {.5, .2928932, 1.707107, .5};
    for (std::size_t i = 0; i < n; ++i) {
        AUX(1, i) = y[i];
        AUX(2, i) = dery[i];
        AUX(3, i) = 0.;
        AUX(6, i) = 0.;
    }
    int irec = 0;
    h = h + h;
    int ihlf = -1;
    int istep = 0;
    int iend = 0;
    double delt = 0.;

    auto halve = [&]() {  // label 18
        ++ihlf;
        if (ihlf > r.stats.max_ihlf) r.stats.max_ihlf = ihlf;
        x = x - h;
        h = .5 * h;
        for (std::size_t i = 0; i < n; ++i) {
            y[i] = AUX(1, i);
            dery[i] = AUX(2, i);
            AUX(6, i) = AUX(3, i);
        }
    };

    while (true) {
        // Label 4: start of a Runge-Kutta step.
        const double over = (x + h - xend) * h;
        if (over >= 0.0) {
            if (over > 0.0) h = xend - x;  // 5
            iend = 1;                      // 6
        }
        // Label 7: recording of the initial values of this step.
        if (cb.poll()) {
            r.status = RkgsStatus::stopped;
            break;
        }
        if (cb.outp(x, y, dery, irec)) {
            r.status = RkgsStatus::stopped;
            break;
        }
        int itest = 0;  // 8
        bool failed = false;
        while (true) {
            ++istep;  // 9
            // Labels 10-14: the innermost Runge-Kutta loop (Gill's coefficients).
            for (int j = 1;; ++j) {
                const double aj = a[j - 1];
                const double bj = b[j - 1];
                const double cj = c[j - 1];
                for (std::size_t i = 0; i < n; ++i) {
                    const double r1 = h * dery[i];
                    double r2 = aj * (r1 - bj * AUX(6, i));
                    y[i] = y[i] + r2;
                    r2 = r2 + r2 + r2;
                    AUX(6, i) = AUX(6, i) + r2 - cj * r1;
                }
                if (j >= 4) break;
                if (j + 1 != 3) x = x + .5 * h;
                fct(x);
            }
            // Label 15: test of accuracy.
            if (itest <= 0) {  // 16-17: no test possible yet
                for (std::size_t i = 0; i < n; ++i) AUX(4, i) = y[i];
                itest = 1;
                istep = istep + istep - 2;
                halve();
                continue;
            }
            const int imod = istep / 2;  // 20
            if (istep != imod + imod) {  // 21-22: first half step done
                fct(x);
                for (std::size_t i = 0; i < n; ++i) {
                    AUX(5, i) = y[i];
                    AUX(7, i) = dery[i];
                }
                cb.midpoint(x);
                continue;
            }
            delt = 0.;  // 23-24
            for (std::size_t i = 0; i < n; ++i) delt = delt + AUX(8, i) * std::abs(AUX(4, i) - y[i]);
            if (delt <= prmt[3]) break;  // 28: result values are good
            if (ihlf >= 10) {  // 25 -> 36
                failed = true;
                break;
            }
            for (std::size_t i = 0; i < n; ++i) AUX(4, i) = AUX(5, i);  // 26-27
            istep = istep + istep - 4;
            x = x - h;
            iend = 0;
            ++r.stats.error_halvings;
            halve();
        }
        if (failed) {  // 36: IHLF = 11
            r.status = RkgsStatus::step_underflow;
            r.x = x;
            r.h = h;
            r.delt = delt;
            fct(x);
            cb.outp(x, y, dery, 11);
            return r;
        }
        // Label 28: accept the double step.
        fct(x);
        cb.accepted(x);
        ++r.stats.accepted_steps;
        for (std::size_t i = 0; i < n; ++i) {
            AUX(1, i) = y[i];
            AUX(2, i) = dery[i];
            AUX(3, i) = AUX(6, i);
            y[i] = AUX(5, i);
            dery[i] = AUX(7, i);
        }
        if (cb.outp(x - h, y, dery, ihlf)) {
            r.status = RkgsStatus::stopped;
            break;
        }
        for (std::size_t i = 0; i < n; ++i) {  // 30-31
            y[i] = AUX(1, i);
            dery[i] = AUX(2, i);
        }
        irec = ihlf;
        if (iend > 0) {  // -> 39
            cb.outp(x, y, dery, ihlf);
            break;
        }
        // Label 32: the increment gets doubled.
        ihlf = ihlf - 1;
        istep = istep / 2;
        h = h + h;
        if (ihlf >= 0) {
            const int imod = istep / 2;  // 33
            if (istep == imod + imod && delt <= .02 * prmt[3]) {  // 34-35
                ihlf = ihlf - 1;
                istep = istep / 2;
                h = h + h;
            }
        }
    }
    r.x = x;
    r.h = h;
    r.delt = delt;
    return r;
}

}  // namespace sweep::models::train
