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
    long derivative_calls = 0;  // FCT calls
    long error_halvings = 0;    // halvings forced by DELT > PRMT(4) (labels 25-26)
    long accepted_steps = 0;    // accepted double steps
    int max_ihlf = 0;           // largest IHLF reached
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

namespace detail {

// The integrator's state between the labels of the listing; one object per call of rkgs.
template <class Callbacks>
class Rkgs {
public:
    Rkgs(const double (&prmt)[4], std::vector<double>& y, std::vector<double>& dery, Callbacks& cb)
        : prmt_(prmt), y_(y), dery_(dery), cb_(cb), n_(y.size()), aux_(8 * y.size()) {}

    RkgsResult run() {
        for (std::size_t i = 0; i < n_; ++i) AUX(8, i) = .06666667 * dery_[i];
        x_ = prmt_[0];
        const double xend = prmt_[1];
        h_ = prmt_[2];
        fct(x_);
        const double test = h_ * (xend - x_);
        if (!(test > 0.0)) {  // labels 37, 38 -> 39
            r_.status = test < 0.0 ? RkgsStatus::wrong_sign : RkgsStatus::zero_step;
            cb_.outp(x_, y_, dery_, static_cast<int>(r_.status));
            r_.x = x_;
            r_.h = h_;
            return r_;
        }
        for (std::size_t i = 0; i < n_; ++i) {
            AUX(1, i) = y_[i];
            AUX(2, i) = dery_[i];
            AUX(3, i) = 0.;
            AUX(6, i) = 0.;
        }
        int irec = 0;
        h_ = h_ + h_;
        ihlf_ = -1;
        istep_ = 0;
        iend_ = 0;
        delt_ = 0.;

        while (true) {
            // Label 4: start of a Runge-Kutta step.
            const double over = (x_ + h_ - xend) * h_;
            if (over >= 0.0) {
                if (over > 0.0) h_ = xend - x_;  // 5
                iend_ = 1;                       // 6
            }
            // Label 7: recording of the initial values of this step.
            if (cb_.poll() || cb_.outp(x_, y_, dery_, irec)) {
                r_.status = RkgsStatus::stopped;
                break;
            }
            if (!double_step()) {  // 36: IHLF = 11
                r_.status = RkgsStatus::step_underflow;
                r_.x = x_;
                r_.h = h_;
                r_.delt = delt_;
                fct(x_);
                cb_.outp(x_, y_, dery_, 11);
                return r_;
            }
            if (accept()) {
                r_.status = RkgsStatus::stopped;
                break;
            }
            irec = ihlf_;
            if (iend_ > 0) {  // -> 39
                cb_.outp(x_, y_, dery_, ihlf_);
                break;
            }
            double_increment();
        }
        r_.x = x_;
        r_.h = h_;
        r_.delt = delt_;
        return r_;
    }

private:
    static constexpr double a[4] = {.5, .2928932, 1.707107, .1666667};
    static constexpr double b[4] = {2., 1., 1., 2.};
    static constexpr double c[4] = {.5, .2928932, 1.707107, .5};

    double& AUX(int row, std::size_t i) { return aux_[static_cast<std::size_t>(row - 1) * n_ + i]; }

    void fct(double at) {
        cb_.fct(at, y_, dery_);
        ++r_.stats.derivative_calls;
    }

    void halve() {  // label 18
        ++ihlf_;
        if (ihlf_ > r_.stats.max_ihlf) r_.stats.max_ihlf = ihlf_;
        x_ = x_ - h_;
        h_ = .5 * h_;
        for (std::size_t i = 0; i < n_; ++i) {
            y_[i] = AUX(1, i);
            dery_[i] = AUX(2, i);
            AUX(6, i) = AUX(3, i);
        }
    }

