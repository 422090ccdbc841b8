// One run of the train model: MAIN1's initial conditions, FCT (the derivatives, calling the force
// routines), OUTP (the print-time table, which also advances XCO and SPO) and RKGS.
//
// State vector layout (0-based here, §5.2): car i (1-based) body states at 6(i-1) + {0..5} =
// x, dx, y, dy, theta, dtheta; then from 6 NC the extra states per car:
//   lading:            xL, dxL                       (2 per car)
//   trucks:            xF, dxF, xR, dxR              (4 per car)
//   lading_and_trucks: xL, dxL, xF, dxF, xR, dxR     (6 per car)
#pragma once

#include <limits>
#include <string_view>
#include <vector>

#include "models/train/params.hpp"
#include "models/train/rkgs.hpp"
#include "sweep/model.hpp"

namespace sweep::models::train {

// The force table of §5.2 as FCT leaves it. Arrays are 1-based like the listing (element 0 unused):
// p and v have NC+1 used elements (P(1) = P(NC+1) = 0), the others NC.
struct ForceTable {
    std::vector<double> p, v;                        // P(I), V(I): coupler I-1..I forces
    std::vector<double> x1, x2, xc;                  // X1(I), X2(I), XC(I) of coupler I (I..I+1)
    std::vector<double> fl, fh, rh;                  // lading, front/rear truck horizontal forces
    std::vector<double> ft, rt, fd, rd, sp;          // truck vertical forces, centre-plate disp., SP
    std::vector<int> ift, irt, icd;                  // sticky separation / disengagement flags
    void resize(int nc);
};

// One OUTP print: T, IHLF, the state vector and the force table at that moment.
struct PrintRecord {
    double t_s = 0;
    int ihlf = 0;
    std::vector<double> y;
    ForceTable forces;
};

struct Peak {
    double value = 0.0;
    double time_s = std::numeric_limits<double>::quiet_NaN();  // NaN: never reached (value 0)
};

struct CouplerSummary {
    Peak buff;           // most negative P (compression)
    Peak draft;          // most positive P (tension)
    bool disengaged = false;
    double disengagement_time_s = std::numeric_limits<double>::quiet_NaN();
};

struct CarSummary {
    double peak_front_truck_kips = 0;
    double peak_rear_truck_kips = 0;
    double front_liftoff_time_s = std::numeric_limits<double>::quiet_NaN();
    double rear_liftoff_time_s = std::numeric_limits<double>::quiet_NaN();
    double front_separation_time_s = std::numeric_limits<double>::quiet_NaN();
    double rear_separation_time_s = std::numeric_limits<double>::quiet_NaN();
    double max_lading_displacement_in = 0;  // max |xL - x| (lading options only)
    double final_velocity_in_per_s = 0;
};

struct Simulation {
    RkgsResult rkgs;                       // status, statistics, where it stopped
    bool timed_out = false;
    bool diverged = false;
    double diverged_at_s = 0;
    std::vector<CouplerSummary> couplers;  // NC-1: coupler i joins cars i and i+1
    std::vector<CarSummary> cars;          // NC
    std::vector<PrintRecord> prints;       // only when requested
};

struct SimulationOptions {
    bool record_prints = false;
    const RunContext* context = nullptr;   // deadline (nullptr: none)
};

Simulation simulate(const Problem& problem, const SimulationOptions& options = {});

// A printed quantity by its listing name and 1-based index: X DX Y DY TH DTH (body), XL DXL XF DXF
// XR DXR (extra states), P V X1 X2 XC FL FH RH FT RT FD RD SP (force table). NaN if the name is
// unknown or the state is not part of the chosen degrees of freedom.
double printed_value(const PrintRecord& record, DegreesOfFreedom dof, int nc, std::string_view name, int index);

}  // namespace sweep::models::train
