#!/usr/bin/python3
"""sweep analyze and sweep summarize on the shipped analytic models (ishigami, sobol_g), run by the
real `sweep`: the indices against their closed forms, the /analysis group in the results file, the
design columns, failed blocks, and the bad-input messages."""
import csv
import io
import json
import math
import os
import unittest

import h5py
import numpy as np

from support import SWEEP, TempDirTest, has_model, run

PI = math.pi
G_A = [0.0, 1.0, 4.5, 9.0, 99.0, 99.0]


def g_indices(a):
    v = [1.0 / (3.0 * (1.0 + x) ** 2) for x in a]
    product = np.prod([1.0 + x for x in v])
    return [x / (product - 1.0) for x in v], [x * product / (1.0 + x) / (product - 1.0) for x in v]


def ishigami_study(n, second_order=False, seed=None):
    design = {"n": n, "params": {"x1": [-PI, PI], "x2": [-PI, PI], "x3": [-PI, PI]}, "second_order": second_order}
    if seed is not None:
        design["seed"] = seed
    return {"model": "ishigami", "axes": [{"saltelli": design}]}


@unittest.skipUnless(has_model("ishigami"), "sweep built without the analytic models")
class SobolOnIshigami(TempDirTest):
    @classmethod
    def setUpClass(cls):
        import tempfile
        cls._shared = tempfile.TemporaryDirectory(prefix="sweep-cli-")
        study = os.path.join(cls._shared.name, "ishigami.json")
        with open(study, "w") as f:
            json.dump(ishigami_study(8192), f)
        cls.out = os.path.join(cls._shared.name, "ishigami.h5")
        run(["run", study, "-o", cls.out, "-j", "2", "--quiet"], binary=SWEEP, check=0)

    @classmethod
    def tearDownClass(cls):
        cls._shared.cleanup()

    def analyze(self, *extra, check=0):
        r = run(["analyze", "sobol", self.out, "--output", "y", "--format", "json", *extra], binary=SWEEP, check=check)
        return json.loads(r.stdout) if check == 0 else r

    def test_indices_within_0_02_and_intervals_cover_them(self):
        report = self.analyze("--bootstrap", "300", "--seed", "1")
        rows = report["outputs"][0]["inputs"]
        self.assertEqual([r["input"] for r in rows], ["x1", "x2", "x3"])
        for row, s1, st in zip(rows, (0.3139, 0.4424, 0.0), (0.5576, 0.4424, 0.2437)):
            self.assertAlmostEqual(row["S1"]["estimate"], s1, delta=0.02, msg=row["input"])
            self.assertAlmostEqual(row["ST"]["estimate"], st, delta=0.02, msg=row["input"])
            self.assertLessEqual(row["S1"]["low"], s1, row["input"])
            self.assertGreaterEqual(row["S1"]["high"], s1, row["input"])
            self.assertLessEqual(row["ST"]["low"], st, row["input"])
            self.assertGreaterEqual(row["ST"]["high"], st, row["input"])
        self.assertEqual(report["outputs"][0]["sample_size"], 8192)
        self.assertEqual(report["runs_per_block"], 5)

    def test_indices_are_written_back_with_their_attributes(self):
        self.analyze("--bootstrap", "100")
        with h5py.File(self.out, "r") as f:
            g = f["analysis/sobol/y"]
            self.assertEqual([s.decode() for s in g["input"][()]], ["x1", "x2", "x3"])
            self.assertAlmostEqual(float(g["S1"][0]), 0.3139, delta=0.02)
            self.assertAlmostEqual(float(g["ST"][2]), 0.2437, delta=0.02)
            self.assertTrue(np.all(g["ST_low"][()] <= g["ST"][()]) and np.all(g["ST"][()] <= g["ST_high"][()]))
            attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in g.attrs.items()}
            self.assertEqual(attrs["method"], "sobol")
            self.assertIn("Jansen (1999)", attrs["estimator"])
            self.assertIn("Saltelli et al. (2010)", attrs["estimator"])
            self.assertEqual(int(attrs["sample_size"]), 8192)
            self.assertEqual(int(attrs["runs_used"]), 40960)
            self.assertEqual(int(attrs["bootstrap_replicates"]), 100)
            self.assertEqual(int(attrs["blocks_dropped"]), 0)
            # the runs themselves are untouched
            self.assertEqual(f["runs/status"].shape, (40960,))

    def test_design_columns_name_block_and_matrix(self):
        with h5py.File(self.out, "r") as f:
            block = f["runs/design.block"][:10]
            matrix = [m.decode() for m in f["runs/design.matrix"][:10]]
            x = {k: f["runs/" + k][:10] for k in ("x1", "x2", "x3")}
        self.assertEqual(list(block), [0] * 5 + [1] * 5)
        self.assertEqual(matrix, ["A", "AB_1", "AB_2", "AB_3", "B"] * 2)
        self.assertEqual(x["x1"][1], x["x1"][4])  # AB_1 takes x1 from B
        self.assertEqual(x["x2"][1], x["x2"][0])  # and the rest from A
        self.assertAlmostEqual(float(x["x1"][0]), -PI + 0.5 * 2 * PI)  # A's first point: Sobol' point 1 = 0.5

    def test_csv_and_table_formats(self):
        r = run(["analyze", "sobol", self.out, "--output", "y", "--format", "csv", "--bootstrap", "0", "--no-write"], binary=SWEEP, check=0)
        rows = list(csv.DictReader(io.StringIO(r.stdout)))
        self.assertEqual([row["input"] for row in rows], ["x1", "x2", "x3"])
        self.assertAlmostEqual(float(rows[1]["S1"]), 0.4424, delta=0.02)
        self.assertEqual(rows[1]["S1_low"], rows[1]["S1"])  # no bootstrap: no interval
        r = run(["analyze", "sobol", self.out, "--output", "y", "--bootstrap", "50", "--no-write"], binary=SWEEP, check=0)
        self.assertIn("sobol indices of y: 8192 of 8192 blocks (40960 runs), 0 dropped; 95 % intervals from 50 bootstrap replicates", r.stdout)

    def test_bad_inputs(self):
        r = run(["analyze", "sobol", self.out, "--output", "z"], binary=SWEEP, check=2)
        self.assertEqual(r.stderr.strip(), f'sweep: {self.out}: --output "z": no such column (expected a numeric output column: y)')
        r = run(["analyze", "morris", self.out, "--output", "y"], binary=SWEEP, check=2)
        self.assertEqual(r.stderr.strip(), f"sweep: {self.out}: the study has no morris axis "
                         '(sweep analyze morris reads the runs of a {"morris": ...} axis)')

    def test_summarize_by_design_matrix(self):
        r = run(["summarize", self.out, "--by", "design.matrix", "--of", "y", "--stat", "count,mean,p50", "--format", "json"],
                binary=SWEEP, check=0)
        report = json.loads(r.stdout)
        groups = {g["key"]["design.matrix"]: g["outputs"]["y"] for g in report["groups"]}
        self.assertEqual(sorted(groups), ["A", "AB_1", "AB_2", "AB_3", "B"])
        with h5py.File(self.out, "r") as f:
            y = f["runs/y"][()]
            matrix = np.array([m.decode() for m in f["runs/design.matrix"][()]])
        for name, stats in groups.items():
            values = y[matrix == name]
            self.assertEqual(stats["count"], 8192)
            self.assertAlmostEqual(stats["mean"], float(np.mean(values)), places=9)
            self.assertEqual(stats["p50"], float(np.percentile(values, 50)))


