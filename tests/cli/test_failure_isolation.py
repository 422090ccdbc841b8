#!/usr/bin/python3
"""Numerical failure isolation: each model is swept into a region where some runs
must fail numerically, mixed with good runs. The failures are recorded (status 1, outcome and
message in /failures, no numbers in their row) and every other run is intact: status 0, finite
outputs, and bit-identical to the same run done alone in a one-run study.
The regions were found by experiment with the real binary (see each test)."""
import json
import math
import os
import re
import shutil
import unittest


from support import read_runs, SOURCE_DIR, SWEEP, TempDirTest, run

CONFIGS = os.path.join(SOURCE_DIR, "configs")


def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


class IsolationTest(TempDirTest):
    def run_study(self, study, name):
        path = self.write_study(name + ".json", study)
        out = self.path(name + ".h5")
        r = run(["run", path, "-o", out, "-j", "2", "--quiet"], binary=SWEEP)
        return r, out

    def check(self, study, one_run_study, expected_failures, finite, expected_flagged=None):
        """Runs `study`; expected_failures: {run_id: (outcome, message regex)}; expected_flagged the same
        for flagged runs (status 3: numbers kept, reason in /failures); `finite`: outputs every good
        (clean or flagged) run must have finite; one_run_study(i): the study of run i alone."""
        expected_flagged = expected_flagged or {}
        r, out = self.run_study(study, "mixed")
        self.assertEqual(r.returncode, 1, "the study completes with some runs failed\n" + r.stderr)
        status, failures, outputs = read_runs(out)
        self.assertGreaterEqual(len(outputs), 15, "the output columns were found")
        self.assertEqual(sorted(failures), sorted(list(expected_failures) + list(expected_flagged)))
        for run_id, (code, pattern) in expected_flagged.items():
            self.assertEqual(status[run_id], 3)
            self.assertEqual(failures[run_id][0], code, failures[run_id][1])
            self.assertRegex(failures[run_id][1], pattern)
        for run_id, (outcome, pattern) in expected_failures.items():
            self.assertEqual(status[run_id], 1)
            self.assertEqual(failures[run_id][0], outcome, failures[run_id][1])
            self.assertRegex(failures[run_id][1], pattern)
            for name, values in outputs.items():
                self.assertTrue(math.isnan(values[run_id]), f"failed run {run_id} carries {name} = {values[run_id]}")
        good = [i for i in range(len(status)) if i not in expected_failures]
        self.assertGreaterEqual(len(good), 2)
        for i in good:
            self.assertEqual(status[i], 3 if i in expected_flagged else 0, f"run {i}")
            for name in finite:
                self.assertTrue(math.isfinite(outputs[name][i]), f"run {i} {name} = {outputs[name][i]}")
            _, alone = self.run_study(one_run_study(i), f"alone{i}")
            s1, f1, o1 = read_runs(alone)
            if i in expected_flagged:
                self.assertEqual((s1, f1), ([3], {0: failures[i]}), f"run {i} alone")
            else:
                self.assertEqual((s1, f1), ([0], {}), f"run {i} alone")
            for name, values in outputs.items():
                if name in o1:
                    self.assertTrue(same(values[i], o1[name][0]), f"run {i} {name}: {values[i]} in the study, {o1[name][0]} alone")
                else:
                    self.assertTrue(math.isnan(values[i]), f"run {i} {name}: indexed output of another run's consist")
        return status, outputs


def zip_study(model, base, columns, rows=None):
    """A study with one zip axis; `rows` keeps only those entries (a one-run study of row i)."""
    pick = (lambda v: v) if rows is None else (lambda v: [v[j] for j in rows])
    return {"model": model, "base": base, "axes": [{"zip": {p: pick(v) for p, v in columns.items()}}]}


class Dymol(IsolationTest):
    """The reading notes' 30 mph crossing deck: at 2.027 in spacing 10 mph diverges (the 58 Hz soil
    mode, H = 0.0115 s) and 20 mph hits the Newmark pass cap twice; 0.5 in spacing and 60 mph are fine."""

    def test_diverged_and_not_converged_runs_are_isolated(self):
        deck = self.path("deck.json")
        run(["import", "dymol-deck", os.path.join(SOURCE_DIR, "tests", "data", "dymol", "crossing_30mph_deck.dat"),
             "-o", deck], binary=SWEEP, check=0)
        with open(deck) as f:
            base = json.load(f)["base"]
        base["profile"] = {"spacing_in": 0.5}
        columns = {"speed_mph": [30.0, 10.0, 20.0, 45.0, 20.0, 60.0],
                   "profile.spacing_in": [0.5, 2.027, 2.027, 0.5, 0.5, 2.027]}
        finite = ["peak_load_1r_lb", "min_load_2l_lb", "load_coefficient_1l", "maysmeter_in", "steps", "mean_passes"]
        expected = {
            1: ("diverged", r"^state blew up at step 96 \(t = 1\.10564 s\): tire force \S+ lb exceeds 1000 x the vehicle "
                            r"weight; time step 0\.011517 s, spacing 2\.027 in; use a smaller profile\.spacing_in "
                            r"\(e\.g\. 1\.0135 in: the time step is spacing / speed, and the Newmark method with beta = "
                            r"1/6 needs steps well below the shortest natural period\)$"),
            2: ("not_converged", r"^Newmark iteration not converged at step 97 \(t = 0\.558577 s\): largest acceleration "
                                 r"change \S+ > CLOTOL 0\.01 after 31 passes; 2 steps hit the pass cap \(allowed 1\); "
                                 r"time step 0\.00575852 s, spacing 2\.027 in; use a smaller profile\.spacing_in "
                                 r"\(e\.g\. 1\.0135 in: the time step is spacing / speed, and the Newmark method with "
                                 r"beta = 1/6 needs steps well below the shortest natural period\)$"),
        }
        _, outputs = self.check(zip_study("dymol", base, columns), lambda i: zip_study("dymol", base, columns, [i]),
                                expected, finite)
        # The good runs are physical: every wheel's peak load exceeds its static load.
        for i in (0, 3, 4, 5):
            self.assertGreater(outputs["load_coefficient_1r"][i], 1.0)


