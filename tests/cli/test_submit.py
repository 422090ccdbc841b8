#!/usr/bin/python3
"""sweep submit --dry-run, without Slurm: the scripts are valid bash whose directives are fixed text
and checked values; hostile bytes in the binary's path, the study's name and output and -o reach
`sweep run` / `sweep merge` byte for byte (a fake sweep records its argv) and run nothing else;
bad --partition, --time, --cpus-per-task and pattern bytes in the scripts folder are refused."""
import json
import os
import shutil
import subprocess
import unittest

from support import TESTBIN, TempDirTest
from test_engine_cli import GRID

FAKE_SWEEP = """#!/usr/bin/python3
import json, os, sys
with open(os.environ["FAKE_SWEEP_LOG"], "a") as f:
    f.write(json.dumps({"argv": [os.fsencode(a).hex() for a in sys.argv], "cwd": os.getcwd()}) + "\\n")
sys.exit(int(os.environ.get("FAKE_SWEEP_EXIT", "0")))
"""


def hostile(tag):
    """Text that runs `touch PWNED-...` (in the working directory) if any shell parses it, and
    starts an #SBATCH line if written raw; no '/', '%' or '\\'."""
    return (f"{tag} 'q' \"d\" $(touch PWNED-{tag}-1) `touch PWNED-{tag}-2`; touch PWNED-{tag}-3 '; touch PWNED-{tag}-4; ' "
            f"\"; touch PWNED-{tag}-5; \" !! ${{HOME}} *\n touch PWNED-{tag}-6\n#SBATCH --output=PWNED-{tag}.log\nend")


def tree(top):
    """Every path under top (bytes, relative)."""
    top = os.fsencode(top)
    found = set()
    for root, dirs, files in os.walk(top):
        for name in dirs + files:
            found.add(os.path.relpath(os.path.join(root, name), top))
    return found


def submit(binary, args, cwd):
    return subprocess.run([binary, "submit"] + args, cwd=cwd, capture_output=True, timeout=120)


