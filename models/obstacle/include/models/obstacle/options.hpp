// Every UNCERTAIN choice of the port that is switchable, with the listing's (legacy) value as the
// default. See README.md "Readings of the OCR and gaps" for the evidence behind each default.
#pragma once

namespace sweep::models::obstacle {

enum class ToleranceMode { legacy, tight };

struct Options {
    ToleranceMode tolerance = ToleranceMode::legacy;
    double raf = 0.5;                // U1: weight of negative FSUM in FOO (alt. 1.5)
    double clrmin_start_in = 100.0;  // U2: CLRMIN initial value (caps the reported clearance)
    double moveb_dmax = 100.0;       // U13: MOVEB solver step bound (OCR best look 1.00; 100 completes all rows)
    double moveb_abort_ssq = 100.0;  // U14: MOVEB sum ELEV^2 above which the obstacle is abandoned
    double forces_fail_ssq = 100.0;  // U28: FORCES sum f^2 above which a position is a solver failure
    bool ditch_bottom_check = false; // E2: legacy false (hub of case D1 may pass below the bottom)
    bool angle_snap = true;          // U4: the listing's 1e-3 / 1e-2 rad angle snaps
    bool spridler_on_support_profile = true;  // U17: substituted spridler rides hub profile K=1/2
    int wheel2_halvings = 10;        // U16: bisection steps in WHEEL2 on arcs (tight mode: 50)
    int max_positions = 200000;      // E3: cap on the number of positions per obstacle
    // sampling "refined": STEP = min(OBGEOM's STEP, this) and |dCG| = STEP (0: the listing's STEP rule)
    double refined_step_in = 0.0;
    double stall_min_gain_steps = 0.1;  // stall: the CG's reach must grow by 0.1 STEP per 50 positions
    int max_state_passes = 20;       // cap on MOVEB's bogie/spridler re-solve passes (U17 termination)
};

}  // namespace sweep::models::obstacle