@unittest.skipUnless(has_model("sobol_g"), "sweep built without the analytic models")
class SobolGAndMorris(TempDirTest):
    def run_study(self, name, axis):
        study = self.write_study(name + ".json", {"model": "sobol_g", "axes": [axis]})
        out = self.path(name + ".h5")
        run(["run", study, "-o", out, "-j", "2", "--quiet"], binary=SWEEP, check=0)
        return out

    def test_sobol_g_against_its_analytic_indices(self):
        params = {f"x{i + 1}": [0, 1] for i in range(6)}
        out = self.run_study("g", {"saltelli": {"n": 8192, "seed": 5, "params": params}})
        report = json.loads(run(["analyze", "sobol", out, "--output", "y", "--format", "json", "--bootstrap", "100"],
                                binary=SWEEP, check=0).stdout)
        first, total = g_indices(G_A)
        for row, s1, st in zip(report["outputs"][0]["inputs"], first, total):
            self.assertAlmostEqual(row["S1"]["estimate"], s1, delta=0.02, msg=row["input"])
            self.assertAlmostEqual(row["ST"]["estimate"], st, delta=0.02, msg=row["input"])

    def test_morris_mu_star_ranks_g_inputs_in_the_analytic_order(self):
        params = {f"x{i + 1}": [0, 1] for i in range(6)}
        out = self.run_study("m", {"morris": {"trajectories": 100, "levels": 4, "seed": 11, "params": params}})
        with h5py.File(out, "r") as f:
            self.assertEqual(f["runs/status"].shape, (700,))
            self.assertEqual([m.decode() for m in f["runs/design.matrix"][:1]], ["base"])
        report = json.loads(run(["analyze", "morris", out, "--output", "y", "--format", "json"], binary=SWEEP, check=0).stdout)
        mu_star = [row["mu_star"]["estimate"] for row in report["outputs"][0]["inputs"]]
        self.assertEqual(sorted(range(4), key=lambda i: -mu_star[i]), [0, 1, 2, 3])
        self.assertGreater(mu_star[3], max(mu_star[4], mu_star[5]))
        with h5py.File(out, "r") as f:
            g = f["analysis/morris/y"]
            self.assertEqual(list(g["mu_star"][()]), mu_star)
            self.assertAlmostEqual(float(g.attrs["delta"]), 4 / 6)

    def test_failed_runs_drop_their_block_or_are_refused(self):
        # x1 out of the model's [0, 1]: a sampled value past it fails that run (and only its block).
        params = {"x1": [0, 1], "x2": [0, 1]}
        study = {"model": "sobol_g", "base": {"a": [0.0, 1.0]}, "axes": [{"saltelli": {"n": 64, "params": params}}]}
        study_path = self.write_study("f.json", study)
        out = self.path("f.h5")
        run(["run", study_path, "-o", out, "--quiet"], binary=SWEEP, check=0)
        with h5py.File(out, "r+") as f:  # mark one run of block 3 failed, as a crashed run would be
            status = f["runs/status"]
            status[3 * 4 + 1] = 1
        r = run(["analyze", "sobol", out, "--output", "y", "--failed", "refuse"], binary=SWEEP, check=2)
        self.assertEqual(r.stderr.strip(), f"sweep: {out}: y: 1 of 64 blocks are not usable (1 with a failed run); pass --failed drop to leave them out")
        report = json.loads(run(["analyze", "sobol", out, "--output", "y", "--format", "json"], binary=SWEEP, check=0).stdout)
        self.assertEqual(report["outputs"][0]["sample_size"], 63)
        self.assertEqual(report["outputs"][0]["blocks_dropped"]["failed"], 1)

    def test_summarize_percentiles_are_exact(self):
        out = self.run_study("s", {"sample": {"method": "uniform", "n": 70000, "seed": 2, "params": {"x1": [0, 1], "x2": [0, 1]}}})
        r = run(["summarize", out, "--of", "y,x1", "--stat", "count,min,max,mean,std,p05,p50,p95,p99.9", "--format", "csv"],
                binary=SWEEP, check=0)
        rows = list(csv.DictReader(io.StringIO(r.stdout)))
        with h5py.File(out, "r") as f:
            data = {"y": f["runs/y"][()], "x1": f["runs/x1"][()]}
        self.assertEqual([row["output"] for row in rows], ["y", "x1"])
        for row in rows:
            v = data[row["output"]]
            self.assertEqual(int(float(row["count"])), 70000)
            self.assertEqual(float(row["min"]), v.min())
            self.assertAlmostEqual(float(row["std"]), float(np.std(v, ddof=1)), places=12)
            for p in ("05", "50", "95", "99.9"):
                self.assertEqual(float(row["p" + p]), float(np.percentile(v, float(p))), p)

    def test_summarize_by_a_numeric_grid_axis(self):
        study = self.write_study("n.json", {"model": "sobol_g", "axes": [
            {"param": "x1", "values": [0.9, 0.1, 0.5]},
            {"sample": {"method": "lhs", "n": 50, "seed": 3, "params": {"x2": [0, 1]}}}]})
        out = self.path("n.h5")
        run(["run", study, "-o", out, "--quiet"], binary=SWEEP, check=0)
        report = json.loads(run(["summarize", out, "--by", "x1", "--of", "y", "--stat", "count,max,p50", "--format", "json"],
                                binary=SWEEP, check=0).stdout)
        self.assertEqual([g["key"]["x1"] for g in report["groups"]], [0.1, 0.5, 0.9])  # sorted by key
        with h5py.File(out, "r") as f:
            x1, y = f["runs/x1"][()], f["runs/y"][()]
        for g in report["groups"]:
            values = y[x1 == g["key"]["x1"]]
            self.assertEqual(g["outputs"]["y"]["count"], 50)
            self.assertEqual(g["outputs"]["y"]["max"], float(values.max()))
            self.assertEqual(g["outputs"]["y"]["p50"], float(np.percentile(values, 50)))
        self.assertEqual(report["groups"][1]["outputs"]["y"]["max"], 0.0)  # x1 = 0.5 zeroes the a_1 = 0 factor

    def test_summarize_bad_stat(self):
        out = self.run_study("b", {"param": "x1", "values": [0.1, 0.2]})
        r = run(["summarize", out, "--of", "y", "--stat", "median"], binary=SWEEP, check=2)
        self.assertEqual(r.stderr.strip(), f'sweep: {out}: --stat "median": unknown statistic (expected count, min, max, mean, std '
                         'or pNN with NN a percent in [0, 100], e.g. p05, p50, p99.9)')


