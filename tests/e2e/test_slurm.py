#!/usr/bin/python3
"""A real Slurm: `sweep submit --slurm --tasks 4` on a single-node cluster started for the test,
and --tasks 20 past a MaxArraySize of 8 (each array task runs several shards in turn); the merged
files equal a local `sweep run` of the same study. Hostile bytes in the binary's path,
the study's name and output and -o run nothing and land every file where it belongs; bad
--partition and --time are refused before anything is written or queued. A command-model study
(the example simulator of configs/command/) runs on the array like a built-in model."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "cli"))
from slurm_cluster import SlurmCluster  # noqa: E402
from support import SOURCE_DIR, SWEEP, TESTBIN, run  # noqa: E402
from test_engine_cli import GRID, data_columns  # noqa: E402
from test_submit import hostile, tree  # noqa: E402

import json  # noqa: E402


class Slurm(unittest.TestCase):
    def test_job_array_and_merge(self):
        with tempfile.TemporaryDirectory(prefix="sweep-slurm-study-") as work, SlurmCluster(max_array_size=8) as cluster:
            study = os.path.join(work, "grid.json")
            with open(study, "w") as f:
                json.dump(dict(GRID, base={"x0_m": 0.02, "modes": 2, "fail_above_stiffness": 650}), f)
            out = os.path.join(work, "merged.h5")
            local = os.path.join(work, "local.h5")
            run(["run", study, "-o", local, "-q"], check=1)
            a = data_columns(local)
            # More shards than MaxArraySize allows array tasks: 20 shards on 8 tasks, task T runs
            # shards T, T+8 (and T+16) in turn; the merge reads them from parts.list.
            many = os.path.join(work, "many.h5")
            r = subprocess.run([TESTBIN, "submit", study, "--slurm", "--tasks", "20", "-o", many], env=cluster.env,
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn("72 runs in 20 shards (about 4 runs each) on 8 array tasks, the cluster's MaxArraySize", r.stdout)
            lines = dict(line.split(" job ", 1) for line in r.stdout.splitlines() if " job " in line)
            array_id, merge_id = lines["array"].strip(), lines["merge"].split()[0]
            self.assertEqual(set(cluster.wait_job(array_id)), {"COMPLETED"}, cluster.logs())
            self.assertEqual(cluster.wait_job(merge_id), ["COMPLETED"], cluster.logs())
            b = data_columns(many)
            self.assertEqual(sorted(a), sorted(b))
            for name in a:
                self.assertEqual(a[name], b[name], name)
            self.assertEqual(sorted(n for n in os.listdir(many + ".slurm") if n.endswith(".h5")),
                             sorted(f"part-{k}-of-20.h5" for k in range(20)))
            self.assertEqual(sorted(n for n in os.listdir(many + ".slurm") if n.endswith(".log")),
                             sorted(["merge.log"] + [f"task-{t}.log" for t in range(8)]))
            with open(f"{many}.slurm/merge.log") as f:
                self.assertEqual(f.read(), f"sweep: merged 20 parts into {many}: 72 runs\n")

            r = subprocess.run([TESTBIN, "submit", study, "--slurm", "--tasks", "4", "--cpus-per-task", "1", "-o", out],
                               env=cluster.env, capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            lines = dict(line.split(" job ", 1) for line in r.stdout.splitlines() if " job " in line)
            array_id, merge_id = lines["array"].strip(), lines["merge"].split()[0]
            self.assertEqual(set(cluster.wait_job(array_id)), {"COMPLETED"}, cluster.logs())
            self.assertEqual(cluster.wait_job(merge_id), ["COMPLETED"], cluster.logs())
            b = data_columns(out)
            self.assertEqual(sorted(a), sorted(b))
            for name in a:
                self.assertEqual(a[name], b[name], name)
            for k in range(4):
                self.assertTrue(os.path.exists(f"{out}.slurm/part-{k}-of-4.h5"))
                self.assertTrue(os.path.exists(f"{out}.slurm/task-{k}.log"))
            with open(f"{out}.slurm/merge.log") as f:
                self.assertEqual(f.read(), f"sweep: merged 4 parts into {out}: 72 runs\n")

            # Resubmitted after the study changed: every task's --resume refuses its old part (the run
            # identity differs), the array fails, the merge is never run and the merged file is kept.
            with open(study, "w") as f:
                json.dump(dict(GRID, base={"x0_m": 0.03, "modes": 2, "fail_above_stiffness": 650}), f)
            again = subprocess.run([TESTBIN, "submit", study, "--slurm", "--tasks", "4", "-o", out], env=cluster.env,
                                   capture_output=True, text=True)
            self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
            lines = dict(line.split(" job ", 1) for line in again.stdout.splitlines() if " job " in line)
            array_id, merge_id = lines["array"].strip(), lines["merge"].split()[0]
            self.assertEqual(set(cluster.wait_job(array_id)), {"FAILED"}, cluster.logs())
            self.assertEqual(cluster.wait_job(merge_id), ["CANCELLED"], cluster.logs())
            for k in range(4):
                with open(f"{out}.slurm/task-{k}.log") as f:
                    self.assertIn(f"sweep: {study}: the study changed since {out}.slurm/part-{k}-of-4.h5 was written "
                                  "(replace /base/x0_m); cannot resume: rerun with --force to start over\n", f.read())
            kept = data_columns(out)
            for name in a:
                self.assertEqual(a[name], kept[name], name)

    def test_command_study_array_and_merge(self):
        """The example command study (72 runs of configs/command/crossing_sim.py) on 3 array tasks:
        the merged file equals a local single-process run, bit for bit, /tables included."""
        with tempfile.TemporaryDirectory(prefix="sweep-slurm-command-") as work, SlurmCluster() as cluster:
            shutil.copy(os.path.join(SOURCE_DIR, "configs", "command-crossing-sim.json"), work)
            shutil.copytree(os.path.join(SOURCE_DIR, "configs", "command"), os.path.join(work, "command"))
            study = os.path.join(work, "command-crossing-sim.json")
            local = os.path.join(work, "local.h5")
            run(["run", study, "-o", local, "-q", "-j", "1"], binary=SWEEP, check=0)
            out = os.path.join(work, "merged.h5")
            r = subprocess.run([SWEEP, "submit", study, "--slurm", "--tasks", "3", "--cpus-per-task", "1", "-o", out],
                               env=cluster.env, capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            lines = dict(line.split(" job ", 1) for line in r.stdout.splitlines() if " job " in line)
            array_id, merge_id = lines["array"].strip(), lines["merge"].split()[0]
            self.assertEqual(set(cluster.wait_job(array_id)), {"COMPLETED"}, cluster.logs())
            self.assertEqual(cluster.wait_job(merge_id), ["COMPLETED"], cluster.logs())
            a, b = data_columns(local), data_columns(out)
            self.assertEqual(sorted(a), sorted(b))
            self.assertLessEqual({"clrmin_in", "foomax_lb", "foo_lb", "tables/command/clrmin_in"}, set(a), sorted(a))
            self.assertEqual(a["status"], bytes(72), "every run ok")
            for name in a:
                self.assertEqual(a[name], b[name], name)
            with open(f"{out}.slurm/merge.log") as f:
                self.assertEqual(f.read(), f"sweep: merged 3 parts into {out}: 72 runs\n")
            for k in range(3):
                self.assertTrue(os.path.exists(f"{out}.slurm/part-{k}-of-3.h5"))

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

    def test_hostile_names_and_paths(self):
        """Two studies' arrays and merges run to completion from a binary, a study name, a study
        "output" and an -o full of shell syntax, quotes and newlines: the merged files equal a local
        run, the logs are in the scripts folders, and no other file appears."""
        with tempfile.TemporaryDirectory(prefix="sweep-slurm-study-") as work, \
                tempfile.TemporaryDirectory(prefix="sweep-slurm-canary-") as canary, \
                tempfile.TemporaryDirectory(prefix="sweep-slurm-local-") as local_dir, SlurmCluster() as cluster:
            binary = os.path.join(work, hostile("bin"), "sweep")
            os.mkdir(os.path.dirname(binary))
            shutil.copy2(TESTBIN, binary)
            name = hostile("name") + f" $(touch {canary}/name) `touch {canary}/name-bt` %j%a%x \\ end"
            output = 'results/x"; touch PWNED; echo "' + hostile("out") + ".h5"
            base = {"x0_m": 0.02, "modes": 2, "fail_above_stiffness": 650}
            study = os.path.join(work, "grid.json")
            with open(study, "w") as f:
                json.dump(dict(GRID, name=name, output=output, base=base), f)
            dash_o = os.path.join(work, hostile("o") + "\r\n.h5")  # sbatch refuses a script holding "\r\n"
            before = tree(work)

            submitted = {}
            for tasks, args, out in ((3, [], os.path.join(work, output)), (2, ["-o", dash_o], dash_o)):
                r = subprocess.run([binary, "submit", study, "--slurm", "--tasks", str(tasks), "--partition", "debug",
                                    "--time", "0-00:10"] + args, cwd=work, env=cluster.env, capture_output=True)
                stdout = r.stdout.decode()  # not text=True: that would turn the path's "\r\n" into "\n"
                self.assertEqual(r.returncode, 0, stdout + r.stderr.decode())
                array_id, merge_id = re.search(r"\narray job ([0-9]+)\nmerge job ([0-9]+) -> ", stdout).groups()
                self.assertTrue(stdout.endswith(f"\narray job {array_id}\nmerge job {merge_id} -> {out}\n"), stdout)
                submitted[out] = (tasks, array_id, merge_id)
            job_name = ("sweep-" + "".join(c if c.isascii() and (c.isalnum() or c in "._-") else "_" for c in name))[:64]
            for out, (tasks, array_id, merge_id) in submitted.items():
                self.assertEqual(set(cluster.wait_job(array_id)), {"COMPLETED"}, cluster.logs())
                self.assertEqual(cluster.wait_job(merge_id), ["COMPLETED"], cluster.logs())
                shown = subprocess.run(["scontrol", "show", "job", merge_id], env=cluster.env, capture_output=True, text=True,
                                       errors="replace").stdout
                self.assertIn(f"JobName={job_name}\n", shown)

            local = os.path.join(local_dir, "local.h5")
            run(["run", study, "-o", local, "-q"], check=1)
            expected = dict.fromkeys(before)
            for out, (tasks, _, _) in submitted.items():
                a, b = data_columns(local), data_columns(out)
                self.assertEqual(sorted(a), sorted(b))
                for column in a:
                    self.assertEqual(a[column], b[column], column)
                with open(out + ".slurm/merge.log", newline="") as f:
                    self.assertEqual(f.read(), f"sweep: merged {tasks} parts into {out}: 72 runs\n")
                scripts = ["array.sbatch", "merge.sbatch", "parts.list", "submit.json", "merge.log"] + [f"task-{k}.log" for k in range(tasks)]
                scripts += [f"part-{k}-of-{tasks}.h5" for k in range(tasks)]
                for path in [out, out + ".slurm"] + [os.path.join(out + ".slurm", n) for n in scripts]:
                    expected[os.fsencode(os.path.relpath(path, work))] = None
            expected[b"results"] = None
            self.assertEqual(sorted(tree(work)), sorted(expected))  # no PWNED-*, no stray log
            self.assertEqual(os.listdir(canary), [])

    def test_accepted_time_forms_are_slurms(self):
        """Every --time form sweep accepts, sbatch accepts too (--test-only: nothing queued)."""
        with tempfile.TemporaryDirectory(prefix="sweep-slurm-study-") as work, SlurmCluster() as cluster:
            study = os.path.join(work, "grid.json")
            with open(study, "w") as f:
                json.dump(GRID, f)
            out = os.path.join(work, "t.h5")
            for time in ("90", "90:30", "02:00:00", "1-12", "1-12:30", "1-12:30:15", "UNLIMITED", "infinite"):
                with self.subTest(time=time):
                    r = subprocess.run([TESTBIN, "submit", study, "--slurm", "--tasks", "2", "--dry-run", "--partition", "debug",
                                        "--time", time, "-o", out], capture_output=True, text=True)
                    self.assertEqual(r.returncode, 0, r.stderr)
                    for script in ("array.sbatch", "merge.sbatch"):
                        checked = subprocess.run(["sbatch", "--test-only", script], cwd=out + ".slurm", env=cluster.env,
                                                 capture_output=True, text=True)
                        self.assertEqual(checked.returncode, 0, checked.stderr)
                        self.assertIn("to start at", checked.stderr)
            queued = subprocess.run(["squeue", "-h", "-o", "%i"], env=cluster.env, capture_output=True, text=True)
            self.assertEqual((queued.returncode, queued.stdout), (0, ""))

    def test_bad_partition_and_time_are_refused_before_sbatch(self):
        with tempfile.TemporaryDirectory(prefix="sweep-slurm-study-") as work, SlurmCluster() as cluster:
            study = os.path.join(work, "grid.json")
            with open(study, "w") as f:
                json.dump(GRID, f)
            before = tree(work)
            partition = ("sweep: --partition: expected a Slurm partition name of letters, digits, '.', '_' and '-', "
                         "or several separated by commas (e.g. debug or short,long)\n")
            time = ("sweep: --time: expected a Slurm time limit: minutes, minutes:seconds, hours:minutes:seconds, days-hours, "
                    "days-hours:minutes, days-hours:minutes:seconds, UNLIMITED or INFINITE (e.g. 90, 02:00:00, 1-12)\n")
            for args, message in ((["--partition", "debug\n#SBATCH --output=/tmp/PWNED"], partition),
                                  (["--partition", "debug; touch PWNED"], partition),
                                  (["--time", "10 --output=PWNED"], time),
                                  (["--time", "$(touch PWNED)"], time)):
                with self.subTest(args=args):
                    r = subprocess.run([TESTBIN, "submit", study, "--slurm", "--tasks", "2", "-o", os.path.join(work, "x.h5")] + args,
                                       cwd=work, env=cluster.env, capture_output=True, text=True)
                    self.assertEqual((r.returncode, r.stderr), (2, message))
            queued = subprocess.run(["squeue", "-h", "-o", "%i"], env=cluster.env, capture_output=True, text=True)
            self.assertEqual((queued.returncode, queued.stdout), (0, ""))
            self.assertEqual(tree(work), before)


if __name__ == "__main__":
    unittest.main()
