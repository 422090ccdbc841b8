#!/usr/bin/python3
"""sweep_results at scale and values as typed: load(columns, where) reads only what it is asked
for, table() gives the study's grid as an xarray.Dataset (read straight from /tables/<model> by
h5netcdf), range values are the decimals typed (0.3 is float("0.3")), booleans are booleans and
integers integers, in HDF5, CSV, plan and pandas alike."""
import csv
import io
import json
import os
import unittest

import h5py
import numpy as np
import xarray

from support import SOURCE_DIR, SWEEP, TempDirTest, has_model, run
import sweep_results

GRID = {"name": "g", "model": "oscillator", "base": {"t_end_s": 0.02, "dt_s": 0.01},
        "axes": [{"param": "stiffness_n_per_m", "values": [100, 400, 900]},
                 {"param": "x0_m", "range": {"start": 0, "stop": 1, "step": 0.1}},
                 {"param": "mass_kg", "linspace": {"start": 0.5, "stop": 1.5, "num": 3}}]}


class ValuesAsTyped(TempDirTest):
    def test_range_values_are_the_decimals_typed_everywhere(self):
        study = self.write_study("g.json", GRID)
        out = self.path("g.h5")
        run(["run", study, "-o", out, "-q"], check=0)
        decimals = [float(f"0.{k}") if k < 10 else 1.0 for k in range(11)]
        with h5py.File(out, "r") as f:
            stored = f["runs/x0_m"][()]
            self.assertEqual(sorted(set(stored.tolist())), decimals)
            self.assertEqual(sorted(set(f["runs/mass_kg"][()].tolist())), [0.5, 1.0, 1.5])
        df = sweep_results.load(out)
        self.assertEqual(len(df[df["x0_m"] == 0.3]), 9)
        self.assertEqual(len(df[df["x0_m"] == 0.7]), 9)
        text = run(["export", out, "--columns", "x0_m"], check=0).stdout.split()[1:]
        self.assertEqual(sorted(set(text), key=float), ["0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"])
        one_axis = self.write_study("m.json", dict(GRID, axes=[GRID["axes"][1]]))
        plan = run(["plan", one_axis, "--format", "csv", "--limit", "11"], check=0).stdout.split()
        self.assertEqual(plan, ["run_id,x0_m", "0,0", "1,0.1", "2,0.2", "3,0.3", "4,0.4", "5,0.5", "6,0.6", "7,0.7", "8,0.8",
                                "9,0.9", "10,1"])
        listed = json.loads(run(["plan", one_axis, "--format", "json", "--limit", "11"], check=0).stdout)
        self.assertEqual([r["values"]["x0_m"] for r in listed["runs"]], decimals)

    def test_booleans_and_integers_keep_their_types(self):
        study = self.write_study("t.json", {"model": "oscillator", "base": {"t_end_s": 0.02, "dt_s": 0.01},
                                            "axes": [{"param": "options.verbose", "values": [True, False]},
                                                     {"param": "modes", "values": [1, 3]}]})
        out = self.path("t.h5")
        run(["run", study, "-o", out, "-q"], check=0)
        with h5py.File(out, "r") as f:
            self.assertEqual(f["runs/options.verbose"].dtype, np.dtype(bool))
            self.assertEqual(f["runs/options.verbose"][()].tolist(), [True, True, False, False])
            self.assertEqual(f["runs/modes"].dtype, np.dtype("int64"))
            self.assertEqual(f["runs/modes"][()].tolist(), [1, 3, 1, 3])
        df = sweep_results.load(out)
        self.assertEqual(df["options.verbose"].dtype, np.dtype(bool))
        self.assertEqual(df["modes"].dtype, np.dtype("int64"))
        self.assertEqual(len(df[df["options.verbose"]]), 2)
        rows = list(csv.reader(io.StringIO(run(["export", out, "--columns", "options.verbose,modes",
                                                "--where", "options.verbose == true and modes > 1"], check=0).stdout)))
        self.assertEqual(rows, [["options.verbose", "modes"], ["true", "3"]])
        # the other commands read the typed columns too: info, and merge of shards (same bytes as one run)
        self.assertIn("options.verbose", run(["info", out], check=0).stdout)
        for k in (0, 1):
            run(["run", study, "-o", self.path(f"t{k}.h5"), "-q", "--shard", f"{k}/2"], check=0)
        run(["merge", self.path("m.h5"), self.path("t0.h5"), self.path("t1.h5"), "-q"], check=0)
        with h5py.File(out, "r") as one, h5py.File(self.path("m.h5"), "r") as merged:
            for name in ("options.verbose", "modes"):
                self.assertEqual(merged["runs"][name].dtype, one["runs"][name].dtype, name)
                self.assertEqual(merged["runs"][name][()].tolist(), one["runs"][name][()].tolist(), name)


