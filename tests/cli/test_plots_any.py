#!/usr/bin/python3
"""sweep plot --x/--y for any study, --format, several runs' histories, and studies with no clean
run: real studies run by the real `sweep`; labels read back from matplotlib's own text objects."""
import json
import os
import shutil
import sys
import tempfile
import unittest

import h5py

from support import SOURCE_DIR, SWEEP, has_model, run

sys.path.insert(0, os.path.join(SOURCE_DIR, "scripts"))
import plot  # noqa: E402

CONFIGS = os.path.join(SOURCE_DIR, "configs")


def study_from(folder, name, edit):
    for sub in ("vehicles", "cars", "profiles"):
        if not os.path.isdir(os.path.join(folder, sub)):
            shutil.copytree(os.path.join(CONFIGS, sub), os.path.join(folder, sub))
    with open(os.path.join(CONFIGS, name + ".json")) as f:
        study = json.load(f)
    study.pop("output", None)
    edit(study)
    path = os.path.join(folder, study["name"] + ".json")
    with open(path, "w") as f:
        json.dump(study, f)
    return path


def dymol_zip(study):
    study["name"] = "dymol-zip"
    study["axes"] = [{"zip": {"crossing.ramp_rise_in": [1, 2], "crossing.ramp_length_in": [24, 36]}},
                     {"param": "speed_mph", "values": [10, 30, 50]}]


def train_lists(study):
    study["name"] = "train-lists"
    study["outputs"] = {"series": True}
    study["axes"] = [{"param": "consist", "values": [["tank-loaded", "box-empty"], ["tank-loaded"] * 3 + ["box-empty"]]},
                     {"param": "impact_speed_mph", "values": [6, 10]}]


class Figures:
    """Replaces plot.save to keep every figure's texts before it is written."""
    def __init__(self):
        self.texts = []
        self._save = plot.save

    def __enter__(self):
        def save(fig, out_dir, name, description):
            texts = [t.get_text() for t in fig.findobj(plot.matplotlib.text.Text)]
            self.texts.append(texts)
            return self._save(fig, out_dir, name, description)
        plot.save = save
        return self

    def __exit__(self, *exc):
        plot.save = self._save


@unittest.skipUnless(has_model("dymol") and has_model("train"), "this build has not every model")
class AnyStudy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls._tmp = tempfile.TemporaryDirectory(prefix="sweep-plots-any-")
        cls.dir = cls._tmp.name
        cls.results = {}
        for key, (name, edit) in {"zip": ("dymol-crossing-geometry-speed", dymol_zip),
                                  "lists": ("train-impact-speed-consist", train_lists)}.items():
            out = os.path.join(cls.dir, key + ".h5")
            run(["run", study_from(cls.dir, name, edit), "-o", out, "-q"], binary=SWEEP, check=0)
            cls.results[key] = out

    @classmethod
    def tearDownClass(cls):
        cls._tmp.cleanup()

    def in_process(self, *args):
        with Figures() as figures:
            self.assertEqual(plot.main(list(args) + ["-o", os.path.join(self.dir, "out")]), 0)
        self.assertEqual(len(figures.texts), 1)
        return figures.texts[0]

    def test_zip_axis_is_one_labelled_dimension(self):
        texts = self.in_process(self.results["zip"], "--x", "speed_mph", "--y", "load_coefficient_1r",
                                "--hue", "crossing.ramp_rise_in")
        self.assertIn("ramp rise 1 in, ramp length 24 in", texts)
        self.assertIn("ramp rise 2 in, ramp length 36 in", texts)
        self.assertIn("vehicle speed (mph)", texts)
        self.assertIn("dynamic load coefficient of wheel 1R (–)", texts)
        self.assertIn("no failed or flagged runs", texts)

    def test_list_valued_axis_is_labelled_short(self):
        texts = self.in_process(self.results["lists"], "--x", "impact_speed_mph", "--y",
                                "impacted_coupler_peak_buff_force_kips", "--hue", "consist")
        self.assertIn("consist tank-loaded + box-empty", texts)
        self.assertIn("consist 3×tank-loaded + box-empty", texts)
        self.assertFalse(any("[" in t for t in texts), texts)  # no JSON in the legend

    def test_panels_and_title(self):
        texts = self.in_process(self.results["zip"], "--x", "speed_mph", "--y", "maysmeter_in", "--col", "crossing.ramp_rise_in",
                                "--title", "Maysmeter by ramp")
        self.assertIn("Maysmeter by ramp", texts)
        self.assertIn("ramp rise 1 in, ramp length 24 in", texts)  # a panel title, once per panel
        self.assertEqual(texts.count("ramp rise 2 in, ramp length 36 in"), 1)

    def test_formats_through_the_cli(self):
        magic = {"png": b"\x89PNG", "pdf": b"%PDF", "svg": b"<?xml"}
        for fmt, head in magic.items():
            with self.subTest(fmt=fmt):
                r = run(["plot", self.results["zip"], "--x", "speed_mph", "--y", "maysmeter_in", "--format", fmt,
                         "-o", os.path.join(self.dir, fmt)], binary=SWEEP, check=0)
                path = r.stdout.split()[0]
                self.assertTrue(path.endswith("." + fmt), path)
                with open(path, "rb") as f:
                    self.assertEqual(f.read(len(head)), head)
                self.assertGreater(os.path.getsize(path), 10_000)

    def test_bad_arguments(self):
        cases = [(["--x", "speed_mph"], "sweep: --x and --y go together: --x PARAM --y OUTPUT\n"),
                 (["--x", "speed", "--y", "maysmeter_in"],
                  f"sweep: {self.results['zip']}: --x: no column \"speed\" (parameters: crossing.ramp_length_in, "
                  "crossing.ramp_rise_in, speed_mph; outputs: see sweep info)\n"),
                 (["--format", "gif"], "sweep: --format: unknown format \"gif\" (expected png, pdf or svg)\n")]
        for args, message in cases:
            with self.subTest(args=args):
                r = run(["plot", self.results["zip"], "-o", os.path.join(self.dir, "bad")] + args, binary=SWEEP)
                self.assertEqual(r.returncode, 2)
                self.assertEqual(r.stderr, message)

    def test_several_runs_histories_overlaid(self):
        with h5py.File(self.results["lists"], "r") as f:
            names = sorted(f["series"].keys())
        name = next(n for n in names if "coupler_force" in n)
        texts = self.in_process(self.results["lists"], "--kind", "series", "--series", name, "--run-id", "0,3")
        labels = [t for t in texts if t.startswith("run ")]
        self.assertTrue(any(t.startswith("run 0 (consist tank-loaded + box-empty") for t in labels), labels)
        self.assertTrue(any(t.startswith("run 3 (consist 3×tank-loaded + box-empty") for t in labels), labels)

    def test_no_clean_run_is_said(self):
        broken = os.path.join(self.dir, "all-failed.h5")
        shutil.copy(self.results["zip"], broken)
        with h5py.File(broken, "r+") as f:
            f["runs/status"][...] = 1
        for args in (["--x", "speed_mph", "--y", "maysmeter_in"], ["--kind", "dlc"]):
            with self.subTest(args=args):
                r = run(["plot", broken, "-o", os.path.join(self.dir, "none")] + args, binary=SWEEP)
                self.assertEqual(r.returncode, 2)
                self.assertEqual(r.stderr, f"sweep: {broken}: no clean run to plot (6 failed runs left out; see sweep info --failures)\n")


if __name__ == "__main__":
    unittest.main()
