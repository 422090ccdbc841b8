"""sweep compare A.h5 B.h5: runs matched by input, the largest difference of every common output."""
import re
import shutil
import unittest

import h5py

from support import TempDirTest, run

GRID = {
    "name": "osc-grid",
    "model": "oscillator",
    "base": {"x0_m": 0.02, "modes": 2},
    "axes": [
        {"param": "mass_kg", "values": [0.5, 1.0, 2.0]},
        {"param": "stiffness_n_per_m", "values": [100, 200, 300, 400]},
    ],
}


def output_columns(path):
    with h5py.File(path, "r") as f:
        return sorted(n for n, d in f["runs"].items() if d.attrs.get("role") in ("output", b"output"))


class CompareTest(TempDirTest):
    def results(self, name, study):
        path = self.write_study(name + ".json", study)
        run(["run", path, "-o", self.path(name + ".h5"), "-q"], check=0)
        return self.path(name + ".h5")

    def test_identical_files_differ_nowhere(self):
        a = self.results("a", GRID)
        b = self.results("b", GRID)
        r = run(["compare", a, b, "--tol", "0"], check=0)
        self.assertIn("runs       12 in both (matched by input), 0 only in A, 0 only in B\n", r.stdout)
        self.assertIn("status     differs in 0 of the 12 runs in both\n", r.stdout)
        columns = output_columns(a)
        self.assertGreater(len(columns), 0)
        for name in columns:
            self.assertIn(f"  {name}: max abs diff 0; max rel diff 0\n", r.stdout)
        self.assertEqual(r.stderr, "")

    def test_a_perturbed_copy_fails_the_tolerance_and_says_where(self):
        a = self.results("a", GRID)
        b = self.path("b.h5")
        shutil.copy(a, b)
        column = output_columns(a)[0]
        with h5py.File(b, "r+") as f:
            values = f["runs/" + column][()]
            values[5] *= 1 + 1e-6
            f["runs/" + column][...] = values
        loose = run(["compare", a, b], check=0)
        self.assertRegex(loose.stdout, re.escape(f"  {column}: max abs diff ") + r"[0-9.e-]+ \(run 5 in A, 5 in B: "
                         r"mass_kg=1, stiffness_n_per_m=200\); max rel diff 9.99999e-07 \(run 5 in A, 5 in B: mass_kg=1, stiffness_n_per_m=200\)\n")
        run(["compare", a, b, "--tol", "1e-5"], check=0)
        strict = run(["compare", a, b, "--tol", "1e-9"], check=1)
        self.assertEqual(strict.stderr, f"sweep: compare: 1 of {len(output_columns(a))} columns differ by more than --tol 1e-09 "
                                        "(relative), 0 runs differ in status\n")

    def test_runs_are_matched_by_input_not_run_id(self):
        a = self.results("a", GRID)
        reordered = dict(GRID, axes=list(reversed(GRID["axes"])))
        b = self.results("b", reordered)
        with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
            self.assertNotEqual(list(fa["runs/mass_kg"][()]), list(fb["runs/mass_kg"][()]))
        r = run(["compare", a, b, "--tol", "0"], check=0)
        self.assertIn("runs       12 in both (matched by input), 0 only in A, 0 only in B\n", r.stdout)
        self.assertNotIn("max abs diff 1", r.stdout)
        for name in output_columns(a):
            self.assertIn(f"  {name}: max abs diff 0; max rel diff 0\n", r.stdout)

    def test_partially_overlapping_studies(self):
        a = self.results("a", GRID)
        other = dict(GRID, axes=[{"param": "mass_kg", "values": [1.0, 2.0, 4.0]}, GRID["axes"][1]])
        b = self.results("b", other)
        r = run(["compare", a, b, "--tol", "0"], check=0)
        self.assertIn("runs       8 in both (matched by input), 4 only in A, 4 only in B\n", r.stdout)

    def test_a_file_without_inputs_is_refused(self):
        a = self.results("a", GRID)
        b = self.path("b.h5")
        shutil.copy(a, b)
        with h5py.File(b, "r+") as f:
            del f["inputs"]
        r = run(["compare", a, b], check=2)
        self.assertEqual(r.stderr, f"sweep: {b}: holds no run inputs (/inputs: written by an older sweep, or not a complete results "
                                   "file): its runs cannot be matched by input\n")


if __name__ == "__main__":
    unittest.main()
