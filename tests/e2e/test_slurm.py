#!/usr/bin/python3
"""A real Slurm: `sweep submit --slurm --tasks 4` on a single-node cluster started for the test;
the merged file equals a local `sweep run` of the same study."""
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
from slurm_cluster import SlurmCluster  # noqa: E402
from support import TESTBIN, run  # noqa: E402
from test_engine_cli import GRID, data_columns  # noqa: E402

import json  # noqa: E402


class Slurm(unittest.TestCase):
    def test_job_array_and_merge(self):
        with tempfile.TemporaryDirectory(prefix="sweep-slurm-study-") as work, SlurmCluster(max_array_size=50) as cluster:
            study = os.path.join(work, "grid.json")
            with open(study, "w") as f:
                json.dump(dict(GRID, base={"x0_m": 0.02, "modes": 2, "fail_above_stiffness": 650}), f)
            out = os.path.join(work, "merged.h5")
            limits = subprocess.run([TESTBIN, "submit", study, "--slurm", "--tasks", "60", "-o", out], env=cluster.env,
                                    capture_output=True, text=True)
            self.assertEqual(limits.returncode, 2, limits.stdout)
            self.assertEqual(limits.stderr, "sweep: --tasks: 60 array tasks exceed the cluster's MaxArraySize of 50 "
                                            "(pass --tasks 50 or fewer: each task then runs more of the study)\n")
            r = subprocess.run([TESTBIN, "submit", study, "--slurm", "--tasks", "4", "--cpus-per-task", "1", "-o", out],
                               env=cluster.env, capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            lines = dict(line.split(" job ", 1) for line in r.stdout.splitlines() if " job " in line)
            array_id, merge_id = lines["array"].strip(), lines["merge"].split()[0]
            self.assertEqual(set(cluster.wait_job(array_id)), {"COMPLETED"}, cluster.logs())
            self.assertEqual(cluster.wait_job(merge_id), ["COMPLETED"], cluster.logs())
            local = os.path.join(work, "local.h5")
            run(["run", study, "-o", local, "-q"], check=1)
            a, b = data_columns(local), data_columns(out)
            self.assertEqual(sorted(a), sorted(b))
            for name in a:
                self.assertEqual(a[name], b[name], name)
            for k in range(4):
                self.assertTrue(os.path.exists(f"{out}.slurm/part-{k}-of-4.h5"))

    def test_rejected_sbatch_is_an_error(self):
        with tempfile.TemporaryDirectory(prefix="sweep-slurm-study-") as work, SlurmCluster() as cluster:
            study = os.path.join(work, "grid.json")
            with open(study, "w") as f:
                json.dump(GRID, f)
            r = subprocess.run([TESTBIN, "submit", study, "--slurm", "--tasks", "2", "--partition", "nosuchpartition",
                                "-o", os.path.join(work, "x.h5")], env=cluster.env, capture_output=True, text=True)
            self.assertEqual(r.returncode, 2)
            self.assertIn("sweep: sbatch: the job array was rejected: sbatch: error: invalid partition specified: nosuchpartition",
                          r.stderr)


if __name__ == "__main__":
    unittest.main()
