#!/usr/bin/python3
"""The per-run time budget: a deliberately slow run is stopped, recorded as failed with outcome
"timeout", and the study finishes with every other run intact. The test model
oscillator (sleep_s) and two real models (train, obstacle), which poll the deadline."""
import math
import os
import re
import shutil
import time
import unittest

import h5py

from support import read_runs, SOURCE_DIR, SWEEP, TempDirTest, run

CARS = os.path.join(SOURCE_DIR, "configs", "cars")


class OscillatorTimeout(TempDirTest):
    """The test model sleeps sleep_s (polling the deadline) before it integrates."""

    def study(self, sleeps, budget=None, first=0):
        stiffness = [100.0 + 50.0 * i for i in range(first, first + len(sleeps))]
        s = {"model": "oscillator", "base": {"t_end_s": 0.5, "dt_s": 0.001},
             "axes": [{"zip": {"sleep_s": sleeps, "stiffness_n_per_m": stiffness}}]}
        if budget is not None:
            s["time_budget_s"] = budget
        return s

    def run_study(self, study, name, extra=()):
        path = self.write_study(name + ".json", study)
        out = self.path(name + ".h5")
        start = time.monotonic()
        r = run(["run", path, "-o", out, "-j", "2", "--quiet"] + list(extra))
        return r, out, time.monotonic() - start

    def check_one_slow_run(self, r, out, wall, slow_run):
        self.assertEqual(r.returncode, 1, r.stderr)  # completed, some runs failed
        self.assertLess(wall, 20.0, "the 30 s run was stopped, not waited for")
        status, failures, columns = read_runs(out)
        self.assertEqual(status, [1 if i == slow_run else 0 for i in range(4)])
        self.assertEqual(failures, {slow_run: ("timeout", "run exceeded its time budget")})
        with h5py.File(out, "r") as f:
            wall_s = f["runs/wall_s"][()]
        self.assertGreaterEqual(wall_s[slow_run], 0.5, "it ran for its whole budget")
        self.assertLess(wall_s[slow_run], 5.0, "and was stopped soon after")
        for name, values in columns.items():
            self.assertTrue(math.isnan(values[slow_run]), f"{name}: a timed-out run carries no number")
        # Every other run equals the same run done alone.
        for i in range(4):
            if i == slow_run:
                continue
            _, single, _ = self.run_study(self.study([0.0], first=i), f"alone{i}")
            _, _, ref = read_runs(single)
            for name, values in columns.items():
                if name in ref:
                    self.assertEqual(values[i], ref[name][0], f"run {i} {name}")
            self.assertGreater(columns["peak_displacement_m"][i], 0.0)

    def test_cli_budget_stops_the_slow_run(self):
        r, out, wall = self.run_study(self.study([0.0, 30.0, 0.0, 0.0]), "cli", ["--time-budget", "0.5"])
        self.check_one_slow_run(r, out, wall, 1)

    def test_study_budget_stops_the_slow_run(self):
        r, out, wall = self.run_study(self.study([0.0, 0.0, 0.0, 30.0], budget=0.5), "study")
        self.check_one_slow_run(r, out, wall, 3)

    def test_cli_budget_overrides_the_study(self):
        # The study's 0.05 s would stop the 0.3 s run; --time-budget 30 lets it finish.
        r, out, _ = self.run_study(self.study([0.0, 0.3, 0.0, 0.0], budget=0.05), "override", ["--time-budget", "30"])
        self.assertEqual(r.returncode, 0, r.stderr)
        status, failures, _ = read_runs(out)
        self.assertEqual(status, [0, 0, 0, 0])
        self.assertEqual(failures, {})
        r, out, _ = self.run_study(self.study([0.0, 0.3, 0.0, 0.0], budget=0.05), "no-override")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertEqual(read_runs(out)[0], [0, 1, 0, 0])

    def test_bad_budget_is_refused(self):
        study = self.study([0.0], budget=0)
        path = self.write_study("zero.json", study)
        r = run(["run", path, "-o", self.path("zero.h5")])
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr, f"sweep: {path}: /time_budget_s: value 0 out of range (expected a number > 0)\n")
        self.assertFalse(os.path.exists(self.path("zero.h5")))


