#!/usr/bin/python3
"""`info`, `export` and `plan` speak one JSON (--format json: the same identity keys, numbers as
numbers, checked against the file by h5py); `info` prints durations for people and singulars;
`models` tells required parameters from optional ones, in text and JSON."""
import csv
import io
import json
import re
import unittest

import h5py

from support import SWEEP, TempDirTest, has_model, run
from test_engine_cli import GRID

FAILING = dict(GRID, base=dict(GRID["base"], fail_above_stiffness=650))


class InfoJson(TempDirTest):
    def setUp(self):
        super().setUp()
        self.study = self.write_study("grid.json", FAILING)
        self.out = self.path("grid.h5")
        run(["run", self.study, "-o", self.out, "-q", "-j", "1"], check=1)

    def test_info_json_is_the_file(self):
        d = json.loads(run(["info", self.out, "--format", "json", "--failures"], check=0).stdout)
        with h5py.File(self.out, "r") as f:
            status = list(f["runs/status"][()])
            wall = dict(zip((int(i) for i in f["runs/run_id"][()]), (float(w) for w in f["runs/wall_s"][()])))
            prov = f["provenance"].attrs
            self.assertEqual(d["study_sha256"], f["study"].attrs["sha256"])
            self.assertEqual(d["provenance"]["wall_s"], float(prov["wall_s"]))
            self.assertEqual(d["provenance"]["threads"], 1)
            self.assertEqual(d["provenance"]["shard"], "0/1")
            types = {name: ("string" if ds.dtype.kind == "O" else "integer" if ds.dtype.kind in "iu" else
                            "boolean" if ds.dtype.kind == "b" else "number") for name, ds in f["runs"].items()}
            roles = {name: ds.attrs["role"] for name, ds in f["runs"].items()}
        self.assertEqual((d["file"], d["complete"], d["study"], d["model"], d["model_version"]),
                         (self.out, True, "osc-grid", "oscillator", "1.0-test"))
        self.assertEqual((d["run_count"], d["rows"]), (72, 72))
        self.assertEqual(d["runs"], {"ok": status.count(0), "failed": status.count(1), "flagged": status.count(3), "not_run": 0})
        self.assertEqual(d["runs"]["failed"], 18)
        self.assertIsNone(d["merged_parts"])
        self.assertIsNone(d["reuse"])
        self.assertIsInstance(d["build"]["git_dirty"], bool)
        self.assertEqual([s["run_id"] for s in d["slowest_runs"]], sorted(wall, key=lambda k: -wall[k])[:5])
        self.assertEqual([s["wall_s"] for s in d["slowest_runs"]], sorted(wall.values(), reverse=True)[:5])
        self.assertEqual({c["name"]: c["type"] for c in d["columns"]}, types)
        self.assertEqual({c["name"]: c["hdf5_role"] for c in d["columns"]}, roles)
        by_name = {c["name"]: c for c in d["columns"]}
        self.assertEqual(by_name["run_id"]["type"], "integer")
        self.assertEqual(by_name["stiffness_n_per_m"], {"name": "stiffness_n_per_m", "unit": "N/m", "type": "number",
                                                        "role": "parameter", "hdf5_role": "parameter",
                                                        "description": "spring stiffness"})
        self.assertEqual((by_name["wall_s"]["role"], by_name["status"]["role"], by_name["peak_displacement_m"]["role"]),
                         ("engine", "engine", "output"))
        self.assertEqual([(g["status"], g["runs"], g["run_ids"][:3]) for g in d["failures"]],
                         [("failed", 9, [18, 19, 20]), ("failed", 9, [21, 22, 23])])
        self.assertEqual(d["failures"][0]["message"], "stiffness 700 N/m is above fail_above_stiffness")
        # without --failures the key is there, null
        self.assertIsNone(json.loads(run(["info", self.out, "--format", "json"], check=0).stdout)["failures"])

    def test_export_json_lists_the_csv_columns_and_counts_its_rows(self):
        csv_text = run(["export", self.out], check=0).stdout
        header = next(csv.reader(io.StringIO(csv_text)))
        d = json.loads(run(["export", self.out, "--format", "json"], check=0).stdout)
        self.assertEqual([c["name"] for c in d["columns"]], header)
        self.assertEqual(d["rows"], len(csv_text.splitlines()) - 1)
        self.assertEqual((d["study"], d["model"], d["run_count"], d["rows"]), ("osc-grid", "oscillator", 72, 72))
        self.assertEqual(set(d["columns"][0]), {"name", "unit", "type", "role", "hdf5_role", "description"})
        mass = next(c for c in d["columns"] if c["name"] == "mass_kg")
        self.assertEqual((mass["unit"], mass["type"], mass["role"], mass["description"]), ("kg", "number", "parameter", "mass"))
        where = json.loads(run(["export", self.out, "--format", "json", "--columns", "run_id,mass_kg",
                                "--where", "mass_kg > 0.6 and status == ok"], check=0).stdout)
        self.assertEqual([c["name"] for c in where["columns"]], ["run_id", "mass_kg"])
        self.assertEqual(where["rows"], 36)  # 2 of 3 masses, 6 of 8 stiffnesses ok, 3 damping ratios
        self.assertEqual(where["rows"], len(run(["export", self.out, "--where", "mass_kg > 0.6 and status == ok"],
                                               check=0).stdout.splitlines()) - 1)
        # to a file with -o, as the CSV goes
        run(["export", self.out, "--format", "json", "-o", self.path("meta.json")], check=0)
        with open(self.path("meta.json")) as f:
            self.assertEqual(json.load(f), d)
        r = run(["export", self.out, "--format", "json", "--columns", "run_id,nope"], check=2)
        self.assertIn("nope", r.stderr)

    def test_the_three_share_their_identity_keys(self):
        plan = json.loads(run(["plan", self.study, "--format", "json"], check=0).stdout)
        info = json.loads(run(["info", self.out, "--format", "json"], check=0).stdout)
        export = json.loads(run(["export", self.out, "--format", "json"], check=0).stdout)
        for key in ("study", "model", "model_version", "run_count"):
            self.assertEqual(plan[key], info[key], key)
            self.assertEqual(export[key], info[key], key)
        self.assertEqual(export["rows"], info["rows"])