class LoadAtScale(TempDirTest):
    def setUp(self):
        super().setUp()
        self.out = self.path("g.h5")
        run(["run", self.write_study("g.json", GRID), "-o", self.out, "-q"], check=0)

    def test_columns_and_where_read_only_what_is_asked(self):
        df = sweep_results.load(self.out, columns=["x0_m", "run_id"], where="stiffness_n_per_m == 400 and x0_m <= 0.2")
        self.assertEqual(list(df.columns), ["x0_m", "run_id"])
        full = sweep_results.load(self.out)
        expected = full[(full["stiffness_n_per_m"] == 400) & (full["x0_m"] <= 0.2)]
        self.assertEqual(df["run_id"].tolist(), expected["run_id"].tolist())
        self.assertEqual(len(df), 9)
        self.assertEqual(df.attrs["units"], {"x0_m": "m", "run_id": "1"})
        old, sweep_results.BLOCK_ROWS = sweep_results.BLOCK_ROWS, 7  # several blocks, the same rows
        try:
            again = sweep_results.load(self.out, columns=["x0_m", "run_id"], where="stiffness_n_per_m == 400 and x0_m <= 0.2")
        finally:
            sweep_results.BLOCK_ROWS = old
        self.assertEqual(again["run_id"].tolist(), df["run_id"].tolist())
        with self.assertRaisesRegex(KeyError, "no column 'x0_mm' \\(did you mean 'x0_m'\\?\\)"):
            sweep_results.load(self.out, columns=["x0_mm"])
        with self.assertRaisesRegex(ValueError, "where: position 1: no column 'x_0m' \\(did you mean 'x0_m'\\?\\)"):
            sweep_results.load(self.out, where="x_0m > 1")
        self.assertEqual(len(sweep_results.load(self.out, where="status == 'not run'")), 0)

    def test_table_is_an_xarray_dataset_of_the_grid(self):
        ds = sweep_results.table(self.out)
        self.assertIsInstance(ds, xarray.Dataset)
        self.assertEqual(dict(ds.sizes), {"stiffness_n_per_m": 3, "x0_m": 11, "mass_kg": 3})
        self.assertEqual(ds["peak"].dims, ("stiffness_n_per_m", "x0_m", "mass_kg"))
        self.assertEqual(ds["stiffness_n_per_m"].values.tolist(), [100.0, 400.0, 900.0])
        self.assertEqual(ds["x0_m"].values.tolist()[3], 0.3)
        self.assertEqual(ds["x0_m"].attrs["units"], "m")
        self.assertEqual(ds["peak"].attrs["units"], "m")
        df = sweep_results.load(self.out)
        for name, column in (("peak", "peak_displacement_m"), ("frequency", "natural_frequency_hz"), ("steps", "steps")):
            np.testing.assert_array_equal(ds[name].values.ravel(), df[column].to_numpy())
        one = ds["peak"].sel(stiffness_n_per_m=400.0, x0_m=0.3, mass_kg=1.0).item()
        row = df[(df.stiffness_n_per_m == 400) & (df.x0_m == 0.3) & (df.mass_kg == 1.0)]
        self.assertEqual(one, row["peak_displacement_m"].item())
        direct = xarray.open_dataset(self.out, group="tables/oscillator", engine="h5netcdf")
        self.assertEqual(sorted(direct.data_vars), sorted(ds.data_vars))

    def test_a_study_without_a_grid_says_so(self):
        study = self.write_study("c.json", {"model": "oscillator", "base": {"t_end_s": 0.02, "dt_s": 0.01},
                                            "axes": [{"param": "label", "values": ["a", "b"]}]})
        out = self.path("c.h5")
        run(["run", study, "-o", out, "-q"], check=0)
        with self.assertRaisesRegex(KeyError, "no /tables/oscillator"):
            sweep_results.table(out)


@unittest.skipUnless(has_model("dymol"), "built without the dymol model")
class ModelTables(TempDirTest):
    def test_dymol_grid_opens_with_xarray(self):
        with open(os.path.join(SOURCE_DIR, "configs/dymol-crossing-geometry-speed.json")) as f:
            base = json.load(f)["base"]
        with open(os.path.join(SOURCE_DIR, "configs/vehicles/dymol-truck-26k.json")) as f:
            base["vehicle"] = json.load(f)
        study = {"model": "dymol", "base": base, "axes": [{"param": "speed_mph", "values": [20, 40]},
                                                          {"param": "crossing.ramp_rise_in", "values": [1.0, 2.0, 3.0]}]}
        out = self.path("d.h5")
        run(["run", self.write_study("d.json", study), "-o", out, "-q"], binary=SWEEP, check=0)
        ds = sweep_results.table(out)
        self.assertEqual(ds["speed_mph"].values.tolist(), [20.0, 40.0])
        self.assertEqual(ds["maysmeter_in"].dims, ("speed_mph", "crossing.ramp_rise_in"))
        self.assertEqual(ds["maysmeter_in"].attrs["units"], "in")
        df = sweep_results.load(out)
        np.testing.assert_array_equal(ds["peak_load_1r_lb"].values.ravel(), df["peak_load_1r_lb"].to_numpy())


if __name__ == "__main__":
    unittest.main()
