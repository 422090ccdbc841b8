#!/usr/bin/python3
"""sweep plot: every plot kind rendered from real example studies run by the real `sweep`, each PNG
checked for size, pixel dimensions and content (not blank), plus the bad-input messages."""
import json
import os
import shutil
import sys
import tempfile
import time
import unittest

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402  (python3-pil, a dependency of python3-matplotlib)

from support import SOURCE_DIR, SWEEP, run  # noqa: E402

CONFIGS = os.path.join(SOURCE_DIR, "configs")


def study_copy(folder, name, edit, as_name):
    """configs/NAME.json edited by `edit`, as FOLDER/AS_NAME.json (its $ref folders copied alongside)."""
    for sub in ("vehicles", "cars", "profiles"):
        if not os.path.isdir(os.path.join(folder, sub)):
            shutil.copytree(os.path.join(CONFIGS, sub), os.path.join(folder, sub))
    with open(os.path.join(CONFIGS, name + ".json")) as f:
        study = json.load(f)
    study.pop("output", None)
    edit(study)
    path = os.path.join(folder, as_name + ".json")
    with open(path, "w") as f:
        json.dump(study, f)
    return path


def with_series(*axes, unlabel=False):
    """An edit: outputs.series on, axis k reduced to the values given for it (None: as is), and
    with `unlabel` the cases axes without their name and labels."""
    def edit(study):
        study["outputs"] = {"series": True}
        for axis in study["axes"]:
            if unlabel and "cases" in axis:
                axis.pop("name", None)
                axis.pop("labels", None)
        for axis, values in zip(study["axes"], axes):
            if values is not None:
                axis.pop("range", None)
                axis["values"] = values
    return edit