class InfoText(TempDirTest):
    def test_durations_for_people_and_singulars(self):
        study = self.write_study("s.json", {"model": "oscillator", "axes": [{"param": "sleep_s", "values": [0.2]}]})
        out = self.path("one.h5")
        run(["run", study, "-o", out, "-q", "-j", "1"], check=0)
        text = run(["info", out], check=0).stdout
        with h5py.File(out, "r") as f:
            wall = float(f["provenance"].attrs["wall_s"])
        self.assertRegex(text, r"\nprovenance \S+@\S+, \S+ \.\. \S+, \d\.\d s on 1 thread, shard 0/1\n")
        self.assertIn(f", {wall:.1f} s on 1 thread,", text)
        self.assertRegex(text, r"\nslowest    run 0 0\.2 s;\n")
        self.assertIsNone(re.search(r"\d\.\d{4,}", text), text)  # never 9 digits
        run(["merge", self.path("m.h5"), out, "-q"], check=0)
        merged = run(["info", self.path("m.h5")], check=0).stdout
        self.assertRegex(merged, r"\nparts      1 part on 1 host \(\S+\), \S+ \.\. \S+; total CPU 0\.2 s \(wall x threads\); "
                                 r"slowest part 0 \(shard 0/1\) 0\.2 s on \S+\n")
        self.assertIsNone(re.search(r"\d\.\d{4,}", merged), merged)

    def test_short_runs_in_milliseconds(self):
        study = self.write_study("s.json", {"model": "oscillator", "base": {"t_end_s": 0.01}, "axes": [{"param": "x0_m", "values": [0.01, 0.02]}]})
        out = self.path("short.h5")
        run(["run", study, "-o", out, "-q", "-j", "2"], check=0)
        text = run(["info", out], check=0).stdout
        self.assertRegex(text, r", [\d.]+ ms on 2 threads, shard 0/1\n")
        self.assertRegex(text, r"\nslowest    run \d [\d.]+ ms; run \d [\d.]+ ms;\n")


