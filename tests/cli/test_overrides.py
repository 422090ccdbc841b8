"""--set PATH=VALUE and --axis PARAM=... for run, plan, validate and submit."""
import json
import os
import unittest

import h5py

from support import TempDirTest, run

GRID = {
    "name": "osc-grid",
    "model": "oscillator",
    "base": {"x0_m": 0.02, "modes": 2},
    "axes": [
        {"param": "mass_kg", "values": [0.5, 1.0, 2.0]},
        {"param": "stiffness_n_per_m", "range": {"start": 100, "stop": 800, "step": 100}},
    ],
}


def run_count(stdout):
    return json.loads(stdout)["run_count"]


class OverrideTest(TempDirTest):
    def setUp(self):
        super().setUp()
        self.study = self.write_study("grid.json", GRID)

    def plan(self, *args, check=0):
        return run(["plan", self.study, "--format", "json", *args], check=check)

    def test_set_is_recorded_in_the_study_and_the_command_line(self):
        out = self.path("set.h5")
        run(["run", self.study, "-o", out, "-q", "--set", "x0_m=0.05", "--set", "modes=1"], check=0)
        with h5py.File(out, "r") as f:
            study = json.loads(f["study/json"][()])
            command = f["provenance"].attrs["command_line"]
        self.assertEqual(study["base"], {"x0_m": 0.05, "modes": 1})
        self.assertIn("--set x0_m=0.05 --set modes=1", command if isinstance(command, str) else command.decode())
        run(["run", self.write_study("edited.json", dict(GRID, base={"x0_m": 0.05, "modes": 1})), "-o", self.path("edited.h5"), "-q"],
            check=0)
        with h5py.File(out, "r") as a, h5py.File(self.path("edited.h5"), "r") as b:
            for name, d in a["runs"].items():
                if name != "wall_s":
                    self.assertEqual(d[()].tobytes(), b["runs/" + name][()].tobytes(), name)

    def test_axis_replaces_values_or_a_range_and_adds_axes(self):
        self.assertEqual(run_count(self.plan().stdout), 24)
        self.assertEqual(run_count(self.plan("--axis", "mass_kg=1,2").stdout), 16)
        self.assertEqual(run_count(self.plan("--axis", "stiffness_n_per_m=100:300:100").stdout), 9)
        added = json.loads(self.plan("--axis", "x0_m=0.01,0.02", "--limit", "2").stdout)
        self.assertEqual(added["run_count"], 48)
        self.assertEqual(added["runs"][1]["values"], {"mass_kg": 0.5, "stiffness_n_per_m": 100, "x0_m": 0.02})
        r = run(["validate", self.study, "--axis", "mass_kg=[1, 2, 3, 4]"], check=0)
        self.assertEqual(r.stdout, f"{self.study}: ok (32 runs of model oscillator)\n")

    def test_malformed_arguments_are_named(self):
        cases = [
            (["--set", "x0_m"], 'sweep: --set #1: expected PATH=VALUE, got "x0_m"\n'),
            (["--set", "x0_m=0.1", "--set", "mass_kg=3"],
             "sweep: --set #2: mass_kg is swept by /axes/0 (use --axis mass_kg=... to change its values)\n"),
            (["--set", "modes=[1"],
             'sweep: --set #1: "[1" is not valid JSON (a bare word is taken as a string; quote JSON text properly)\n'),
            (["--axis", "mass_kg="], "sweep: --axis #1: no values (expected PARAM=V1,V2,... or PARAM=START:STOP:STEP)\n"),
            (["--axis", "mass_kg=1:2"], 'sweep: --axis #1: "1:2" is not a range (expected START:STOP:STEP with three numbers)\n'),
        ]
        for args, message in cases:
            with self.subTest(args=args):
                r = self.plan(*args, check=2)
                self.assertEqual(r.stderr, message)

    def test_bad_values_point_at_the_argument(self):
        r = run(["validate", self.study, "--set", "modes=many"], check=2)
        self.assertEqual(r.stderr, 'sweep: --set #1: expected an integer for "modes", got a string\n')
        r = run(["validate", self.study, "--axis", "mass_kg=1,-2"], check=2)
        self.assertEqual(r.stderr, 'sweep: --axis #1: /values/1: value -2 out of range for "mass_kg" (expected a number > 0 kg)\n')

    def test_submit_passes_the_overrides_and_reuse_to_every_task(self):
        old = self.path("old.h5")
        run(["run", self.study, "-o", old, "-q"], check=0)
        out = self.path("cluster.h5")
        run(["submit", self.study, "--slurm", "--tasks", "2", "--dry-run", "-o", out, "--set", "x0_m=0.05", "--axis", "mass_kg=1,2",
             "--reuse", old], check=0)
        with open(out + ".slurm/array.sbatch") as f:
            script = f.read()
        self.assertIn(f"more=('--set' 'x0_m=0.05' '--axis' 'mass_kg=1,2' '--reuse' '{old}')\n", script)
        self.assertIn('--resume --quiet "${more[@]}"\n', script)


if __name__ == "__main__":
    unittest.main()