class Plots(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls._tmp = tempfile.TemporaryDirectory(prefix="sweep-plots-")
        cls.dir = cls._tmp.name
        cls.results, cls.seconds = {}, {}
        studies = {
            "nrmm": os.path.join(CONFIGS, "nrmm-table-m151.json"),
            "impact": os.path.join(CONFIGS, "train-impact-speed-consist.json"),
            "dlc": os.path.join(CONFIGS, "dymol-crossing-geometry-speed.json"),
            # the same studies with their histories, fewer runs
            "nrmm-series": study_copy(cls.dir, "nrmm-table-m151", with_series(None, [112, 164], [29.88]), "nrmm-series"),
            "impact-series": study_copy(cls.dir, "train-impact-speed-consist", with_series([6, 10], None, [False], unlabel=True),
                                        "impact-series"),
            "dlc-series": study_copy(cls.dir, "dymol-crossing-geometry-speed", with_series([1.0], [0.5], [1.5], [20, 50]),
                                     "dlc-series"),
            # a 100 in step at 248 deg: runs 69 and 70 step toward OBS78B's 200000-position limit
            # (20 s each) and fail on the 1 s time budget; the others take milliseconds
            "nrmm-failing": study_copy(cls.dir, "nrmm-table-m151", lambda s: s["axes"][0].update(values=[3.15, 33.46, 100]),
                                       "nrmm-failing"),
        }
        for key, study in studies.items():
            out = os.path.join(cls.dir, key + ".h5")
            start = time.monotonic()
            failing = key == "nrmm-failing"
            run(["run", study, "-o", out, "-q", "-j", "2"] + (["--time-budget", "1"] if failing else []), binary=SWEEP,
                check=1 if failing else 0)
            cls.seconds[key] = time.monotonic() - start
            print(f"{key}: {cls.seconds[key]:.2f} s", file=sys.stderr)
            cls.results[key] = out

    @classmethod
    def tearDownClass(cls):
        cls._tmp.cleanup()

    def plot(self, key, *args, check=0):
        return run(["plot", self.results[key], "-o", os.path.join(self.dir, "png")] + list(args), binary=SWEEP, check=check)

    def assert_png(self, path, min_width=800, min_height=450):
        """A real picture: tens of kB, a figure's pixel size, not one colour, many distinct colours."""
        self.assertTrue(os.path.isfile(path), path)
        self.assertGreater(os.path.getsize(path), 20_000, path)
        pixels = matplotlib.image.imread(path)
        height, width = pixels.shape[:2]
        self.assertGreaterEqual(width, min_width, path)
        self.assertGreaterEqual(height, min_height, path)
        self.assertLessEqual(max(width, height), 3000, path)
        rgb = pixels[..., :3]
        self.assertGreater(float(rgb.std()), 0.05, f"{path}: nearly blank")
        colours = np.unique((rgb * 31).round().astype(np.uint8).reshape(-1, 3), axis=0)
        self.assertGreater(len(colours), 40, f"{path}: only {len(colours)} distinct colours")
        non_white = float((rgb.min(axis=2) < 0.9).mean())
        self.assertGreater(non_white, 0.02, f"{path}: {non_white:.1%} of the pixels drawn")
        return rgb

    def description(self, path):
        return Image.open(path).text.get("Description", "")

    def written(self, result):
        paths = result.stdout.split()
        for p in paths:
            self.assertTrue(os.path.isfile(p), p)
        return paths

    def test_nrmm_heat_maps(self):
        paths = self.written(self.plot("nrmm"))
        stem = os.path.join(self.dir, "png", "nrmm")
        self.assertEqual(paths, [stem + "-clrmin.png", stem + "-foomax.png"])
        clrmin = self.assert_png(paths[0], min_width=1800, min_height=400)
        self.assert_png(paths[1], min_width=1800, min_height=400)
        # CLRMIN < 0 (hang-up) is red, > 0 blue: the M151 table has both
        red = ((clrmin[..., 0] > 0.6) & (clrmin[..., 1] < 0.35) & (clrmin[..., 2] < 0.35)).mean()
        blue = ((clrmin[..., 2] > 0.5) & (clrmin[..., 0] < 0.3)).mean()
        self.assertGreater(red, 0.003)
        self.assertGreater(blue, 0.05)
        self.assertEqual(self.description(paths[0]), f"nrmm clrmin_in of {self.results['nrmm']}: no failed or flagged runs")

    def test_nrmm_failed_run_is_said(self):
        # 100 in obstacles: two time out (failed), four end with a solver failure (flagged, OBS78B's
        # "EQSOL CANNOT SOLVE"): neither is drawn as a value
        with h5py.File(self.results["nrmm-failing"], "r") as f:
            status = f["runs/status"][()]
            self.assertEqual([int(i) for i in np.flatnonzero(status == 1)], [69, 70])
            self.assertEqual([int(i) for i in np.flatnonzero(status == 3)], [48, 49, 50, 71])
            self.assertEqual(list(f["failures/run_id"][()]), [48, 49, 50, 69, 70, 71])
        paths = self.written(self.plot("nrmm-failing"))
        self.assertEqual(len(paths), 2)
        for p in paths:
            self.assert_png(p, min_width=1800, min_height=450)
            self.assertTrue(self.description(p).endswith(": 2 failed, 4 flagged runs left out"), self.description(p))

    def test_impact_force_vs_speed(self):
        paths = self.written(self.plot("impact", "--kind", "impact"))
        self.assertEqual(paths, [os.path.join(self.dir, "png", "impact-impact.png")])
        self.assert_png(paths[0])
        description = self.description(paths[0])
        self.assertTrue(description.startswith(f"impact of {self.results['impact']}: no failed or flagged runs; "), description)
        # every consist is named once, with both IC values; consists whose peaks coincide share a curve
        curves = description.split(" curves: ")[1].split(" | ")
        self.assertEqual(int(description.split("; ")[1].split()[0]), len(curves))
        named = [c for curve in curves for c in curve.split(" & ")]
        with open(os.path.join(CONFIGS, "train-impact-speed-consist.json")) as f:
            labels = next(axis["labels"] for axis in json.load(f)["axes"] if "cases" in axis)
        self.assertEqual(sorted(named), sorted(f"{label} (impacted end coupled: no, yes)" for label in labels))

    def test_unlabelled_cases_are_described(self):
        # impact-series drops the consist axis's name and labels: the legend describes each case
        result = self.plot("impact-series", "--kind", "impact")
        (path,) = self.written(result)
        self.assert_png(path)
        curves = self.description(path).split(" curves: ")[1].replace(" & ", " | ").split(" | ")
        self.assertEqual(sorted(curves), sorted([
            "tank-loaded + box-empty, impacted car 2 (impacted end coupled: no)",
            "3×tank-loaded + box-empty, impacted car 4 (impacted end coupled: no)",
            "5×tank-loaded + box-empty, impacted car 6 (impacted end coupled: no)",
            "2×tank-loaded, impacted car 2 (impacted end coupled: no)"]))

    def test_failed_runs_are_counted(self):
        # a copy of the real impact and dlc results with two runs marked failed (status 1) and one
        # flagged (status 3): those models' example studies have no failing runs
        for key in ("impact", "dlc"):
            doctored = os.path.join(self.dir, key + "-doctored.h5")
            shutil.copyfile(self.results[key], doctored)
            with h5py.File(doctored, "r+") as f:
                status = f["runs/status"][()]
                status[[3, 7]] = 1
                status[11] = 3
                f["runs/status"][...] = status
            result = run(["plot", doctored, "-o", os.path.join(self.dir, "doctored")], binary=SWEEP, check=0)
            (path,) = self.written(result)
            self.assert_png(path)
            self.assertTrue(self.description(path).startswith(f"{key} of {doctored}: 2 failed, 1 flagged runs left out; "), self.description(path))
            if key == "impact":  # a failed point leaves a gap in its curve, not a curve of its own
                self.assertIn("; 3 curves: ", self.description(path))

    def test_dlc_small_multiples(self):
        paths = self.written(self.plot("dlc"))
        self.assertEqual(paths, [os.path.join(self.dir, "png", "dlc-dlc.png")])
        # 4 ramp rises x 4 rail heights: 16 panels, so a tall figure
        self.assert_png(paths[0], min_width=1200, min_height=1000)
        self.assertEqual(self.description(paths[0]), f"dlc of {self.results['dlc']}: no failed or flagged runs; 16 panels x 3 lines")

    def test_series_of_one_run(self):
        cases = [("nrmm-series", "clearance_in", "3"), ("impact-series", "coupler_force_kips", "5"),
                 ("dlc-series", "load_1l_lb", "1")]
        for key, name, run_id in cases:
            result = self.plot(key, "--kind", "series", "--series", name, "--run-id", run_id)
            expected = os.path.join(self.dir, "png", f"{key}-{name}-run{run_id}.png")
            self.assertEqual(self.written(result), [expected])
            self.assert_png(expected)
            self.assertEqual(self.description(expected), f"series {name} of run {run_id} of {self.results[key]}")

    def test_default_kind_and_folder(self):
        # no --kind: the kind follows the model; no -o: the PNG goes next to the results file
        result = run(["plot", self.results["impact-series"]], binary=SWEEP, check=0)
        self.assertEqual(self.written(result), [os.path.join(self.dir, "impact-series-impact.png")])
        # a series without --run-id: the first ok run
        result = run(["plot", self.results["dlc-series"], "--kind", "series", "--series", "maysmeter_in", "-o",
                      os.path.join(self.dir, "new", "folder")], binary=SWEEP, check=0)
        self.assertEqual(self.written(result), [os.path.join(self.dir, "new", "folder", "dlc-series-maysmeter_in-run0.png")])

    def assert_refused(self, args, message):
        out = os.path.join(self.dir, "refused")
        result = run(["plot"] + args + ["-o", out], binary=SWEEP)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(result.stderr, message + "\n")
        self.assertEqual(result.stdout, "")
        self.assertFalse(os.path.exists(out) and os.listdir(out), "a refused plot wrote files")

    def test_bad_input(self):
        nrmm, series = self.results["nrmm"], self.results["nrmm-series"]
        stored = ("cg_x_in, cg_z_in, clearance_in, fsum_lb, normal_force_front_lb, normal_force_rear_lb, "
                  "normal_force_trailer_lb, pitch_rad, traction_coefficient")
        self.assert_refused([nrmm, "--kind", "heat"],
                            'sweep: --kind: unknown plot kind "heat" (expected nrmm, impact, dlc, series or sensitivity)')
        self.assert_refused([series, "--kind", "series", "--series", "speed"],
                            f"sweep: {series}: no series 'speed' (stored: {stored})")
        self.assert_refused([nrmm, "--kind", "series", "--series", "clearance_in"],
                            f"sweep: {nrmm}: no series 'clearance_in' (stored: none; run with outputs.series = true)")
        self.assert_refused([series, "--kind", "series"], f"sweep: {series}: --kind series needs --series NAME (stored: {stored})")
        self.assert_refused([series, "--kind", "series", "--series", "fsum_lb", "--run-id", "99"],
                            f"sweep: {series}: no run_id 99 in this file")
        self.assert_refused([nrmm, "--kind", "impact"],
                            f"sweep: {nrmm}: --kind impact plots train results; this file is from model obstacle")
        missing = os.path.join(self.dir, "missing.h5")
        self.assert_refused([missing], f"sweep: {missing}: cannot open the results file (no such file)")
        study = os.path.join(CONFIGS, "nrmm-table-m151.json")
        self.assert_refused([study], f"sweep: {study}: not an HDF5 file (expected a sweep results file, OUT.h5)")


if __name__ == "__main__":
    unittest.main()
