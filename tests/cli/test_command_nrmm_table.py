#!/usr/bin/python3
"""An NRMM table from any obstacle-crossing program: the example simulator (configs/command/), run
through the command model over the OBS78B grid, gives the legacy table text, /tables and interp."""
import os
import shutil
import tempfile
import unittest

import h5py

from support import SOURCE_DIR, SWEEP, has_model, run


@unittest.skipUnless(has_model("command") and has_model("obstacle"), "this build has not the command and obstacle models")
class CommandTable(unittest.TestCase):
    def test_example_simulator_grid_is_an_nrmm_table(self):
        with tempfile.TemporaryDirectory(prefix="sweep-command-table-") as work:
            configs = os.path.join(work, "configs")
            os.makedirs(configs)
            shutil.copy(os.path.join(SOURCE_DIR, "configs", "command-crossing-sim.json"), configs)
            shutil.copytree(os.path.join(SOURCE_DIR, "configs", "command"), os.path.join(configs, "command"))
            out = os.path.join(work, "sim.h5")
            run(["run", os.path.join(configs, "command-crossing-sim.json"), "-o", out, "-q", "-j", "2"], binary=SWEEP, check=0)
            table = os.path.join(work, "sim.txt")
            r = run(["nrmm-table", out, "-o", table], binary=SWEEP)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(table) as f:
                lines = f.read().splitlines()
            self.assertEqual([l.strip() for l in lines[:6]], ["NOHGT", "3", "NANG", "8", "NWDTH", "3"])
            header = next(i for i, l in enumerate(lines) if l.split()[:1] == ["CLRMIN"])
            self.assertEqual(lines[header].split(), ["CLRMIN", "FOOMAX", "FOO", "HOVALS", "AVALS", "WVALS"])
            self.assertEqual(lines[header + 1].split(), ["INCHES", "POUNDS", "POUNDS", "INCHES", "RADIANS", "INCHES"])
            rows = [l.split() for l in lines[header + 2:] if l.strip()]
            self.assertEqual(len(rows), 72)
            with h5py.File(out, "r") as f:
                clrmin = f["runs/clrmin_in"][()]
                heights = f["runs/obstacle.height_in"][()]
                self.assertIn("tables/command", f)
                self.assertEqual(f["tables/command/clrmin_in"].shape, (3, 8, 3))
            # the first row of the text is the first obstacle of the grid, to the table's two decimals
            self.assertAlmostEqual(float(rows[0][0]), float(clrmin[0]), delta=0.005)
            self.assertAlmostEqual(float(rows[0][3]), float(heights[0]), delta=0.005)
            r = run(["interp", table, "--height", "10", "--angle", "160", "--width", "20"], binary=SWEEP)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("CLRMIN", r.stdout)

    def test_a_study_without_the_outputs_is_refused_with_what_it_needs(self):
        if not has_model("ishigami"):
            self.skipTest("no ishigami model")
        with tempfile.TemporaryDirectory(prefix="sweep-command-table-") as work:
            study = os.path.join(work, "s.json")
            with open(study, "w") as f:
                f.write('{"model": "ishigami", "axes": [{"param": "x1", "values": [0, 1]}]}')
            out = os.path.join(work, "i.h5")
            run(["run", study, "-o", out, "-q"], binary=SWEEP, check=0)
            r = run(["nrmm-table", out], binary=SWEEP)
            self.assertEqual(r.returncode, 2)
            self.assertEqual(r.stderr, f"sweep: {out}: /runs/clrmin_in: results of model 'ishigami' have no output clrmin_in: "
                             "nrmm-table needs runs that output clrmin_in [in], foomax_lb [lb] and foo_lb [lb] over "
                             "obstacle.height_in, obstacle.approach_angle_deg and obstacle.width_in (the obstacle model's, "
                             "or a command study that declares them)\n")

if __name__ == "__main__":
    unittest.main()