class Train(IsolationTest):
    """The Figure 8 consist for 0.1 s: RKGS error 11 (IHLF > 10) from an accuracy bound of 1e-300,
    and from a 1e-9 kip box car (a natural frequency no step of 2 us resolves), among good runs."""

    def setUp(self):
        super().setUp()
        for name in ("train-tank-car-loaded.json", "train-box-car-empty.json"):
            shutil.copy(os.path.join(CONFIGS, "cars", name), self.dir)

    def test_step_underflow_runs_are_isolated(self):
        base = {"car_types": {"tank": {"$ref": "train-tank-car-loaded.json"}, "box": {"$ref": "train-box-car-empty.json"}},
                "consist": ["tank", "tank", "tank", "tank", "tank", "box"], "impact_speed_mph": 12.0, "impacted_car": 6,
                "integration": {"t_end_s": 0.1}}
        cases = [{}, {"integration": {"accuracy": 1e-300}}, {"impact_speed_mph": 4.0},
                 {"car_types": {"box": {"weight_kips": 1e-9}}}, {"consist": ["tank", "box"], "impacted_car": 2},
                 {"car_types": {"box": {"draft_gear_stiffness_kips_per_in": 1e6}}}]

        def study(rows):
            return {"model": "train", "base": base, "axes": [{"cases": [cases[j] for j in rows]}]}

        underflow = r"^RKGS IHLF = 11: error \S+ still above the bound {} after 10 halvings \(increment 1\.95313e-06 s\) at t = 3\.90625e-06 s$"
        expected = {1: ("step_underflow", underflow.format("1e-300")), 3: ("step_underflow", underflow.format(r"0\.1"))}
        finite = ["impacted_coupler_peak_buff_force_kips", "impacted_coupler_peak_buff_time_s", "derivative_calls",
                  "accepted_steps", "coupler_1_peak_buff_force_kips", "car_1_final_velocity_in_per_s"]
        _, outputs = self.check(study(range(len(cases))), lambda i: study([i]), expected, finite)
        force = outputs["impacted_coupler_peak_buff_force_kips"]
        self.assertLess(force[2], 0.0)
        self.assertLess(force[0], force[2], "12 mph strikes harder than 4 mph")


class Obstacle(IsolationTest):
    """The M151 over a 15.75 in obstacle. OBS78B marks flat ground (180 deg: flag 1, a clean row) and
    an approach angle + grade beyond vertical (flag 2, no physics: NaN clearance and forces; a flagged
    run, status 3); a
    2e6 in wide mound needs more than the 200000-position cap, a failed run (not_converged)."""

    def setUp(self):
        super().setUp()
        shutil.copy(os.path.join(CONFIGS, "vehicles", "m151.json"), self.dir)

    def test_flagged_and_failed_rows_are_isolated(self):
        base = {"vehicle": {"$ref": "m151.json"}, "obstacle": {"height_in": 15.75, "approach_angle_deg": 142, "width_in": 29.88}}
        columns = {"obstacle.approach_angle_deg": [142, 180, 95, 248, 142, 90, 160, 164],
                   "grade_percent": [0, 0, 10, 0, 0, 0, -300, 0],
                   "obstacle.width_in": [29.88, 29.88, 29.88, 29.88, 2e6, 29.88, 29.88, 141.6]}
        expected = {4: ("not_converged", r"^more than 200000 positions \(STEP = 4\.5497 in, front wheel x = \S+ in\)$")}
        beyond = r"^OBSTACLE ANGLE-GRADE COMBINATION EXCEEDS VERTICAL: approach angle {} deg, grade {} %$"
        flagged = {2: ("beyond_vertical", beyond.format(r"95\.000", r"10\.000")),
                   5: ("beyond_vertical", beyond.format(r"90\.000", r"0\.000")),
                   6: ("beyond_vertical", beyond.format(r"160\.000", r"-300\.000"))}
        status, outputs = self.check(zip_study("obstacle", base, columns),
                                     lambda i: zip_study("obstacle", base, columns, [i]), expected,
                                     ["flag", "hovals_in", "avals_rad", "wvals_in", "positions", "vehicle_weight_lb"], flagged)
        flags = [outputs["flag"][i] for i in range(8) if status[i] in (0, 3)]
        self.assertEqual(flags, [0, 1, 2, 0, 2, 2, 0])
        physics = ["clrmin_in", "foomax_lb", "foo_lb", "step_in", "max_forces_ssq", "clrmin_position"]
        for i in (0, 1, 3, 7):  # normal and flat rows carry the physics
            for name in physics:
                self.assertTrue(math.isfinite(outputs[name][i]), f"run {i} {name}")
        for i in (2, 5, 6):  # beyond vertical: |atan(grade)| + |180 - angle| >= 90 deg, nothing computed
            self.assertGreaterEqual(abs(math.degrees(math.atan(columns["grade_percent"][i] / 100)))
                                    + abs(180 - columns["obstacle.approach_angle_deg"][i]), 90)
            self.assertEqual(outputs["positions"][i], 0)
            for name in physics:
                self.assertTrue(math.isnan(outputs[name][i]), f"run {i} {name}")
        self.assertLess(outputs["foomax_lb"][1], 1.0, "flat ground needs (almost) no tractive force")
        self.assertGreater(outputs["foomax_lb"][0], 500.0)


if __name__ == "__main__":
    unittest.main()