class ModelsPresence(unittest.TestCase):
    def test_required_and_optional_in_text_and_json(self):
        text = run(["models", "oscillator"], check=0).stdout
        self.assertIn("\n  fail_above_stiffness  number  [N/m]  optional (absent: never): ", text)
        self.assertIn("\n  mass_kg  number  [kg]  default 1.0  > 0: mass\n", text)
        self.assertNotIn("default required", text)
        d = json.loads(run(["models", "oscillator", "--format", "json"], check=0).stdout)
        p = {x["path"]: x for x in d["parameters"]}
        self.assertEqual((p["fail_above_stiffness"]["required"], p["fail_above_stiffness"]["when_absent"]), (False, "never"))
        self.assertEqual((p["mass_kg"]["required"], p["mass_kg"]["default"], p["mass_kg"]["when_absent"]), (False, 1.0, None))

    @unittest.skipUnless(has_model("dymol"), "built without the DYMOL model")
    def test_dymol_nested_fields(self):
        text = run(["models", "dymol"], binary=SWEEP, check=0).stdout
        self.assertIn("\n  vehicle  object  []  required: two-axle vehicle", text)
        self.assertIn("\n  crossing  object  []  optional (absent: none): ", text)
        self.assertIn("\n  bumps.start_in  number  [in]  required with bumps  > 0: ", text)
        self.assertIn("\n  bumps.spacing_in  number  [in]  optional (absent: width_in)  >= 0: ", text)
        self.assertIn("\n  solver  object  []  default {}: Newmark iteration controls\n", text)  # a declared default {}
        d = json.loads(run(["models", "dymol", "--format", "json"], binary=SWEEP, check=0).stdout)
        p = {x["path"]: x for x in d["parameters"]}
        self.assertEqual((p["vehicle"]["required"], p["vehicle"]["required_with"]), (True, None))
        self.assertEqual((p["crossing"]["required"], p["crossing"]["when_absent"]), (False, "none"))
        self.assertEqual((p["bumps.start_in"]["required"], p["bumps.start_in"]["required_with"]), (False, "bumps"))
        self.assertEqual((p["speed_mph"]["required"], p["time_limit_s"]["required"]), (True, False))


    @unittest.skipUnless(has_model("obstacle") and has_model("train"), "built without the obstacle or train model")
    def test_conditional_parts_of_a_vehicle_and_car_fields_from_a_type(self):
        def parameters(model):
            d = json.loads(run(["models", model, "--format", "json"], binary=SWEEP, check=0).stdout)
            return {x["path"]: x for x in d["parameters"]}
        p = parameters("obstacle")
        self.assertEqual((p["vehicle.trailer"]["required"], p["vehicle.trailer"]["when_absent"]), (False, "no trailer"))
        self.assertEqual((p["vehicle.trailer.tongue_weight_lb"]["required"], p["vehicle.trailer.tongue_weight_lb"]["required_with"]),
                         (False, "vehicle.trailer"))
        self.assertEqual(p["vehicle.spridlers"]["when_absent"], "a wheeled vehicle")
        self.assertEqual(p["vehicle.supports[].bogie.width_in"]["required_with"], "vehicle.supports[].bogie")
        self.assertEqual((p["vehicle.hitch_height_in"]["required"], p["obstacle.height_in"]["required"]), (True, True))
        p = parameters("train")
        self.assertEqual((p["consist[].weight_kips"]["required"], p["consist[].weight_kips"]["when_absent"]),
                         (False, "the car type's value (required of a car without a type)"))
        self.assertEqual((p["consist"]["required"], p["impact_speed_mph"]["required"]), (True, True))


if __name__ == "__main__":
    unittest.main()