class DryRun(TempDirTest):
    def setUp(self):
        super().setUp()
        self.canary = self.path("canary")
        os.mkdir(self.canary)

    def hostile_binary(self):
        """A copy of the test binary under a hostile folder name: /proc/self/exe names it."""
        folder = os.path.join(self.dir, hostile("bin"))
        os.mkdir(folder)
        binary = os.path.join(folder, "sweep")
        shutil.copy2(TESTBIN, binary)
        return binary

    def fake_sweep(self, binary):
        """Replaces the binary by a script that records its argv and working directory."""
        os.remove(binary)
        with open(binary, "w") as f:
            f.write(FAKE_SWEEP)
        os.chmod(binary, 0o755)

    def run_script(self, script, extra_env, exit_code=0):
        log = self.path("argv.log")
        if os.path.exists(log):
            os.remove(log)
        env = dict(os.environ, FAKE_SWEEP_LOG=log, FAKE_SWEEP_EXIT=str(exit_code), **extra_env)
        r = subprocess.run(["bash", script], cwd=self.canary, env=env, capture_output=True, timeout=60)
        calls = []
        if os.path.exists(log):
            with open(log) as f:
                calls = [json.loads(line) for line in f]
        return r, calls

    def test_hostile_bytes_reach_sweep_unchanged_and_run_nothing(self):
        binary = self.hostile_binary()
        name = hostile("name") + " %j%a%x \\ end"
        study = self.write_study("grid.json", dict(GRID, name=name))
        out = os.path.join(self.dir, hostile("out") + "\r\n\udcff.h5")  # sbatch refuses "\r\n"; 0xff is not UTF-8
        before = tree(self.dir)
        r = submit(binary, [study, "--slurm", "--tasks", "3", "--dry-run", "-o", out, "--partition", "short,long",
                            "--time", "1-00:30", "--cpus-per-task", "2"], cwd=self.dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        scripts = os.fsencode(out) + b".slurm"
        self.assertEqual(tree(self.dir) - before, {os.path.relpath(p, os.fsencode(self.dir)) for p in
                                                   (scripts, scripts + b"/array.sbatch", scripts + b"/merge.sbatch",
                                                    scripts + b"/parts.list", scripts + b"/submit.json")})
        with open(scripts + b"/array.sbatch", "rb") as f:
            array = f.read()
        with open(scripts + b"/merge.sbatch", "rb") as f:
            merge = f.read()
        for text in (array, merge):
            self.assertEqual(subprocess.run(["bash", "-n"], input=text, capture_output=True).returncode, 0)
            self.assertNotIn(b"\r\n", text)
        # Everything before the first command is fixed text and checked values.
        job_name = ("sweep-" + "".join(c if c.isascii() and (c.isalnum() or c in "._-") else "_" for c in name))[:64].encode()
        self.assertEqual(array.split(b"\nset -u\n")[0],
                         b"#!/bin/bash\n#SBATCH --job-name=" + job_name + b"\n#SBATCH --partition=short,long\n#SBATCH --time=1-00:30\n"
                         b"#SBATCH --array=0-2\n#SBATCH --cpus-per-task=2\n#SBATCH --output=task-%a.log\n"
                         b"# Written by sweep submit. Task K runs shard K/3 of the study (run_id % 3 == K) into\n"
                         b"# part-K-of-3.h5 and logs to task-K.log, both in this script's folder: the job's working directory\n"
                         b"# when submitted from there. Resubmit failed tasks from this folder with\n"
                         b"# sbatch --array=K,... array.sbatch")
        self.assertEqual(merge.split(b"\nset -eu\n")[0],
                         b"#!/bin/bash\n#SBATCH --job-name=" + job_name + b"\n#SBATCH --partition=short,long\n#SBATCH --time=1-00:30\n"
                         b"#SBATCH --cpus-per-task=1\n#SBATCH --output=merge.log\n"
                         b"# Written by sweep submit. Merges the array's parts (named in parts.list) into the results file\n"
                         b"# and logs to merge.log in this script's folder: the job's working directory when submitted from\n"
                         b"# there. Resubmit from this folder with sbatch merge.sbatch")

        self.fake_sweep(binary)
        before = tree(self.dir)
        b = os.fsencode
        for code, script_exit in ((0, 0), (1, 0), (3, 3)):  # 1: some runs failed, still a success
            r, calls = self.run_script(scripts + b"/array.sbatch", {"SLURM_ARRAY_TASK_ID": "1", "SLURM_CPUS_PER_TASK": "2"}, code)
            self.assertEqual(r.returncode, script_exit, r.stderr)
            self.assertEqual(r.stderr, b"")
            self.assertEqual(calls, [{"argv": [x.hex() for x in (b(binary), b"run", b(study), b"-o", scripts + b"/part-1-of-3.h5",
                                                                  b"--shard", b"1/3", b"-j", b"2", b"--resume", b"--quiet")],
                                      "cwd": self.canary}])
        r, calls = self.run_script(scripts + b"/merge.sbatch", {})
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(calls, [{"argv": [x.hex() for x in [b(binary), b"merge", b(out), b"@" + scripts + b"/parts.list", b"--force"]],
                                  "cwd": self.canary}])
        with open(scripts + b"/parts.list", "rb") as f:
            self.assertEqual(f.read(), b"part-0-of-3.h5\npart-1-of-3.h5\npart-2-of-3.h5\n")
        r, _ = self.run_script(scripts + b"/merge.sbatch", {}, 2)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(tree(self.dir) - before, {b"argv.log"})  # no PWNED-* anywhere
        self.assertEqual(os.listdir(self.canary), [])

    def test_more_shards_than_max_array_size_run_in_turn(self):
        # a fake cluster: scontrol says MaxArraySize = 4, sbatch accepts and prints a job id
        tools = self.path("tools")
        os.mkdir(tools)
        for name, text in (("scontrol", "echo 'MaxArraySize            = 4'"), ("sbatch", "echo 1234")):
            with open(os.path.join(tools, name), "w") as f:
                f.write("#!/bin/bash\n" + text + "\n")
            os.chmod(os.path.join(tools, name), 0o755)
        binary = os.path.join(self.path("bin"), "sweep")
        os.mkdir(self.path("bin"))
        shutil.copy2(TESTBIN, binary)
        study = self.write_study("grid.json", GRID)
        out = self.path("out.h5")
        env = dict(os.environ, PATH=tools + ":" + os.environ["PATH"])
        r = subprocess.run([binary, "submit", study, "--slurm", "--tasks", "10", "-o", out], cwd=self.dir, env=env,
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, f"sweep: 72 runs in 10 shards (about 8 runs each) on 4 array tasks, the cluster's MaxArraySize: "
                                   f"task T runs shards T, T+4, ...; scripts in {out}.slurm\n"
                                   "resubmit failed shards K (task K % 4) from the scripts folder with: sbatch --array=T,... array.sbatch\n"
                                   f"follow it with: sweep status '{out}'\n"
                                   f"array job 1234\nmerge job 1234 -> {out}\n")
        scripts = out + ".slurm"
        with open(scripts + "/array.sbatch") as f:
            self.assertIn("\n#SBATCH --array=0-3\n", f.read())
        with open(scripts + "/parts.list") as f:
            self.assertEqual(f.read(), "".join(f"part-{k}-of-10.h5\n" for k in range(10)))
        self.fake_sweep(binary)
        for code, script_exit in ((0, 0), (1, 0), (3, 3)):
            r, calls = self.run_script(scripts + "/array.sbatch", {"SLURM_ARRAY_TASK_ID": "1", "SLURM_CPUS_PER_TASK": "2"}, code)
            self.assertEqual(r.returncode, script_exit, r.stderr)
            self.assertEqual([[bytes.fromhex(x).decode() for x in c["argv"][1:]] for c in calls],
                             [["run", study, "-o", f"{scripts}/part-{k}-of-10.h5", "--shard", f"{k}/10", "-j", "2", "--resume", "--quiet"]
                              for k in (1, 5, 9)])  # a failed shard does not stop the task's others
            expected = "".join(f"sweep: shard {k}/10 failed (exit 3); resubmit from this folder with: sbatch --array=1 array.sbatch\n"
                               for k in (1, 5, 9)) if code == 3 else ""
            self.assertEqual(r.stderr.decode(), expected)

    def test_printed_instructions_are_safe_to_paste(self):
        study = self.write_study("grid.json", GRID)
        out = os.path.join(self.dir, hostile("out"))
        r = submit(TESTBIN, [study, "--slurm", "--tasks", "2", "--dry-run", "-o", out], cwd=self.dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        head = b"dry run: submit from the scripts folder (the jobs' working directory: the logs go there) with\n  cd "
        tail = b"\n  sbatch --parsable array.sbatch\n  sbatch --parsable --dependency=afterok:<array job id> merge.sbatch\n"
        self.assertIn(head, r.stdout)
        self.assertTrue(r.stdout.endswith(tail), r.stdout)
        cd = r.stdout[r.stdout.index(head) + len(head) - 3:-len(tail)]
        pasted = subprocess.run(["bash", "-c", cd.decode() + " && pwd"], cwd=self.canary, capture_output=True)
        self.assertEqual(pasted.stdout, os.fsencode(out) + b".slurm\n", pasted.stderr)
        self.assertEqual(os.listdir(self.canary), [])

    def test_slurm_time_forms(self):
        study = self.write_study("grid.json", GRID)
        for time in ("90", "90:30", "02:00:00", "1-12", "1-12:30", "1-12:30:15", "UNLIMITED", "infinite"):
            r = submit(TESTBIN, [study, "--slurm", "--tasks", "2", "--dry-run", "--time", time, "-o", self.path("t.h5")], cwd=self.dir)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(self.path("t.h5.slurm/array.sbatch")) as f:
                self.assertIn(f"\n#SBATCH --time={time}\n", f.read())

    def test_extra_sbatch_options_on_both_jobs(self):
        study = self.write_study("grid.json", GRID)
        r = submit(TESTBIN, [study, "--slurm", "--tasks", "2", "--dry-run", "-o", self.path("o.h5"), "--account", "proj-1.a_b",
                             "--qos", "high", "--mem", "16G", "--sbatch-option=--constraint=haswell&ib",
                             "--sbatch-option=--exclusive", "--sbatch-option", "--gres=gpu:a100:1",
                             "--sbatch-option=--mail-user=me@example.org", "--sbatch-option=--nodelist=n[01-04],m1"], cwd=self.dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        extra = (b"#SBATCH --account=proj-1.a_b\n#SBATCH --qos=high\n#SBATCH --mem=16G\n#SBATCH --constraint=haswell&ib\n"
                 b"#SBATCH --exclusive\n#SBATCH --gres=gpu:a100:1\n#SBATCH --mail-user=me@example.org\n#SBATCH --nodelist=n[01-04],m1\n")
        for name, after in (("array.sbatch", b"#SBATCH --array=0-1\n"), ("merge.sbatch", b"#SBATCH --cpus-per-task=1\n")):
            with open(self.path("o.h5.slurm/" + name), "rb") as f:
                text = f.read()
            self.assertTrue(text.startswith(b"#!/bin/bash\n#SBATCH --job-name=sweep-osc-grid\n" + extra + after), text)
            self.assertEqual(subprocess.run(["bash", "-n"], input=text, capture_output=True).returncode, 0)
        for memory in ("4000", "512M", "2g", "0", "1T", "100K"):
            r = submit(TESTBIN, [study, "--slurm", "--tasks", "2", "--dry-run", "-o", self.path("m.h5"), "--mem", memory], cwd=self.dir)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(self.path("m.h5.slurm/array.sbatch")) as f:
                self.assertIn(f"\n#SBATCH --mem={memory}\n", f.read())

    def test_refused_sbatch_options(self):
        study = self.write_study("grid.json", GRID)
        form = ("sweep: --sbatch-option: expected one long sbatch option, --name or --name=value, the value of letters, digits and "
                ". _ , : = @ + / & | ! [ ] - (e.g. --constraint=haswell, --gres=gpu:1, --exclusive)\n")
        name = lambda option, what: f"sweep: {option}: expected a Slurm {what} name of letters, digits, '.', '_' and '-' (e.g. proj-123)\n"
        memory = "sweep: --mem: expected a Slurm memory size: a whole number of megabytes, or with a unit K, M, G or T (e.g. 4000, 16G)\n"
        cases = [([f"--sbatch-option={o}"], form) for o in (
            "--constraint=a b", "--comment=x\n#SBATCH --output=PWNED", "--x=$(touch PWNED)", "--x=`touch PWNED`", "--x='a'", '--x="a"',
            "--x=a;touch PWNED", "--x=a#b", "--x=a\\b", "-A", "constraint=x", "--Constraint=x", "--x=", "--x=a\rb", "--x=a\tb", "--")]
        cases += [([f"--sbatch-option=--{o}=x"], f"sweep: --sbatch-option: --{o} cannot be passed through: {why}\n") for o, why in (
            ("array", "sweep submit writes it (--tasks)"), ("output", "sweep submit writes it (the logs in the scripts folder)"),
            ("chdir", "the jobs run in the scripts folder"), ("time", "use --time"), ("mem", "use --mem"),
            ("dependency", "the merge depends on the array (afterok)"))]
        cases += [(["--account", a], name("--account", "account")) for a in ("a b", "a;b", "a\n#SBATCH --x", "$(touch PWNED)", "a,b")]
        cases += [(["--qos", q], name("--qos", "QOS")) for q in ("hi gh", "`touch PWNED`", "q\n")]
        cases += [(["--mem", m], memory) for m in ("16 G", "16GB", "1.5G", "-1", "16G\n#SBATCH --x", "$(touch PWNED)", "G")]
        before = tree(self.dir)
        for args, message in cases:
            with self.subTest(args=args):
                r = submit(TESTBIN, [study, "--slurm", "--tasks", "2", "--dry-run", "-o", self.path("r.h5")] + args, cwd=self.dir)
                self.assertEqual((r.returncode, r.stderr.decode()), (2, message))
        self.assertEqual(tree(self.dir), before)  # nothing written
        self.assertEqual(os.listdir(self.canary), [])

    def test_refused_values(self):
        study = self.write_study("grid.json", GRID)
        bad_output = self.write_study("bad-output.json", dict(GRID, output="results\\x.h5"))
        partition = ("sweep: --partition: expected a Slurm partition name of letters, digits, '.', '_' and '-', "
                     "or several separated by commas (e.g. debug or short,long)\n")
        time = ("sweep: --time: expected a Slurm time limit: minutes, minutes:seconds, hours:minutes:seconds, days-hours, "
                "days-hours:minutes, days-hours:minutes:seconds, UNLIMITED or INFINITE (e.g. 90, 02:00:00, 1-12)\n")
        pattern = ("Slurm reads '%' and '\\' in a job's working directory (the scripts folder OUT.h5.slurm) as a filename "
                   "pattern: choose a results path without them\n")
        cases = [(["--partition", p], partition) for p in ("debug;touch PWNED", "a b", "de\nbug", "debug\n#SBATCH --x", "a,,b", "$(touch PWNED)")]
        cases += [(["--time", t], time) for t in ("1:2:3:4", "01:00 ", "1-", "1h", "$(touch PWNED)", "90\n#SBATCH --x", "`touch PWNED`")]
        cases += [(["--cpus-per-task", "0"], "sweep: --cpus-per-task: expected a whole number of CPUs per task >= 1\n"),
                  (["-o", self.path("r%j.h5")], "sweep: -o: " + pattern),
                  (["-o", self.path("r\\x.h5")], "sweep: -o: " + pattern)]
        before = tree(self.dir)
        for args, message in cases:
            with self.subTest(args=args):
                r = submit(TESTBIN, [study, "--slurm", "--tasks", "2", "--dry-run"] + args, cwd=self.dir)
                self.assertEqual((r.returncode, r.stderr.decode()), (2, message))
        r = submit(TESTBIN, [bad_output, "--slurm", "--tasks", "2", "--dry-run"], cwd=self.dir)
        self.assertEqual((r.returncode, r.stderr.decode()), (2, f"sweep: {bad_output}: /output: {pattern}"))
        self.assertEqual(tree(self.dir), before)
        self.assertEqual(os.listdir(self.canary), [])


if __name__ == "__main__":
    unittest.main()
