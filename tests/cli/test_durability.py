#!/usr/bin/python3
"""Durability: shards + merge == one run; merge refuses wrong sets; SIGKILL at 10 seeded random
moments, each followed by --resume, gives the same data as an uninterrupted run; a changed study
is not resumed. One writer per output (OUT.h5.lock): a second run/--force/--resume/merge is
refused naming the holder, a killed holder's lock is taken over. --resume and merge combine only
runs of one run identity (model, the study's run-deciding fields, every input file's sha256)."""
import glob
import hashlib
import json
import os
import random
import shutil
import signal
import socket
import subprocess
import time
import unittest

import h5py

from support import SOURCE_DIR, SWEEP, TESTBIN, TempDirTest, has_model, run
from test_engine_cli import GRID, data_columns


class Shards(TempDirTest):
    def study(self):
        return self.write_study("grid.json", dict(GRID, base={"x0_m": 0.02, "modes": 2, "fail_above_stiffness": 650,
                                                              "t_end_s": 0.05, "dt_s": 0.01},
                                                  outputs={"series": True}))

    def test_four_shards_merged_equal_one_run(self):
        study = self.study()
        run(["run", study, "-o", self.path("whole.h5"), "-q"], check=1)
        parts = []
        for k in range(4):
            part = self.path(f"part{k}.h5")
            run(["run", study, "-o", part, "--shard", f"{k}/4", "-q"], check=1)
            with h5py.File(part, "r") as f:
                self.assertEqual(list(f["runs/run_id"][()]), list(range(k, 72, 4)))
            parts.append(part)
        merged = self.path("merged.h5")
        r = run(["merge", merged] + parts[::-1], check=0)  # any order
        self.assertIn("merged 4 parts", r.stderr)
        a, b = data_columns(self.path("whole.h5")), data_columns(merged)
        self.assertEqual(sorted(a), sorted(b))
        for name in a:
            self.assertEqual(a[name], b[name], name)
        with h5py.File(merged, "r") as m, h5py.File(self.path("whole.h5"), "r") as w:
            for name in ("time_s", "displacement_m"):
                self.assertEqual(m[f"series/{name}/values"][()].tobytes(), w[f"series/{name}/values"][()].tobytes())
                self.assertEqual(list(m[f"series/{name}/offsets"][()]), list(w[f"series/{name}/offsets"][()]))
            self.assertEqual(sorted(m["provenance/parts"].keys()), ["0", "1", "2", "3"])
            self.assertEqual(m["provenance/parts/0"].attrs["shard"], "3/4")

    def test_merge_refuses_incomplete_duplicate_and_foreign_parts(self):
        study = self.study()
        for k in range(4):
            run(["run", study, "-o", self.path(f"part{k}.h5"), "--shard", f"{k}/4", "-q"], check=1)
        three = [self.path(f"part{k}.h5") for k in range(3)]
        r = run(["merge", self.path("m.h5"), *three], check=2)
        self.assertEqual(r.stderr, "sweep: no part holds shard 3 of 4 (18 of 72 runs): run it with sweep run STUDY --shard 3/4\n")
        r = run(["merge", self.path("m.h5"), *three, self.path("part3.h5"), self.path("part0.h5")], check=2)
        self.assertTrue(r.stderr.startswith("sweep: 18 run_ids appear in more than one part: 0, 4, 8"), r.stderr)
        other = self.write_study("other.json", dict(GRID, base={"x0_m": 0.03, "modes": 2, "fail_above_stiffness": 650,
                                                                "t_end_s": 0.05, "dt_s": 0.01}, outputs={"series": True}))
        run(["run", other, "-o", self.path("other3.h5"), "--shard", "3/4", "-q"], check=1)
        r = run(["merge", self.path("m.h5"), *three, self.path("other3.h5")], check=2)
        self.assertEqual(r.stderr, f"sweep: {self.path('other3.h5')}: comes from another study than {three[0]} "
                                   "(replace /base/x0_m); cannot merge parts of different studies\n")
        self.assertFalse(os.path.exists(self.path("m.h5")))
        # a part's name and description decide no run: such parts merge
        renamed = self.write_study("renamed.json", dict(GRID, name="renamed", description="another text",
                                                        base={"x0_m": 0.02, "modes": 2, "fail_above_stiffness": 650,
                                                              "t_end_s": 0.05, "dt_s": 0.01}, outputs={"series": True}))
        run(["run", renamed, "-o", self.path("renamed3.h5"), "--shard", "3/4", "-q"], check=1)
        run(["merge", self.path("m.h5"), *three, self.path("renamed3.h5")], check=0)


