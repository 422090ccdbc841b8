"""sweep run --reuse: a grown study computes only its new runs, and its file equals a fresh run."""
import copy
import json
import os
import shutil
import unittest

import h5py
import numpy as np

import glob
import signal
import subprocess
import time

from support import SOURCE_DIR, SWEEP, TESTBIN, TempDirTest, has_model, run


def contents(path):
    """Every dataset of a results file but the timings, as bytes or lists: what a fresh run decides."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and name != "runs/wall_s" and not name.startswith("provenance"):
                value = obj[()]
                out[name] = value.tobytes() if isinstance(value, np.ndarray) and value.dtype.kind in "fiub" else repr(value)
        f.visititems(visit)
    return out


def attrs(path, group="provenance"):
    with h5py.File(path, "r") as f:
        return {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f[group].attrs.items()}


@unittest.skipUnless(has_model("dymol") and has_model("train") and has_model("obstacle"), "needs the three models")
class ReuseTest(TempDirTest):
    def setUp(self):
        super().setUp()
        shutil.copytree(os.path.join(SOURCE_DIR, "configs"), self.path("configs"))

    def sweep(self, args, check=0):
        return run(args, binary=SWEEP, cwd=self.dir, check=check)

    def study(self, name):
        with open(self.path(os.path.join("configs", name))) as f:
            return json.load(f)

    def write(self, name, study):
        path = self.path(os.path.join("configs", name))
        with open(path, "w") as f:
            json.dump(study, f, indent=2)
        return path

    def grow(self, config, edit, added):
        """Runs `config`, grows it with `edit`, reruns with --reuse and compares with a fresh run."""
        old = self.study(config)
        new = copy.deepcopy(old)
        edit(new)
        old_path, new_path = self.write("old.json", old), self.write("new.json", new)
        self.sweep(["run", old_path, "-o", "old.h5", "-q"])
        grown = self.sweep(["run", new_path, "-o", "grown.h5", "--reuse", "old.h5"])
        self.sweep(["run", new_path, "-o", "fresh.h5", "-q"])
        with h5py.File(self.path("old.h5"), "r") as f:
            old_rows = len(f["runs/run_id"])
        with h5py.File(self.path("fresh.h5"), "r") as f:
            new_rows = len(f["runs/run_id"])
        self.assertEqual(new_rows - old_rows, added)
        self.assertIn(f"sweep: reusing {old_rows} of {new_rows} runs: {old_rows} from old.h5\n", grown.stderr)
        self.assertIn(f"sweep: {added} computed, {old_rows} reused from old.h5\n", grown.stderr)
        p = attrs(self.path("grown.h5"))
        self.assertEqual((p["computed"], p["reused"]), (added, old_rows))
        self.assertEqual(json.loads(p["reused_from"]), [{"file": "old.h5", "runs": old_rows}])
        self.assertEqual(contents(self.path("grown.h5")), contents(self.path("fresh.h5")))
        info = self.sweep(["info", "grown.h5"]).stdout
        self.assertIn(f"reuse      {added} computed, {old_rows} reused from old.h5\n", info)
        return grown

    def test_dymol_study_grown_by_one_speed(self):
        def add_speed(s):
            s["axes"][3]["values"].append(70)
        self.grow("dymol-crossing-geometry-speed.json", add_speed, 48)

    def test_train_study_grown_by_one_consist(self):
        def add_consist(s):
            s["axes"][1]["cases"].append({"consist": ["tank-loaded", "tank-loaded", "box-empty"], "impacted_car": 3})
            s["axes"][1]["labels"].append("2 loaded tanks -> empty box")
        self.grow("train-impact-speed-consist.json", add_consist, 26)

    def test_obstacle_table_grown_by_one_width(self):
        def add_width(s):
            s["axes"][2]["values"].insert(1, 12.0)
        self.grow("nrmm-table-m151.json", add_width, 24)


@unittest.skipUnless(has_model("dymol"), "needs the dymol model")
class RecomputeTest(TempDirTest):
    """A stored run whose input differs in any leaf is run again; a hash collision adopts nothing."""

    def setUp(self):
        super().setUp()
        shutil.copytree(os.path.join(SOURCE_DIR, "configs"), self.path("configs"))
        with open(self.path("configs/dymol-crossing-geometry-speed.json")) as f:
            study = json.load(f)
        study["axes"] = [{"param": "crossing.ramp_rise_in", "values": [1.0, 2.0]}, {"param": "speed_mph", "values": [20, 40, 60]}]
        self.base = study
        self.old = self.write(study)
        self.sweep(["run", self.old, "-o", "old.h5", "-q"])

    def sweep(self, args, check=0):
        return run(args, binary=SWEEP, cwd=self.dir, check=check)

    def write(self, study, name="small.json"):
        path = self.path(os.path.join("configs", name))
        with open(path, "w") as f:
            json.dump(study, f, indent=2)
        return path

    def reused(self, study_path, *extra):
        r = self.sweep(["run", study_path, "-o", "new.h5", "--force", "--reuse", "old.h5", *extra])
        self.sweep(["run", study_path, "-o", "fresh.h5", "--force", "-q"])
        self.assertEqual(contents(self.path("new.h5")), contents(self.path("fresh.h5")))
        p = attrs(self.path("new.h5"))
        return p["computed"], p["reused"], r.stderr

    def test_unchanged_study_reuses_every_run(self):
        self.assertEqual(self.reused(self.old)[:2], (0, 6))

    def test_a_changed_base_leaf_reruns_every_run(self):
        study = copy.deepcopy(self.base)
        study["base"]["pavement"]["rear"]["left"]["damping_lb_s_per_in"] = 101.0
        self.assertEqual(self.reused(self.write(study, "leaf.json"))[:2], (6, 0))

    def test_a_changed_axis_value_reruns_its_runs_only(self):
        study = copy.deepcopy(self.base)
        study["axes"][1]["values"] = [20, 45, 60]
        self.assertEqual(self.reused(self.write(study, "axis.json"))[:2], (2, 4))

    def test_an_edited_ref_file_reruns_every_run(self):
        vehicle = self.path("configs/vehicles/dymol-truck-26k.json")
        with open(vehicle) as f:
            text = f.read()
        with open(vehicle, "w") as f:
            f.write(text.replace('"suspension_damping_lb_s_per_in": 10.0', '"suspension_damping_lb_s_per_in": 11.0', 1))
        computed, reused, _ = self.reused(self.old)
        self.assertEqual((computed, reused), (6, 0))

    def test_an_edited_profile_file_reruns_its_runs(self):
        with open(self.path("configs/dymol-measured-profile-speed.json")) as f:
            study = json.load(f)
        study["axes"] = [{"param": "speed_mph", "values": [20, 40]}]
        path = self.write(study, "profile.json")
        self.sweep(["run", path, "-o", "old.h5", "--force", "-q"])
        self.assertEqual(self.reused(path)[:2], (0, 2))
        with open(self.path("configs/profiles/dymol-rough-road.csv"), "a") as f:
            f.write("\n")
        self.assertEqual(self.reused(path)[:2], (2, 0))

    def test_a_forced_hash_collision_is_not_adopted(self):
        # run 1's stored hash becomes run 4's: run 4 finds only run 1's text (not equal) and is
        # computed; run 1 no longer finds its own hash and is computed too
        with h5py.File(self.path("old.h5"), "r+") as f:
            h = f["inputs/hash"][()]
            h[1], h[4] = h[4], h[4] ^ np.uint64(1)
            f["inputs/hash"][...] = h
        computed, reused, _ = self.reused(self.old)
        self.assertEqual((computed, reused), (2, 4))

    def test_another_model_version_is_not_reused(self):
        with h5py.File(self.path("old.h5"), "r+") as f:
            f["study"].attrs["model_version"] = "0.0.1"
        computed, reused, stderr = self.reused(self.old)
        self.assertEqual((computed, reused), (6, 0))
        self.assertRegex(stderr, r"sweep: old.h5: no run reused: written by model dymol 0.0.1, this study runs model dymol \S+\n")

    def test_series_are_copied_and_never_made_up(self):
        with_series = copy.deepcopy(self.base)
        with_series["outputs"] = {"series": True}
        path = self.write(with_series, "series.json")
        computed, reused, stderr = self.reused(path)  # old.h5 holds no series
        self.assertEqual((computed, reused), (6, 0))
        self.assertIn('sweep: old.h5: no run reused: holds no series, which this study stores ("outputs": {"series": true})\n', stderr)
        self.sweep(["run", path, "-o", "old.h5", "--force", "-q"])
        self.assertEqual(self.reused(path)[:2], (0, 6))  # series and all, equal to a fresh run
        self.assertEqual(self.reused(self.old)[:2], (0, 6))  # a study without series takes the numbers only

    def test_a_missing_file_is_an_error(self):
        r = self.sweep(["run", self.old, "-o", "new.h5", "--reuse", "none.h5"], check=2)
        self.assertEqual(r.stderr, "sweep: --reuse: none.h5: no such file or folder\n")

    def test_a_folder_of_results_and_shards(self):
        os.mkdir(self.path("old"))
        os.rename(self.path("old.h5"), self.path("old/a.h5"))
        for k in (0, 1):
            self.sweep(["run", self.old, "-o", f"part{k}.h5", "--shard", f"{k}/2", "--reuse", "old", "-q"])
            self.assertEqual(attrs(self.path(f"part{k}.h5"))["reused"], 3)
        self.sweep(["merge", "merged.h5", "part0.h5", "part1.h5"])
        p = attrs(self.path("merged.h5"))
        self.assertEqual((p["computed"], p["reused"], json.loads(p["reused_from"])), (0, 6, [{"file": "old/a.h5", "runs": 6}]))
        self.assertIn("reuse      0 computed, 6 reused from old/a.h5\n", self.sweep(["info", "merged.h5"]).stdout)
        self.sweep(["run", self.old, "-o", "fresh.h5", "-q"])
        self.assertEqual(contents(self.path("merged.h5")), contents(self.path("fresh.h5")))


class OscillatorReuseTest(TempDirTest):
    """Failed runs, --resume and --no-journal, on the test model."""

    def test_failed_runs_are_reused_only_when_asked(self):
        grid = {"model": "oscillator", "base": {"x0_m": 0.02, "fail_above_stiffness": 250},
                "axes": [{"param": "stiffness_n_per_m", "values": [100, 200, 300, 400]}]}
        old = self.write_study("old.json", grid)
        run(["run", old, "-o", self.path("old.h5"), "-q"], check=1)
        grown = self.write_study("new.json", dict(grid, axes=[{"param": "stiffness_n_per_m", "values": [100, 200, 300, 400, 500]}]))
        run(["run", grown, "-o", self.path("a.h5"), "-q", "--reuse", self.path("old.h5")], check=1)
        self.assertEqual((attrs(self.path("a.h5"))["computed"], attrs(self.path("a.h5"))["reused"]), (3, 2))
        run(["run", grown, "-o", self.path("b.h5"), "-q", "--reuse", self.path("old.h5"), "--reuse-failed", "--no-journal"], check=1)
        self.assertEqual((attrs(self.path("b.h5"))["computed"], attrs(self.path("b.h5"))["reused"]), (1, 4))
        run(["run", grown, "-o", self.path("fresh.h5"), "-q"], check=1)
        self.assertEqual(contents(self.path("a.h5")), contents(self.path("fresh.h5")))
        self.assertEqual(contents(self.path("b.h5")), contents(self.path("fresh.h5")))
        with h5py.File(self.path("b.h5"), "r") as f:
            self.assertEqual(f["failures/message"][0].decode(), "stiffness 300 N/m is above fail_above_stiffness")

    def test_an_interrupted_study_resumes_with_its_reused_runs_on_record(self):
        axis = lambda n: [{"param": "x0_m", "values": [round(0.01 * (k + 1), 2) for k in range(n)]}]
        old = self.write_study("old.json", {"model": "oscillator", "base": {"sleep_s": 0.1}, "axes": axis(6)})
        run(["run", old, "-o", self.path("old.h5"), "-q", "-j", "2"], check=0)
        grown = self.write_study("new.json", {"model": "oscillator", "base": {"sleep_s": 0.1}, "axes": axis(36)})
        out = self.path("new.h5")
        process = subprocess.Popen([TESTBIN, "run", grown, "-o", out, "-j", "1", "-q", "--reuse", self.path("old.h5")],
                                   stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 60
        while len(glob.glob(out + ".partial/batch-*.h5")) < 2 and time.monotonic() < deadline:
            time.sleep(0.05)
        process.send_signal(signal.SIGINT)
        _, stderr = process.communicate(timeout=60)
        self.assertEqual(process.returncode, 3, stderr)
        self.assertIn(f"--reuse {self.path('old.h5')} --resume", stderr.replace("'", ""))
        self.assertTrue(glob.glob(out + ".partial/reuse-000.json"))
        run(["run", grown, "-o", out, "-q", "--resume"], check=0)
        p = attrs(out)
        self.assertEqual((p["computed"], p["reused"]), (30, 6))
        self.assertEqual(json.loads(p["reused_from"]), [{"file": self.path("old.h5"), "runs": 6}])
        run(["run", grown, "-o", self.path("fresh.h5"), "-q", "-j", "2"], check=0)
        self.assertEqual(contents(out), contents(self.path("fresh.h5")))


if __name__ == "__main__":
    unittest.main()
