"""Integer outputs are int64 columns end to end (HDF5, /tables, CSV, merge, --reuse, Python), a
failed run's integer cells hold the column's missing_value; input files named inside a study are
taken from the study file's folder, whatever the working directory."""
import csv
import io
import json
import os
import shutil
import sys
import unittest

import h5py
import numpy as np

from support import SOURCE_DIR, SWEEP, TempDirTest, has_model, run

import sweep_results

MISSING = -(2 ** 63)


def obstacle_study(**extra):
    study = {
        "name": "types",
        "model": "obstacle",
        "base": {"vehicle": {"$ref": "vehicles/m151.json"},
                 "terrain": {"rolling_resistance": {"front": 0.0, "rear": 0.0, "trailer": 0.0}}, "grade_percent": 0.0,
                 "obstacle": {"width_in": 29.88}},
        "axes": [{"param": "obstacle.height_in", "values": [3.15, 15.75]},
                 {"param": "obstacle.approach_angle_deg", "values": [142, 180]}],
    }
    study.update(extra)
    return study


@unittest.skipUnless(has_model("obstacle"), "this build has no obstacle model")
class IntegerOutputs(TempDirTest):
    def setUp(self):
        super().setUp()
        shutil.copytree(os.path.join(SOURCE_DIR, "configs", "vehicles"), self.path("vehicles"))

    def sweep(self, args, check=0):
        return run(args, binary=SWEEP, cwd=self.dir, check=check)

    def test_integer_outputs_are_int64_columns_with_their_values(self):
        self.write_study("o.json", obstacle_study())
        self.sweep(["run", "o.json", "-o", "o.h5", "-q"])
        with h5py.File(self.path("o.h5"), "r") as f:
            for name in ("flag", "positions", "clrmin_position", "foomax_position", "clrmin_location", "forces_failed_positions"):
                self.assertEqual(f["runs/" + name].dtype, np.int64, name)
                self.assertEqual(f["runs/" + name].attrs["missing_value"], MISSING, name)
            self.assertEqual(f["runs/clrmin_in"].dtype, np.float64)
            self.assertNotIn("missing_value", f["runs/clrmin_in"].attrs)
            self.assertEqual(list(f["runs/status"][()]), [0, 0, 0, 0])
            # approach angle 180 deg is flat ground: OBS78B's flag 1 (the other runs: 0, normal)
            self.assertEqual(list(f["runs/flag"][()]), [0, 1, 0, 1])
            positions = f["runs/positions"][()]
            self.assertTrue(all(p > 0 for p in positions), positions)
            grid = f["tables/obstacle/flag"]
            self.assertEqual(grid.dtype, np.int64)
            self.assertEqual(grid.shape, (2, 2))
            self.assertEqual(grid[()].tolist(), [[0, 1], [0, 1]])
            self.assertEqual(grid.attrs["missing_value"], MISSING)
            self.assertEqual(f["tables/obstacle/clrmin"].dtype, np.float64)
        csv_text = self.sweep(["export", "o.h5", "--columns", "run_id,flag,positions"]).stdout
        rows = list(csv.reader(io.StringIO(csv_text)))
        self.assertEqual(rows[0], ["run_id", "flag", "positions"])
        self.assertEqual([r[1] for r in rows[1:]], ["0", "1", "0", "1"])
        self.assertEqual(rows[1][2], str(positions[0]))
        frame = sweep_results.load(self.path("o.h5"))
        self.assertEqual(str(frame["flag"].dtype), "Int64")
        self.assertEqual(frame["flag"].tolist(), [0, 1, 0, 1])
        self.assertEqual(frame["run_id"].dtype, np.int64)
        self.assertEqual(frame["clrmin_in"].dtype, np.float64)
        # the where filter compares integers as numbers
        self.assertEqual(sweep_results.load(self.path("o.h5"), columns=["run_id"], where="flag == 1")["run_id"].tolist(), [1, 3])
        self.assertEqual(self.sweep(["export", "o.h5", "--columns", "run_id", "--where", "flag >= 1"]).stdout, "run_id\n1\n3\n")

    def test_a_failed_run_has_no_integer_value(self):
        self.write_study("t.json", obstacle_study(time_budget_s=1e-9))
        self.sweep(["run", "t.json", "-o", "t.h5", "-q"], check=1)  # exit 1: failed runs
        with h5py.File(self.path("t.h5"), "r") as f:
            self.assertEqual(list(f["runs/status"][()]), [1, 1, 1, 1])
            self.assertEqual(f["runs/flag"].dtype, np.int64)
            self.assertEqual(list(f["runs/flag"][()]), [MISSING] * 4)
            self.assertEqual(f["tables/obstacle/flag"][()].tolist(), [[MISSING] * 2] * 2)
        rows = list(csv.reader(io.StringIO(self.sweep(["export", "t.h5", "--columns", "run_id,flag,clrmin_in"]).stdout)))
        self.assertEqual(rows[1:], [[str(k), "", "nan"] for k in range(4)])
        self.assertEqual(self.sweep(["export", "t.h5", "--columns", "run_id", "--where", "flag < 1"]).stdout, "run_id\n")
        frame = sweep_results.load(self.path("t.h5"))
        self.assertEqual(str(frame["flag"].dtype), "Int64")
        self.assertEqual(int(frame["flag"].isna().sum()), 4)
        self.assertEqual(len(sweep_results.load(self.path("t.h5"), columns=["run_id"], where="flag < 1")), 0)

    def float_layout(self, path):
        """Rewrites the integer outputs of `path` as the float64 columns an older sweep wrote."""
        with h5py.File(path, "r+") as f:
            for name in ("flag", "positions", "clrmin_position", "foomax_position", "clrmin_location", "forces_failed_positions"):
                d = f["runs/" + name]
                values, attrs = d[()].astype(np.float64), dict(d.attrs)
                values[d[()] == MISSING] = np.nan
                del f["runs/" + name]
                new = f["runs"].create_dataset(name, data=values)
                for key, value in attrs.items():
                    if key != "missing_value":
                        new.attrs[key] = value

    def test_files_of_the_float_layout_merge_reuse_and_export(self):
        self.write_study("o.json", obstacle_study())
        for k in range(2):
            self.sweep(["run", "o.json", "-o", f"p{k}.h5", "--shard", f"{k}/2", "-q"])
        self.float_layout(self.path("p0.h5"))  # one old part, one new: one int64 column
        self.sweep(["merge", "m.h5", "p0.h5", "p1.h5", "-q"])
        with h5py.File(self.path("m.h5"), "r") as f:
            self.assertEqual(f["runs/flag"].dtype, np.int64)
            self.assertEqual(list(f["runs/flag"][()]), [0, 1, 0, 1])
        self.sweep(["run", "o.json", "-o", "old.h5", "-q"])
        self.float_layout(self.path("old.h5"))
        self.assertEqual(self.sweep(["export", "old.h5", "--columns", "flag"]).stdout, "flag\n0\n1\n0\n1\n")
        self.assertIn("flag", self.sweep(["info", "old.h5"]).stdout)
        r = self.sweep(["run", "o.json", "-o", "new.h5", "--reuse", "old.h5"])
        with h5py.File(self.path("new.h5"), "r") as f:
            self.assertEqual((f["provenance"].attrs["computed"], f["provenance"].attrs["reused"]), (0, 4))
            self.assertEqual(f["runs/flag"].dtype, np.int64)
            self.assertEqual(list(f["runs/flag"][()]), [0, 1, 0, 1])
        compared = self.sweep(["compare", "old.h5", "new.h5"]).stdout
        self.assertIn("  flag: max abs diff 0; max rel diff 0\n", compared)