    // Labels 10-14: the innermost Runge-Kutta loop (Gill's coefficients).
    void gill_step() {
        for (int j = 1;; ++j) {
            const double aj = a[j - 1];
            const double bj = b[j - 1];
            const double cj = c[j - 1];
            for (std::size_t i = 0; i < n_; ++i) {
                const double r1 = h_ * dery_[i];
                double r2 = aj * (r1 - bj * AUX(6, i));
                y_[i] = y_[i] + r2;
                r2 = r2 + r2 + r2;
                AUX(6, i) = AUX(6, i) + r2 - cj * r1;
            }
            if (j >= 4) break;
            if (j + 1 != 3) x_ = x_ + .5 * h_;
            fct(x_);
        }
    }

    // Labels 8-27: the whole step, then the two halves, halving until DELT <= PRMT(4).
    // False when IHLF would pass 10.
    bool double_step() {
        int itest = 0;  // 8
        while (true) {
            ++istep_;  // 9
            gill_step();
            // Label 15: test of accuracy.
            if (itest <= 0) {  // 16-17: no test possible yet
                for (std::size_t i = 0; i < n_; ++i) AUX(4, i) = y_[i];
                itest = 1;
                istep_ = istep_ + istep_ - 2;
                halve();
                continue;
            }
            const int imod = istep_ / 2;  // 20
            if (istep_ != imod + imod) {  // 21-22: first half step done
                fct(x_);
                for (std::size_t i = 0; i < n_; ++i) {
                    AUX(5, i) = y_[i];
                    AUX(7, i) = dery_[i];
                }
                cb_.midpoint(x_);
                continue;
            }
            delt_ = 0.;  // 23-24
            for (std::size_t i = 0; i < n_; ++i) delt_ = delt_ + AUX(8, i) * std::abs(AUX(4, i) - y_[i]);
            if (delt_ <= prmt_[3]) return true;                          // 28: result values are good
            if (ihlf_ >= 10) return false;                               // 25 -> 36
            for (std::size_t i = 0; i < n_; ++i) AUX(4, i) = AUX(5, i);  // 26-27
            istep_ = istep_ + istep_ - 4;
            x_ = x_ - h_;
            iend_ = 0;
            ++r_.stats.error_halvings;
            halve();
        }
    }

    // Labels 28-31: accept the double step, report its midpoint; true = outp asked to stop.
    bool accept() {
        fct(x_);
        cb_.accepted(x_);
        ++r_.stats.accepted_steps;
        for (std::size_t i = 0; i < n_; ++i) {
            AUX(1, i) = y_[i];
            AUX(2, i) = dery_[i];
            AUX(3, i) = AUX(6, i);
            y_[i] = AUX(5, i);
            dery_[i] = AUX(7, i);
        }
        if (cb_.outp(x_ - h_, y_, dery_, ihlf_)) return true;
        for (std::size_t i = 0; i < n_; ++i) {  // 30-31
            y_[i] = AUX(1, i);
            dery_[i] = AUX(2, i);
        }
        return false;
    }

    // Label 32: the increment gets doubled (twice when the error was small, labels 33-35).
    void double_increment() {
        ihlf_ = ihlf_ - 1;
        istep_ = istep_ / 2;
        h_ = h_ + h_;
        if (ihlf_ >= 0) {
            const int imod = istep_ / 2;                             // 33
            if (istep_ == imod + imod && delt_ <= .02 * prmt_[3]) {  // 34-35
                ihlf_ = ihlf_ - 1;
                istep_ = istep_ / 2;
                h_ = h_ + h_;
            }
        }
    }

    const double (&prmt_)[4];
    std::vector<double>& y_;
    std::vector<double>& dery_;
    Callbacks& cb_;
    const std::size_t n_;
    std::vector<double> aux_;
    RkgsResult r_;
    double x_ = 0, h_ = 0, delt_ = 0;
    int ihlf_ = -1, istep_ = 0, iend_ = 0;
};

}  // namespace detail

// prmt = {PRMT(1), PRMT(2), PRMT(3), PRMT(4)}. `dery` holds the error weights on entry (sum 1).
template <class Callbacks>
RkgsResult rkgs(const double (&prmt)[4], std::vector<double>& y, std::vector<double>& dery, Callbacks& cb) {
    return detail::Rkgs<Callbacks>(prmt, y, dery, cb).run();
}

}  // namespace sweep::models::train
