#!/usr/bin/python3
"""Durability: shards + merge == one run; merge refuses wrong sets; SIGKILL at 10 seeded random
moments, each followed by --resume, gives the same data as an uninterrupted run; a changed study
is not resumed."""
import glob
import os
import random
import signal
import subprocess
import time
import unittest

import h5py

from support import TESTBIN, TempDirTest, run
from test_engine_cli import GRID, data_columns


class Shards(TempDirTest):
    def study(self):
        return self.write_study("grid.json", dict(GRID, base={"x0_m": 0.02, "modes": 2, "fail_above_stiffness": 650,
                                                              "t_end_s": 0.05, "dt_s": 0.01},
                                                  outputs={"series": True}))

    def test_four_shards_merged_equal_one_run(self):
        study = self.study()
        run(["run", study, "-o", self.path("whole.h5"), "-q"], check=1)
        parts = []
        for k in range(4):
            part = self.path(f"part{k}.h5")
            run(["run", study, "-o", part, "--shard", f"{k}/4", "-q"], check=1)
            with h5py.File(part, "r") as f:
                self.assertEqual(list(f["runs/run_id"][()]), list(range(k, 72, 4)))
            parts.append(part)
        merged = self.path("merged.h5")
        r = run(["merge", merged] + parts[::-1], check=0)  # any order
        self.assertIn("merged 4 parts", r.stderr)
        a, b = data_columns(self.path("whole.h5")), data_columns(merged)
        self.assertEqual(sorted(a), sorted(b))
        for name in a:
            self.assertEqual(a[name], b[name], name)
        with h5py.File(merged, "r") as m, h5py.File(self.path("whole.h5"), "r") as w:
            for name in ("time_s", "displacement_m"):
                self.assertEqual(m[f"series/{name}/values"][()].tobytes(), w[f"series/{name}/values"][()].tobytes())
                self.assertEqual(list(m[f"series/{name}/offsets"][()]), list(w[f"series/{name}/offsets"][()]))
            self.assertEqual(sorted(m["provenance/parts"].keys()), ["0", "1", "2", "3"])
            self.assertEqual(m["provenance/parts/0"].attrs["shard"], "3/4")

    def test_merge_refuses_incomplete_duplicate_and_foreign_parts(self):
        study = self.study()
        for k in range(4):
            run(["run", study, "-o", self.path(f"part{k}.h5"), "--shard", f"{k}/4", "-q"], check=1)
        three = [self.path(f"part{k}.h5") for k in range(3)]
        r = run(["merge", self.path("m.h5"), *three], check=2)
        self.assertEqual(r.stderr, "sweep: 18 of 72 runs are in no part: run_id 3, 7, 11, 15, 19, 23, 27, 31, 35, 39, 43, 47, "
                                   "51, 55, 59, 63, 67, 71\n")
        r = run(["merge", self.path("m.h5"), *three, self.path("part3.h5"), self.path("part0.h5")], check=2)
        self.assertTrue(r.stderr.startswith("sweep: 18 run_ids appear in more than one part: 0, 4, 8"), r.stderr)
        other = self.write_study("other.json", dict(GRID, base={"x0_m": 0.03}))
        run(["run", other, "-o", self.path("other3.h5"), "--shard", "3/4", "-q"], check=0)
        r = run(["merge", self.path("m.h5"), *three, self.path("other3.h5")], check=2)
        self.assertRegex(r.stderr, r"^sweep: .*other3\.h5: comes from another study \(sha256 [0-9a-f]{16}\.\.\., expected [0-9a-f]{16}\.\.\.\)\n$")
        self.assertFalse(os.path.exists(self.path("m.h5")))


class KillAndResume(TempDirTest):
    def test_sigkill_at_ten_moments_then_resume(self):
        study = self.write_study("slow.json", {"model": "oscillator", "base": {"sleep_s": 0.016, "t_end_s": 0.02, "modes": 2},
                                               "axes": [{"param": "x0_m", "linspace": {"start": 0.01, "stop": 0.1, "num": 100}},
                                                        {"param": "stiffness_n_per_m", "values": [100, 200, 300, 400, 500, 600,
                                                                                                  700, 800, 900, 1000]}]})
        out = self.path("slow.h5")
        rng = random.Random(20261212)
        kills = 0
        while kills < 10:
            process = subprocess.Popen([TESTBIN, "run", study, "-o", out, "-j", "2", "-q", "--resume"],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(rng.uniform(0.2, 1.6))
            finished = process.poll() is not None
            process.send_signal(signal.SIGKILL)
            process.wait()
            if finished:
                break  # the study completed before this kill: nothing left to interrupt
            kills += 1
            # after every kill, what is on disk is readable
            for batch in glob.glob(out + ".partial/batch-*.h5"):
                with h5py.File(batch, "r") as f:
                    self.assertEqual(len(f["runs/run_id"]), len(f["runs/status"]))
            if os.path.exists(out):
                with h5py.File(out, "r") as f:
                    self.assertEqual(len(f["runs/run_id"]), 1000)
        self.assertGreaterEqual(kills, 10, "each kill must interrupt a running study")
        run(["run", study, "-o", out, "-j", "2", "-q", "--resume"], check=0)
        run(["run", study, "-o", self.path("direct.h5"), "-j", "2", "-q", "--no-journal"], check=0)
        a, b = data_columns(out), data_columns(self.path("direct.h5"))
        for name in a:
            self.assertEqual(a[name], b[name], name)
        with h5py.File(out, "r") as f:
            self.assertEqual(sorted(f["runs/run_id"][()]), list(range(1000)))
            self.assertTrue((f["runs/status"][()] == 0).all())

    def test_resume_refuses_a_changed_study(self):
        grid = {"model": "oscillator", "base": {"sleep_s": 0.05},
                "axes": [{"param": "x0_m", "values": [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1]}]}
        study = self.write_study("s.json", grid)
        out = self.path("s.h5")
        process = subprocess.Popen([TESTBIN, "run", study, "-o", out, "-j", "1", "-q"], stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 30
        while not glob.glob(out + ".partial/session-*.json") and time.monotonic() < deadline:
            time.sleep(0.02)  # the journal exists: the study is under way (slow builds, e.g. TSan, take longer)
        time.sleep(0.1)
        process.send_signal(signal.SIGINT)
        self.assertEqual(process.wait(), 3)
        grid["axes"][0]["values"][2] = 0.5
        grid["base"]["modes"] = 2
        self.write_study("s.json", grid)
        r = run(["run", study, "-o", out, "--resume"], check=2)
        self.assertEqual(r.stderr, f"sweep: {study}: the study changed since the interrupted run (replace /axes/0/values/2, "
                                   "add /base/modes); cannot resume: rerun with --force to start over\n")
        r = run(["run", study, "-o", out], check=2)
        self.assertIn("pass --resume to continue it, or --force to start over", r.stderr)
        run(["run", study, "-o", out, "--force", "-q"], check=0)


if __name__ == "__main__":
    unittest.main()
