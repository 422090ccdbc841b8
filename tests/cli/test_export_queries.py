#!/usr/bin/python3
"""sweep export: study column order, --columns (did-you-mean), --where (rows and its errors, verbatim),
numbers in their shortest round-trip form, -o, and --partial on an unfinished study's journal."""
import csv
import glob
import io
import signal
import subprocess
import time
import unittest

import h5py
import numpy as np

from support import TESTBIN, TempDirTest, run

GRID = {"name": "q", "model": "oscillator", "base": {"t_end_s": 0.02, "dt_s": 0.01, "modes": 2},
        "axes": [{"param": "stiffness_n_per_m", "values": [100, 400, 900]},
                 {"param": "label", "values": ["a", "b"]},
                 {"param": "mass_kg", "range": {"start": 0.1, "stop": 0.5, "step": 0.1}}]}


def read(path):
    with open(path) as f:
        return f.read()


def rows_of(text):
    return list(csv.reader(io.StringIO(text)))


class Export(TempDirTest):
    def setUp(self):
        super().setUp()
        self.out = self.path("q.h5")
        run(["run", self.write_study("q.json", GRID), "-o", self.out, "-q"], check=0)

    def test_default_columns_are_in_study_order(self):
        header = rows_of(run(["export", self.out], check=0).stdout)[0]
        self.assertEqual(header, ["run_id", "status", "stiffness_n_per_m", "label", "mass_kg", "peak_displacement_m",
                                  "final_displacement_m", "analytic_final_displacement_m", "max_error_m", "natural_frequency_hz",
                                  "mode_1_frequency_hz", "mode_2_frequency_hz", "steps", "point_hash", "wall_s"])

    def test_columns_in_the_order_given_and_a_typo_gets_a_suggestion(self):
        rows = rows_of(run(["export", self.out, "--columns", "mass_kg,run_id"], check=0).stdout)
        self.assertEqual(rows[0], ["mass_kg", "run_id"])
        self.assertEqual(rows[1:4], [["0.1", "0"], ["0.2", "1"], ["0.3", "2"]])
        bad = run(["export", self.out, "--columns", "run_id,mass_kgg"], check=2)
        self.assertEqual(bad.stderr, f'sweep: --columns: no column "mass_kgg" in {self.out} (did you mean "mass_kg"?)\n')

    def test_numbers_are_the_shortest_text_that_reads_back_the_same(self):
        run(["export", self.out, "-o", self.path("q.csv")], check=0)
        rows = rows_of(read(self.path("q.csv")))
        header = rows[0]
        with h5py.File(self.out, "r") as f:
            for c, name in enumerate(header):
                stored = f["runs"][name][()]
                if stored.dtype.kind != "f":
                    continue
                for r, value in enumerate(stored):
                    text = rows[r + 1][c]
                    self.assertEqual(np.float64(text).tobytes(), np.float64(value).tobytes(), (name, text))
                    self.assertLessEqual(len(text), len(repr(float(value))), (name, text))
        self.assertIn("0.3", [row[header.index("mass_kg")] for row in rows[1:]])

    def test_where_keeps_the_rows_it_names(self):
        text = run(["export", self.out, "--columns", "run_id,stiffness_n_per_m,label,mass_kg", "--where",
                    "(stiffness_n_per_m >= 400 and label == 'b') and not mass_kg > 0.3 and status == ok"], check=0).stdout
        rows = rows_of(text)[1:]
        with h5py.File(self.out, "r") as f:
            k, label, m = f["runs/stiffness_n_per_m"][()], f["runs/label"][()].astype(str), f["runs/mass_kg"][()]
            expected = [i for i in range(len(k)) if k[i] >= 400 and label[i] == "b" and not m[i] > 0.3]
        self.assertEqual([int(r[0]) for r in rows], expected)
        self.assertEqual(len(expected), 6)
        self.assertEqual(rows_of(run(["export", self.out, "--where", "status == failed or status == 'not run'"], check=0).stdout)[1:], [])

    def test_where_errors_point_at_the_position(self):
        cases = {
            "stiffnes_n_per_m > 3": 'position 1: no column "stiffnes_n_per_m" (did you mean "stiffness_n_per_m"?)',
            "mass_kg >= and status == ok": 'position 12: expected a column, a number, a \'string\' or a status name, got "and"',
            "mass_kg = 0.3": 'position 9: "=" is not an operator (use == to compare)',
            "label == 3": 'position 7: "label" holds text: compare it with a \'string\'',
            "(mass_kg > 1": 'position 13: expected ")" to close the "(" at position 1',
            "status == 'done'": "position 11: \"done\" is not a status (ok, failed, flagged, not_run)",
            "mass_kg > 1 $": 'position 13: unexpected character "$"',
        }
        for expression, message in cases.items():
            r = run(["export", self.out, "--where", expression], check=2)
            self.assertEqual(r.stderr, f"sweep: --where: {message}\n", expression)
            self.assertEqual(r.stdout, "", expression)

    def test_csv_alias_and_o_write_the_same_file(self):
        run(["export", self.out, "-o", self.path("a.csv")], check=0)
        run(["export", self.out, "--csv", self.path("b.csv")], check=0)
        self.assertEqual(read(self.path("a.csv")), read(self.path("b.csv")))
        self.assertEqual(read(self.path("a.csv")), run(["export", self.out], check=0).stdout)


class PartialExport(TempDirTest):
    def test_an_unfinished_study_exports_the_runs_done(self):
        study = self.write_study("slow.json", {"model": "oscillator", "base": {"sleep_s": 0.05, "t_end_s": 0.02},
                                               "axes": [{"param": "x0_m", "values": [0.001 * (k + 1) for k in range(400)]}]})
        out = self.path("slow.h5")
        process = subprocess.Popen([TESTBIN, "run", study, "-o", out, "-j", "2", "-q"], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        deadline = time.monotonic() + 120
        while not glob.glob(out + ".partial/batch-*.h5") and time.monotonic() < deadline:
            time.sleep(0.05)
        process.send_signal(signal.SIGINT)
        process.communicate(timeout=120)
        self.assertEqual(process.returncode, 3)
        refused = run(["export", out], check=2)
        self.assertEqual(refused.stderr, f"sweep: {out}: the study is not finished (its journal {out}.partial holds the runs done "
                                         "so far: pass --partial to export those)\n")
        r = run(["export", out, "--partial", "-o", self.path("p.csv")], check=0)
        done = 0
        for batch in glob.glob(out + ".partial/batch-*.h5"):
            with h5py.File(batch, "r") as f:
                done += int((f["runs/status"][()] != 2).sum())
        self.assertGreater(done, 0)
        self.assertLess(done, 400)
        self.assertEqual(r.stderr, f"sweep: {out}.partial: the study is unfinished: {done} of 400 runs done, {done} exported\n")
        rows = rows_of(read(self.path("p.csv")))
        self.assertEqual(rows[0][:3], ["run_id", "status", "x0_m"])
        ids = [int(row[0]) for row in rows[1:]]
        self.assertEqual(len(ids), done)
        self.assertEqual(ids, sorted(ids))
        self.assertEqual({row[1] for row in rows[1:]}, {"0"})


if __name__ == "__main__":
    unittest.main()
