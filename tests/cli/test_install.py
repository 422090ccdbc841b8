#!/usr/bin/python3
"""cmake --install puts a working sweep under a prefix: the binary, plot.py and the Python module
found beside it (not in the source tree), the example studies; a study and a plot run from there."""
import json
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import h5py

from support import SOURCE_DIR, SWEEP, has_model

BUILD_DIR = os.path.dirname(os.path.abspath(SWEEP))


@unittest.skipUnless(has_model("dymol"), "this build has no dymol")
class Install(unittest.TestCase):
    def test_installed_tree_runs_a_study_and_a_plot(self):
        with tempfile.TemporaryDirectory(prefix="sweep-install-") as tmp:
            prefix = os.path.join(tmp, "prefix")
            r = subprocess.run(["cmake", "--install", BUILD_DIR, "--prefix", prefix], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            sweep = os.path.join(prefix, "bin", "sweep")
            python_dir = os.path.join(prefix, "share", "sweep", "python")
            for name in ("plot.py", "plot_xy.py", "plot_sensitivity.py", "sweep_results.py"):
                self.assertTrue(os.path.isfile(os.path.join(python_dir, name)), name)

            version = subprocess.run([sweep, "--version"], capture_output=True, text=True, check=True).stdout
            self.assertIn(f"Python scripts and module (plot.py, sweep_results.py): {python_dir}\n", version + "\n")
            self.assertNotIn(SOURCE_DIR, version)

            work = os.path.join(tmp, "work")  # outside the source tree: nothing is taken from it
            os.makedirs(work)
            configs = os.path.join(prefix, "share", "sweep", "configs")
            with open(os.path.join(configs, "dymol-crossing-geometry-speed.json")) as f:
                study = json.load(f)
            study["base"]["vehicle"] = {"$ref": "vehicles/dymol-truck-26k.json"}
            study["axes"] = [{"param": "speed_mph", "values": [20, 40]}]
            study["output"] = "out.h5"
            shutil.copytree(os.path.join(configs, "vehicles"), os.path.join(work, "vehicles"))
            with open(os.path.join(work, "study.json"), "w") as f:
                json.dump(study, f)
            subprocess.run([sweep, "run", "study.json", "-q"], cwd=work, check=True, timeout=300)
            with h5py.File(os.path.join(work, "out.h5")) as f:
                self.assertEqual(list(f["runs/status"][()]), [0, 0])
            plot = subprocess.run([sweep, "plot", "out.h5", "--x", "speed_mph", "--y", "maysmeter_in", "-o", "plots"],
                                  cwd=work, capture_output=True, text=True, timeout=300)
            self.assertEqual(plot.returncode, 0, plot.stderr)
            self.assertTrue(os.path.getsize(os.path.join(work, plot.stdout.split()[0])) > 10_000)

            module = subprocess.run(["/usr/bin/python3", "-c", "import sweep_results, sys; print(sweep_results.__version__);"
                                     " print(sweep_results.__file__); print(len(sweep_results.load('out.h5')))"],
                                    cwd=work, env={**os.environ, "PYTHONPATH": python_dir}, capture_output=True, text=True)
            self.assertEqual(module.returncode, 0, module.stderr)
            got_version, got_file, rows = module.stdout.split()
            self.assertEqual(got_version, re.match(r"sweep (\S+) ", version).group(1))
            self.assertEqual(os.path.dirname(got_file), python_dir)
            self.assertEqual(rows, "2")


if __name__ == "__main__":
    unittest.main()