class KillAndResume(TempDirTest):
    def test_sigkill_at_ten_moments_then_resume(self):
        study = self.write_study("slow.json", {"model": "oscillator", "base": {"sleep_s": 0.016, "t_end_s": 0.02, "modes": 2},
                                               "axes": [{"param": "x0_m", "linspace": {"start": 0.01, "stop": 0.1, "num": 100}},
                                                        {"param": "stiffness_n_per_m", "values": [100, 200, 300, 400, 500, 600,
                                                                                                  700, 800, 900, 1000]}]})
        out = self.path("slow.h5")
        rng = random.Random(20261212)
        kills = 0
        while kills < 10:
            process = subprocess.Popen([TESTBIN, "run", study, "-o", out, "-j", "2", "-q", "--resume"],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            time.sleep(rng.uniform(0.2, 1.6))
            finished = process.poll() is not None
            process.send_signal(signal.SIGKILL)
            process.wait()
            if finished:
                break  # the study completed before this kill: nothing left to interrupt
            kills += 1
            # after every kill, what is on disk is readable
            for batch in glob.glob(out + ".partial/batch-*.h5"):
                with h5py.File(batch, "r") as f:
                    self.assertEqual(len(f["runs/run_id"]), len(f["runs/status"]))
            if os.path.exists(out):
                with h5py.File(out, "r") as f:
                    self.assertEqual(len(f["runs/run_id"]), 1000)
        self.assertGreaterEqual(kills, 10, "each kill must interrupt a running study")
        run(["run", study, "-o", out, "-j", "2", "-q", "--resume"], check=0)
        run(["run", study, "-o", self.path("direct.h5"), "-j", "2", "-q", "--no-journal"], check=0)
        a, b = data_columns(out), data_columns(self.path("direct.h5"))
        for name in a:
            self.assertEqual(a[name], b[name], name)
        with h5py.File(out, "r") as f:
            self.assertEqual(sorted(f["runs/run_id"][()]), list(range(1000)))
            self.assertTrue((f["runs/status"][()] == 0).all())

    def test_resume_refuses_a_changed_study(self):
        grid = {"model": "oscillator", "base": {"sleep_s": 0.05},
                "axes": [{"param": "x0_m", "values": [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1]}]}
        study = self.write_study("s.json", grid)
        out = self.path("s.h5")
        process = subprocess.Popen([TESTBIN, "run", study, "-o", out, "-j", "1", "-q"], stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 30
        while not glob.glob(out + ".partial/session-*.json") and time.monotonic() < deadline:
            time.sleep(0.02)  # the journal exists: the study is under way (slow builds, e.g. TSan, take longer)
        time.sleep(0.1)
        process.send_signal(signal.SIGINT)
        self.assertEqual(process.wait(), 3)
        grid["axes"][0]["values"][2] = 0.5
        grid["base"]["modes"] = 2
        self.write_study("s.json", grid)
        r = run(["run", study, "-o", out, "--resume"], check=2)
        self.assertEqual(r.stderr, f"sweep: {study}: the study changed since the interrupted run (replace /axes/0/values/2, "
                                   "add /base/modes); cannot resume: rerun with --force to start over\n")
        r = run(["run", study, "-o", out], check=2)
        self.assertIn("pass --resume to continue it, or --force to start over", r.stderr)
        run(["run", study, "-o", out, "--force", "-q"], check=0)


def slow_study(runs=20, sleep_s=0.1, **extra):
    values = [round(0.01 * (k + 1), 2) for k in range(runs)]
    return dict({"model": "oscillator", "base": {"sleep_s": sleep_s}, "axes": [{"param": "x0_m", "values": values}]}, **extra)


def wait_for(predicate, what, timeout_s=60):
    deadline = time.monotonic() + timeout_s
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.02)


def lock_record(out):
    """The holder's record in OUT.lock (pid, host, boot_id, started_utc), or None."""
    try:
        with open(out + ".lock") as f:
            return json.loads(f.read())
    except (OSError, ValueError):
        return None


def busy_message(out, holder):
    return (f"sweep: {out}: another sweep process is writing this output: pid {holder['pid']} on host {holder['host']}, "
            f"started {holder['started_utc']} (lock file {out}.lock); wait for it to finish or stop it, then rerun\n")


def all_ok(out, runs):
    with h5py.File(out, "r") as f:
        return sorted(f["runs/run_id"][()]) == list(range(runs)) and bool((f["runs/status"][()] == 0).all())


class OneWriterPerOutput(TempDirTest):
    def start_writer(self, study, out):
        process = subprocess.Popen([TESTBIN, "run", study, "-o", out, "-j", "1", "-q"], stderr=subprocess.PIPE, text=True)
        wait_for(lambda: lock_record(out) is not None and glob.glob(out + ".partial/session-*.json"), "the writer's lock and journal")
        return process

    def test_a_live_writer_is_not_disturbed_by_force_resume_or_merge(self):
        study = self.write_study("slow.json", slow_study())
        out = self.path("slow.h5")
        writer = self.start_writer(study, out)
        holder = lock_record(out)
        self.assertEqual((holder["pid"], holder["host"]), (writer.pid, socket.gethostname()))
        writer.send_signal(signal.SIGSTOP)  # a writer that is slow to the extreme
        try:
            journal = sorted(os.listdir(out + ".partial"))
            for args in (["run", study, "-o", out, "--force"], ["run", study, "-o", out, "--resume"], ["run", study, "-o", out],
                         ["run", study, "-o", out, "--no-journal", "--force"], ["merge", out, self.path("p0.h5"), "--force"]):
                with self.subTest(args=args[0] + " " + " ".join(a for a in args if a.startswith("--"))):
                    r = run(args, check=2)
                    self.assertEqual(r.stderr, busy_message(out, holder))
                    self.assertEqual(sorted(os.listdir(out + ".partial")), journal, "the journal is untouched")
        finally:
            writer.send_signal(signal.SIGCONT)
        _, stderr = writer.communicate(timeout=120)
        self.assertEqual(writer.returncode, 0, stderr)
        self.assertTrue(all_ok(out, 20), "the first writer's every run is ok")
        self.assertEqual(sorted(os.listdir(self.dir)), ["slow.h5", "slow.json"], "its lock file is gone with it")

    def test_a_killed_writers_lock_is_taken_over(self):
        study = self.write_study("slow.json", slow_study())
        out = self.path("slow.h5")
        writer = self.start_writer(study, out)
        wait_for(lambda: glob.glob(out + ".partial/batch-*.h5"), "a first batch")
        writer.send_signal(signal.SIGKILL)
        writer.communicate(timeout=60)
        self.assertEqual(lock_record(out)["pid"], writer.pid, "the dead writer's record is left behind")
        r = run(["run", study, "-o", out, "--force", "-j", "2", "-q"], check=0)
        self.assertEqual(r.stderr, "")
        self.assertTrue(all_ok(out, 20))
        self.assertEqual(sorted(os.listdir(self.dir)), ["slow.h5", "slow.json"])

    def test_a_lock_from_another_host_is_refused_with_the_way_out(self):
        study = self.write_study("s.json", slow_study(runs=2, sleep_s=0.0))
        out = self.path("s.h5")
        with open(out + ".lock", "w") as f:
            json.dump({"pid": 4242, "host": "node-17.cluster", "boot_id": "x", "started_utc": "2026-01-02T03:04:05Z"}, f)
        r = run(["run", study, "-o", out], check=2)
        self.assertEqual(r.stderr, f"sweep: {out}: locked by pid 4242 on host node-17.cluster, started 2026-01-02T03:04:05Z "
                                   f"(lock file {out}.lock); sweep cannot see the processes of another host: if that one no "
                                   f"longer runs, delete {out}.lock and rerun\n")
        self.assertEqual(sorted(os.listdir(self.dir)), ["s.h5.lock", "s.json"])
        os.remove(out + ".lock")
        run(["run", study, "-o", out, "-q"], check=0)


class ResumeChecksTheRunIdentity(TempDirTest):
    def interrupted(self, study, out):
        """Starts the study and interrupts it (SIGINT, exit 3) once a batch is in its journal."""
        process = subprocess.Popen([TESTBIN, "run", study, "-o", out, "-j", "1", "-q"], stderr=subprocess.PIPE, text=True)
        wait_for(lambda: glob.glob(out + ".partial/batch-*.h5"), "a first batch")
        process.send_signal(signal.SIGINT)
        _, stderr = process.communicate(timeout=60)
        self.assertEqual(process.returncode, 3, stderr)

    @unittest.skipUnless(has_model("dymol"), "this build has no dymol model (the TSan build has only the test model)")
    def test_a_complete_file_of_another_study_or_model_is_not_resumed(self):
        grid = slow_study(runs=4, sleep_s=0.0)
        a = self.write_study("a.json", grid)
        out = self.path("a.h5")
        run(["run", a, "-o", out, "-q"], check=0)
        with open(out, "rb") as f:
            before = hashlib.sha256(f.read()).hexdigest()
        b = self.write_study("b.json", dict(grid, axes=[{"param": "x0_m", "values": [0.01, 0.5, 0.03, 0.04, 0.06]}]))
        r = run(["run", b, "-o", out, "--resume"], check=2)
        self.assertEqual(r.stderr, f"sweep: {b}: the study changed since {out} was written (replace /axes/0/values/1, add "
                                   "/axes/0/values/-); cannot resume: rerun with --force to start over\n")
        dymol = os.path.join(SOURCE_DIR, "configs", "dymol-deck-bumps-20mph.json")
        r = run(["run", dymol, "-o", out, "--resume"], check=2)
        self.assertRegex(r.stderr, "^sweep: " + out.replace(".", r"\.") + r": was written by model oscillator 1\.0-test, this study "
                                   r"runs model dymol [0-9.]+; cannot resume: rerun with --force to start over\n$")
        with open(out, "rb") as f:
            self.assertEqual(hashlib.sha256(f.read()).hexdigest(), before, "nothing touched")
        self.assertEqual(sorted(os.listdir(self.dir)), ["a.h5", "a.json", "b.json"])

    def test_fields_that_decide_no_run_do_not_block_a_resume(self):
        grid = slow_study(runs=4, sleep_s=0.0)
        out = self.path("a.h5")
        run(["run", self.write_study("a.json", grid), "-o", out, "-q"], check=0)
        edited = self.write_study("a.json", dict(grid, name="renamed", description="new words", output="elsewhere.h5",
                                                 limits={"max_runs": 10}))
        r = run(["run", edited, "-o", out, "--resume"], check=0)
        self.assertEqual(r.stderr, f"sweep: {out}: complete already: nothing to resume (4 runs: 4 ok, 0 flagged, 0 failed, 0 not run)\n")
        with h5py.File(out, "r") as f:
            self.assertEqual(f["study"].attrs["name"], "a", "a complete file is left as it was")

    def test_an_interrupted_journal_resumes_under_a_new_name(self):
        grid = slow_study()
        study = self.write_study("s.json", grid)
        out = self.path("s.h5")
        self.interrupted(study, out)
        self.write_study("s.json", dict(grid, name="renamed", description="new words"))
        run(["run", study, "-o", out, "-q", "--resume"], check=0)
        self.assertTrue(all_ok(out, 20))
        with h5py.File(out, "r") as f:
            self.assertEqual(f["study"].attrs["name"], "renamed", "the finished file holds the study as it is now")
            self.assertEqual(json.loads(f["study/json"][()])["description"], "new words")

    def test_failed_runs_stay_failed_across_sessions_and_in_a_complete_file(self):
        grid = slow_study(runs=20)
        grid["axes"] = [{"param": "stiffness_n_per_m", "values": [900, 800] + [100 + k for k in range(18)]}]
        grid["base"]["fail_above_stiffness"] = 650
        study = self.write_study("f.json", grid)
        out = self.path("f.h5")
        self.interrupted(study, out)
        self.assertRegex(run(["info", out], check=0).stdout, r"runs       \d+ of 20 done \(2 failed\)")
        r = run(["run", study, "-o", out, "--resume"], check=1)
        self.assertRegex(r.stderr, r"sweep: f: 20 runs: 18 ok, 0 flagged, 2 failed, 0 not run in ")
        r = run(["run", study, "-o", out, "--resume"], check=1)
        self.assertEqual(r.stderr, f"sweep: {out}: complete already: nothing to resume (20 runs: 18 ok, 0 flagged, 2 failed, 0 not run)\n")


@unittest.skipUnless(has_model("dymol"), "this build has no dymol model (the TSan build has only the test model)")
class InputFilesAreInTheIdentity(TempDirTest):
    """DYMOL's measured profile (profile.measured.file), named relative to the study file; the
    identity records the path it was read from."""

    def setUp(self):
        super().setUp()
        shutil.copytree(os.path.join(SOURCE_DIR, "configs", "vehicles"), self.path("vehicles"))
        os.mkdir(self.path("profiles"))
        shutil.copy(os.path.join(SOURCE_DIR, "configs", "profiles", "dymol-rough-road.csv"), self.path("profiles/road.csv"))
        with open(os.path.join(SOURCE_DIR, "configs", "dymol-measured-profile-speed.json")) as f:
            self.study = json.load(f)
        del self.study["output"], self.study["outputs"]
        self.study["base"]["profile"]["measured"]["file"] = "profiles/road.csv"
        self.study["axes"] = [{"param": "speed_mph", "linspace": {"start": 20, "stop": 60, "num": 4}}]

    def sweep(self, args, check):
        return run(args, binary=SWEEP, cwd=self.dir, check=check)

    def described(self, name):
        with open(self.path(name), "rb") as f:
            data = f.read()
        return f"{len(data)} bytes, sha256 {hashlib.sha256(data).hexdigest()[:16]}"

    def read_path(self):
        """Where the runs read the profile: beside the study file, named absolute."""
        return os.path.realpath(self.path("profiles/road.csv"))

    def edit_profile(self):
        with open(self.path("profiles/road.csv"), "a") as f:
            f.write("# edited after the first run\n")

    def test_every_file_read_is_recorded_once(self):
        shutil.copy(self.path("profiles/road.csv"), self.path("profiles/other.csv"))
        with open(self.path("profiles/other.csv"), "a") as f:
            f.write("# another file\n")
        self.study["base"]["profile"]["measured"]["base_dir"] = "profiles"
        self.study["axes"].append({"param": "profile.measured.file", "values": ["road.csv", "other.csv", "road.csv"]})
        self.write_study("d.json", self.study)
        self.sweep(["run", "d.json", "-o", "d.h5", "-q"], check=0)
        with h5py.File(self.path("d.h5"), "r") as f:
            recorded = json.loads(f["provenance"].attrs["input_files"])
            self.assertEqual(len(f["study"].attrs["run_sha256"]), 64)
        expected = []
        for name in ("other.csv", "road.csv"):
            with open(self.path("profiles/" + name), "rb") as f:
                data = f.read()
            expected.append({"path": os.path.realpath(self.path("profiles/" + name)), "size": len(data),
                             "sha256": hashlib.sha256(data).hexdigest()})
        self.assertEqual(recorded, expected)

    def test_a_changed_profile_blocks_resuming_a_complete_file(self):
        self.write_study("d.json", self.study)
        self.sweep(["run", "d.json", "-o", "d.h5", "-q"], check=0)
        then = self.described("profiles/road.csv")
        self.edit_profile()
        r = self.sweep(["run", "d.json", "-o", "d.h5", "--resume"], check=2)
        self.assertEqual(r.stderr, f"sweep: {self.read_path()}: the input file changed since d.h5 was written (then {then}; now "
                                   f"{self.described('profiles/road.csv')}); cannot resume: rerun with --force to start over\n")

    def test_a_changed_profile_blocks_resuming_a_journal(self):
        self.study["axes"] = [{"param": "speed_mph", "linspace": {"start": 20, "stop": 60, "num": 400}}]
        self.write_study("d.json", self.study)
        process = subprocess.Popen([SWEEP, "run", "d.json", "-o", "d.h5", "-j", "1", "-q"], cwd=self.dir, stderr=subprocess.PIPE, text=True)
        wait_for(lambda: glob.glob(self.path("d.h5.partial/batch-*.h5")), "a first batch")
        process.send_signal(signal.SIGINT)
        _, stderr = process.communicate(timeout=60)
        self.assertEqual(process.returncode, 3, stderr)
        then = self.described("profiles/road.csv")
        shutil.copy(self.path("profiles/road.csv"), self.path("kept.csv"))
        self.edit_profile()
        r = self.sweep(["run", "d.json", "-o", "d.h5", "--resume"], check=2)
        self.assertEqual(r.stderr, f"sweep: {self.read_path()}: the input file changed since the interrupted run (then {then}; now "
                                   f"{self.described('profiles/road.csv')}); cannot resume: rerun with --force to start over\n")
        shutil.copy(self.path("kept.csv"), self.path("profiles/road.csv"))  # the profile as it was: resumable again
        self.sweep(["run", "d.json", "-o", "d.h5", "-q", "--resume"], check=0)

    def test_merge_refuses_shards_of_different_profiles(self):
        self.write_study("d.json", self.study)
        self.sweep(["run", "d.json", "-o", "p0.h5", "--shard", "0/2", "-q"], check=0)
        then = self.described("profiles/road.csv")
        self.edit_profile()
        self.sweep(["run", "d.json", "-o", "p1.h5", "--shard", "1/2", "-q"], check=0)
        r = self.sweep(["merge", "m.h5", "p0.h5", "p1.h5"], check=2)
        self.assertEqual(r.stderr, f"sweep: {self.read_path()}: the runs of p0.h5 read this input file as {then}, those of p1.h5 as "
                                   f"{self.described('profiles/road.csv')}; cannot merge runs of different inputs\n")
        self.assertFalse(os.path.exists(self.path("m.h5")))


if __name__ == "__main__":
    unittest.main()