class TrainTimeout(TempDirTest):
    """The train model polls the deadline every RKGS step: a 100000 s simulation (about 40 s of
    work) is stopped by a 0.2 s budget while the 0.04 s simulations (0.2 ms each) finish."""

    def test_long_simulation_times_out(self):
        study = {
            "model": "train",
            "base": {"car_types": {"tank": {"$ref": "train-tank-car-loaded.json"},
                                   "box": {"$ref": "train-box-car-empty.json"}},
                     "consist": ["tank", "box"], "impact_speed_mph": 8.0, "impacted_car": 2},
            "axes": [{"param": "integration.t_end_s", "values": [0.04, 1e5, 0.04]},
                     {"param": "impact_speed_mph", "values": [6.0, 8.0]}],
            "time_budget_s": 0.2,
        }
        for name in ("train-tank-car-loaded.json", "train-box-car-empty.json"):
            shutil.copy(os.path.join(CARS, name), self.dir)
        path = self.write_study("train.json", study)
        out = self.path("train.h5")
        start = time.monotonic()
        r = run(["run", path, "-o", out, "-j", "2", "--quiet"], binary=SWEEP)
        wall = time.monotonic() - start
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertLess(wall, 30.0)
        status, failures, columns = read_runs(out)
        self.assertEqual(status, [0, 0, 1, 1, 0, 0])
        self.assertEqual(sorted(failures), [2, 3])
        for run_id, (outcome, message) in failures.items():
            self.assertEqual(outcome, "timeout")
            self.assertRegex(message, r"^time budget exceeded at t = [0-9.e+-]+ s of 100000 s$")
            t = float(message.split("t = ")[1].split(" s")[0])
            self.assertGreater(t, 0.0)
            self.assertLess(t, 1e5)
        force = columns["impacted_coupler_peak_buff_force_kips"]
        for i in (0, 1, 4, 5):
            self.assertTrue(math.isfinite(force[i]) and force[i] < 0.0, f"run {i}: {force[i]}")
        for i in (2, 3):
            self.assertTrue(math.isnan(force[i]))
        self.assertEqual(force[0], force[4])  # same input, same bits
        self.assertEqual(force[1], force[5])


class ObstacleTimeout(TempDirTest):
    """The obstacle model polls the deadline per position: a 2e6 in wide mound (200000 positions
    before the position cap, about 90 ms in Release since the flat top's positions reuse their
    FORCES solve) is stopped by a 30 ms budget; the 29.88 in mounds (0.5 ms) finish."""

    def test_wide_mound_times_out(self):
        shutil.copy(os.path.join(SOURCE_DIR, "configs", "vehicles", "m151.json"), self.dir)
        study = {"model": "obstacle",
                 "base": {"vehicle": {"$ref": "m151.json"}, "obstacle": {"height_in": 15.75, "approach_angle_deg": 142, "width_in": 29.88}},
                 "axes": [{"param": "obstacle.width_in", "values": [29.88, 2e6, 29.88]}]}
        path = self.write_study("obstacle.json", study)
        out = self.path("obstacle.h5")
        r = run(["run", path, "-o", out, "-j", "2", "--quiet", "--time-budget", "0.03"], binary=SWEEP)
        self.assertEqual(r.returncode, 1, r.stderr)
        status, failures, columns = read_runs(out)
        self.assertEqual(status, [0, 1, 0])
        self.assertEqual(list(failures), [1])
        outcome, message = failures[1]
        self.assertEqual(outcome, "timeout")
        match = re.fullmatch(r"time budget exhausted at position (\d+) \(front wheel x = ([0-9.]+) in of ([0-9.]+) in\)", message)
        self.assertIsNotNone(match, message)
        self.assertGreater(int(match.group(1)), 0)
        self.assertLess(float(match.group(2)), float(match.group(3)))
        clrmin = columns["clrmin_in"]
        self.assertTrue(math.isnan(clrmin[1]))
        self.assertEqual(clrmin[0], clrmin[2])
        self.assertTrue(math.isfinite(clrmin[0]) and clrmin[0] < 0.0, "the 15.75 in mound touches the M151's belly")


if __name__ == "__main__":
    unittest.main()
