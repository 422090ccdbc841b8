#!/usr/bin/python3
"""sweep status of a study sent by `sweep submit`, without Slurm: a --dry-run submission whose
shards are run here by `sweep run --shard K/N` (some finished, one interrupted, one failed, some
never started), then the resubmit line pasted into bash with a fake sbatch; squeue answering for a
submitted array; a merged file; and `sweep merge` naming the array tasks to resubmit."""
import glob
import json
import os
import shutil
import signal
import subprocess
import time
import unittest

from support import TESTBIN, TempDirTest, run
from test_engine_cli import GRID

SHARDS = 6


def tool(folder, name, text):
    path = os.path.join(folder, name)
    with open(path, "w") as f:
        f.write("#!/bin/bash\n" + text + "\n")
    os.chmod(path, 0o755)


class Status(TempDirTest):
    def setUp(self):
        super().setUp()
        self.study = self.write_study("grid.json", GRID)
        self.out = os.path.join(self.dir, "it's out.h5")  # a quote: the printed lines must quote it
        self.scripts = self.out + ".slurm"
        run(["submit", self.study, "--slurm", "--tasks", str(SHARDS), "--dry-run", "-o", self.out], check=0)

    def part(self, k):
        return os.path.join(self.scripts, f"part-{k}-of-{SHARDS}.h5")

    def run_shard(self, k, into=None):
        run(["run", self.study, "-o", into or self.part(k), "--shard", f"{k}/{SHARDS}", "-q"], check=0)

    def interrupt_shard(self, k):
        """Shard k started and stopped: its journal holds some runs, there is no part."""
        slow = self.write_study("slow.json", dict(GRID, base=dict(GRID["base"], sleep_s=0.2)))
        shutil.copy(slow, self.study)  # the same file name the scripts use; the journal is of the slow study
        process = subprocess.Popen([TESTBIN, "run", self.study, "-o", self.part(k), "--shard", f"{k}/{SHARDS}", "-q", "-j", "1"],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        deadline = time.monotonic() + 60
        while not glob.glob(self.part(k) + ".partial/batch-*.h5") and time.monotonic() < deadline:
            time.sleep(0.05)
        process.send_signal(signal.SIGINT)
        process.communicate(timeout=60)
        self.assertEqual(process.returncode, 3)
        self.write_study("grid.json", GRID)
        self.assertTrue(os.path.isdir(self.part(k) + ".partial"))
        self.assertFalse(os.path.exists(self.part(k)))
        info = run(["info", self.part(k)], check=0).stdout  # its journal, in the singular where there is one
        self.assertRegex(info, r"\nruns       \d+ of 12 done \(0 failed\) in (1 batch|([2-9]|\d\d+) batches), 1 session; continue with")
        d = json.loads(run(["info", self.part(k), "--format", "json"], check=0).stdout)
        self.assertEqual((d["complete"], d["file"], d["rows"], d["run_count"], d["sessions"], d["runs"]["failed"]),
                         (False, self.part(k) + ".partial", 12, 72, 1, 0))
        self.assertEqual(d["runs"]["done"], int(info.split("runs       ")[1].split()[0]))

    def test_a_partial_array_and_its_resubmit_line(self):
        for k in (0, 1, 4):
            self.run_shard(k)
        self.run_shard(3, into=self.part(2))  # a part that is another shard's
        self.interrupt_shard(3)
        with open(os.path.join(self.scripts, "task-5.log"), "w") as f:
            f.write("slurmstepd: error: *** JOB CANCELLED ***\n")
        r = run(["status", self.out], check=0)
        quoted = "'" + self.scripts.replace("'", "'\\''") + "'"
        self.assertEqual(r.stdout,
                         f"submission 72 runs in 6 shards on 6 array tasks (scripts in {self.scripts})\n"
                         "done       3 of 6 shards: 0-1, 4 (36 ok, 0 flagged, 0 failed runs)\n"
                         "running    1 shard: 3\n"
                         "  shard 3: a journal, no part yet\n"
                         "failed     2 shards: 2, 5\n"
                         "  shard 2: part-2-of-6.h5 holds shard 3/6, not 2/6\n"
                         "  shard 5: no part, no journal: see task-5.log\n"
                         "squeue     no array job id (a dry run): squeue not asked\n"
                         f"resubmit   cd {quoted} && sbatch --array=2,5 array.sbatch\n"
                         f"then merge cd {quoted} && sbatch --dependency=afterok:ARRAY_JOB_ID merge.sbatch "
                         "(ARRAY_JOB_ID: the id sbatch printed)\n")
        # the scripts folder says the same; JSON has it as numbers and lists
        d = json.loads(run(["status", self.scripts, "--format", "json"], check=0).stdout)
        self.assertEqual((d["merged"], d["shards"], d["tasks"], d["run_count"]), (False, 6, 6, 72))
        self.assertEqual((d["done"], d["missing"], d["resubmit_tasks"]), ([0, 1, 4], [], [2, 5]))
        self.assertEqual([e["shard"] for e in d["running"]], [3])
        self.assertEqual([e["shard"] for e in d["failed"]], [2, 5])
        self.assertEqual(d["runs_done"], {"ok": 36, "flagged": 0, "failed": 0})
        # pasted into bash, the line runs sbatch in the scripts folder on exactly those tasks
        tools = self.path("tools")
        os.mkdir(tools)
        tool(tools, "sbatch", f'echo "$PWD" "$@" > {self.path("sbatch.args")}')
        subprocess.run(["bash", "-c", r.stdout.splitlines()[-2][len("resubmit   "):]], check=True,
                       env=dict(os.environ, PATH=tools + ":" + os.environ["PATH"]), cwd=self.path("tools"))
        with open(self.path("sbatch.args")) as f:
            self.assertEqual(f.read(), f"{self.scripts} --array=2,5 array.sbatch\n")

    def test_never_started_shards_are_missing(self):
        self.run_shard(1)
        d = json.loads(run(["status", self.out, "--format", "json"], check=0).stdout)
        self.assertEqual((d["done"], d["missing"], d["resubmit_tasks"]), ([1], [0, 2, 3, 4, 5], [0, 2, 3, 4, 5]))
        self.assertIn("\nmissing    5 shards: 0, 2-5\n", run(["status", self.out], check=0).stdout)
        self.assertIn(" && sbatch --array=0,2-5 array.sbatch\n", run(["status", self.out], check=0).stdout)

    def test_all_done_then_merged(self):
        for k in range(SHARDS):
            self.run_shard(k)
        text = run(["status", self.out], check=0).stdout
        self.assertIn("done       6 of 6 shards: 0-5 (72 ok, 0 flagged, 0 failed runs)\n", text)
        self.assertNotIn("resubmit", text)
        self.assertIn("\nmerge      cd ", text)
        run(["merge", self.out, "@" + self.scripts + "/parts.list", "-q"], check=0)
        self.assertEqual(run(["status", self.out], check=0).stdout, f"{self.out}: merged, 72 runs (72 ok, 0 flagged, 0 failed, 0 not run)\n")
        d = json.loads(run(["status", self.out, "--format", "json"], check=0).stdout)
        self.assertEqual((d["merged"], d["rows"], d["runs"]["ok"]), (True, 72, 72))

    def test_not_a_submission(self):
        r = run(["status", self.path("other.h5")], check=2)
        self.assertEqual(r.stderr, f"sweep: {self.path('other.h5')}: neither a results file nor a study sent by sweep submit "
                                   f"(no {self.path('other.h5')}.slurm/submit.json): pass the results file that -o named, "
                                   "or its scripts folder\n")

    def test_merge_names_the_tasks_to_resubmit(self):
        for k in (0, 1, 2, 4):
            self.run_shard(k)
        quoted = "'" + self.scripts.replace("'", "'\\''") + "'"
        r = run(["merge", self.out, "@" + self.scripts + "/parts.list"], check=2)
        self.assertEqual(r.stderr, f"sweep: {self.part(3)}: no such part (2 of the 6 parts named are not there: part-3-of-6.h5, "
                                   f"part-5-of-6.h5); resubmit array tasks 3,5 with: cd {quoted} && sbatch --array=3,5 array.sbatch "
                                   "(sweep status lists every shard), then merge again\n")
        r = run(["merge", self.out, self.scripts], check=2)  # the folder: the parts there, shards 3 and 5 in none
        self.assertEqual(r.stderr, "sweep: no part holds shards 3,5 of 6 (24 of 72 runs): run them with sweep run STUDY --shard K/6; "
                                   f"resubmit array tasks 3,5 with: cd {quoted} && sbatch --array=3,5 array.sbatch "
                                   "(sweep status lists every shard), then merge again\n")
        self.assertFalse(os.path.exists(self.out))


class StatusWithSqueue(TempDirTest):
    def test_squeue_tells_running_from_stopped(self):
        tools = self.path("tools")
        os.mkdir(tools)
        tool(tools, "scontrol", "echo 'MaxArraySize            = 4'")
        tool(tools, "sbatch", "echo 4242")
        # task 1 running, task 2 pending; none other queued
        tool(tools, "squeue", f'echo "$@" > {self.path("squeue.args")}; echo "1 RUNNING"; echo "2 PENDING"')
        env = dict(os.environ, PATH=tools + ":" + os.environ["PATH"])
        study = self.write_study("grid.json", GRID)
        out = self.path("out.h5")
        # 6 shards on MaxArraySize 4: task T runs shards T and T + 4
        r = subprocess.run([TESTBIN, "submit", study, "--slurm", "--tasks", "6", "-o", out], env=env, capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out + ".slurm/submit.json") as f:
            self.assertEqual(json.load(f), {"format": "sweep-submit", "run_count": 72, "shards": 6, "tasks": 4,
                                            "array_job": "4242", "merge_job": "4242"})
        run(["run", study, "-o", out + ".slurm/part-0-of-6.h5", "--shard", "0/6", "-q"], check=0)
        os.mkdir(out + ".slurm/part-4-of-6.h5.partial")  # shard 4 (task 0) left a journal: task 0 is not queued
        r = subprocess.run([TESTBIN, "status", out, "--format", "json"], env=env, capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(self.path("squeue.args")) as f:
            self.assertEqual(f.read(), "--noheader --array --jobs=4242 --format=%K %T\n")
        d = json.loads(r.stdout)
        self.assertEqual(d["squeue"], "asked")
        self.assertEqual(d["done"], [0])
        self.assertEqual([(e["shard"], e["detail"]) for e in d["running"]],
                         [(1, "squeue: RUNNING"), (2, "squeue: PENDING"), (5, "squeue: RUNNING")])
        self.assertEqual([(e["shard"], e["detail"]) for e in d["stopped"]], [(4, "a journal, no part, and squeue lists no task 0")])
        self.assertEqual((d["missing"], d["resubmit_tasks"]), ([3], [0, 3]))
        self.assertTrue(d["resubmit"].endswith(" && sbatch --array=0,3 array.sbatch"))


if __name__ == "__main__":
    unittest.main()