@unittest.skipUnless(has_model("ishigami"), "sweep built without the analytic models")
class Determinism(TempDirTest):
    def analysis(self, out):
        r = run(["analyze", "sobol", out, "--output", "y", "--format", "json", "--bootstrap", "50", "--seed", "3", "--no-write"],
                binary=SWEEP, check=0)
        return json.loads(r.stdout)

    def test_same_design_and_indices_at_any_thread_or_shard_count(self):
        study = self.write_study("d.json", ishigami_study(300, second_order=True, seed=8))
        outs = {}
        for j in ("1", "2"):
            outs[j] = self.path(f"j{j}.h5")
            run(["run", study, "-o", outs[j], "-j", j, "--quiet"], binary=SWEEP, check=0)
        parts = []
        for k in (0, 1, 2):
            parts.append(self.path(f"part{k}.h5"))
            run(["run", study, "-o", parts[-1], "--shard", f"{k}/3", "--quiet"], binary=SWEEP, check=0)
        outs["merged"] = self.path("merged.h5")
        run(["merge", outs["merged"], *parts], binary=SWEEP, check=0)
        columns = {}
        for name, out in outs.items():
            with h5py.File(out, "r") as f:
                columns[name] = {c: f["runs/" + c][()] for c in ("x1", "x2", "x3", "y", "design.block", "design.matrix")}
        for name in ("2", "merged"):
            for c, v in columns["1"].items():
                self.assertTrue(np.array_equal(v, columns[name][c]), f"{name}: {c}")
        reference = self.analysis(outs["1"])
        self.assertEqual(self.analysis(outs["merged"]), reference)
        s2 = reference["outputs"][0]["inputs"][0]["S2"]
        self.assertEqual(sorted(s2), ["x2", "x3"])  # S2 of x1 with each later input
        self.assertEqual(self.analysis(outs["2"]), reference)