@unittest.skipUnless(has_model("dymol"), "this build has no dymol model")
class InputFilesFromTheStudyFolder(TempDirTest):
    """configs/dymol-measured-profile-speed.json names profiles/dymol-rough-road.csv beside it."""

    def setUp(self):
        super().setUp()
        shutil.copytree(os.path.join(SOURCE_DIR, "configs"), self.path("configs"))
        os.mkdir(self.path("elsewhere"))
        with open(self.path("configs/dymol-measured-profile-speed.json")) as f:
            study = json.load(f)
        study["axes"] = [{"param": "speed_mph", "values": [20, 40]}]
        del study["output"]
        self.study = study
        with open(self.path("configs/small.json"), "w") as f:
            json.dump(study, f)

    def sweep(self, args, cwd, check=0):
        return run(args, binary=SWEEP, cwd=cwd, check=check)

    def test_the_same_study_from_two_working_directories(self):
        self.sweep(["run", "configs/small.json", "-o", "a.h5", "-q"], cwd=self.dir)
        self.sweep(["run", "../configs/small.json", "-o", "b.h5", "-q"], cwd=self.path("elsewhere"))
        with h5py.File(self.path("a.h5"), "r") as a, h5py.File(self.path("elsewhere/b.h5"), "r") as b:
            self.assertEqual(list(a["runs/status"][()]), [0, 0])
            self.assertEqual(list(b["runs/status"][()]), [0, 0])
            self.assertEqual(a["study"].attrs["run_sha256"], b["study"].attrs["run_sha256"])
            self.assertEqual(a["runs/peak_load_1r_lb"][()].tolist(), b["runs/peak_load_1r_lb"][()].tolist())
            self.assertEqual(b["runs/steps"].dtype, np.int64)
            recorded = json.loads(b["provenance"].attrs["input_files"])
        profile = os.path.realpath(self.path("configs/profiles/dymol-rough-road.csv"))
        self.assertEqual([f["path"] for f in recorded], [profile])
        # a resume from a third folder finds the complete file of the same identity
        r = self.sweep(["run", os.path.realpath(self.path("configs/small.json")), "-o", self.path("a.h5"), "--resume"],
                       cwd="/")
        self.assertEqual(r.returncode, 0)

    def test_a_missing_file_names_the_study_the_pointer_and_both_paths(self):
        self.study["base"]["profile"]["measured"]["file"] = "profiles/no-such-road.csv"
        with open(self.path("configs/missing.json"), "w") as f:
            json.dump(self.study, f)
        r = self.sweep(["run", "../configs/missing.json", "-o", "m.h5"], cwd=self.path("elsewhere"), check=2)
        resolved = os.path.join(os.path.realpath(self.path("configs")), "profiles", "no-such-road.csv")
        self.assertEqual(r.stderr, "sweep: ../configs/missing.json: /base/profile/measured/file: no file \"profiles/no-such-road.csv\" "
                                   f"(relative names are taken from the study file's folder: looked for \"{resolved}\")\n")
        self.assertFalse(os.path.exists(self.path("elsewhere/m.h5")))


if __name__ == "__main__":
    unittest.main()