class ExampleStudies(TempDirTest):
    """The README's sensitivity studies are valid designs of the sizes it states (running them is
    the README test's job)."""

    def test_each_validates_with_its_run_count(self):
        from support import SOURCE_DIR
        expected = {"ishigami-saltelli": 8192 * 5, "sensitivity-dymol-rear-wheel": 512 * 6,
                    "sensitivity-train-impact": 256 * 6, "sensitivity-m151-foomax": 512 * 6}
        for name, runs in expected.items():
            path = os.path.join(SOURCE_DIR, "configs", name + ".json")
            with open(path) as f:
                model = json.load(f)["model"]
            if not has_model(model):
                continue
            r = run(["validate", path], binary=SWEEP, check=0)
            self.assertEqual(r.stdout.strip(), f"{path}: ok ({runs} runs of model {model})")


@unittest.skipUnless(has_model("ishigami"), "sweep built without the analytic models")
class SensitivityPlot(TempDirTest):
    def test_bars_for_each_analysed_output_and_a_clear_error_without(self):
        study = self.write_study("s.json", ishigami_study(256, seed=4))
        out = self.path("s.h5")
        run(["run", study, "-o", out, "--quiet"], binary=SWEEP, check=0)
        r = run(["plot", out, "--kind", "sensitivity", "-o", self.dir], binary=SWEEP, check=2)
        self.assertEqual(r.stderr.strip(), f"sweep: {out}: --kind sensitivity needs indices under /analysis "
                         f"(run sweep analyze sobol|morris {out} --output NAME first)")
        run(["analyze", "sobol", out, "--output", "y", "--bootstrap", "50"], binary=SWEEP, check=0)
        r = run(["plot", out, "--kind", "sensitivity", "-o", self.dir], binary=SWEEP, check=0)
        png = self.path("s-sensitivity-sobol-y.png")
        self.assertEqual(r.stdout.strip(), png)
        from PIL import Image
        with Image.open(png) as im:
            self.assertGreater(im.size[0], 400)
            pixels = np.asarray(im.convert("RGB"), dtype=float)
        self.assertGreater(pixels.std(), 10.0)  # not blank: bars drawn


if __name__ == "__main__":
    unittest.main()
