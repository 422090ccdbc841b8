#!/usr/bin/python3
"""No clobbering: every command that writes a file (run, merge, export, import, nrmm-table) refuses,
before any work and with exit 2, an output that is one of its own inputs, a device, a FIFO, a
socket, a directory or a symbolic link out of its folder; regular files are replaced by rename
(never truncated); temporary files that killed processes left beside an output are removed."""
import hashlib
import os
import shutil
import socket
import subprocess
import time
import unittest

from support import SOURCE_DIR, SWEEP, TESTBIN, TempDirTest, run

SMALL = {"model": "oscillator", "base": {"t_end_s": 0.05, "dt_s": 0.01},
         "axes": [{"param": "x0_m", "values": [0.01, 0.02, 0.03]}]}


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def dead_pid():
    """The pid of a process that has just ended (not reused within a test)."""
    p = subprocess.Popen(["/bin/true"])
    p.wait()
    return p.pid


class OutputIsAnInput(TempDirTest):
    def test_export_onto_its_results_file_is_refused_and_the_file_kept(self):
        out = self.path("x.h5")
        run(["run", self.write_study("s.json", SMALL), "-o", out, "-q"], check=0)
        before = digest(out)
        for csv in (out, os.path.join(self.dir, ".", "x.h5")):
            r = run(["export", out, "--csv", csv], check=2)
            self.assertEqual(r.stderr, f"sweep: {csv}: is also the results file being exported ({out}): "
                                       "an output must not overwrite an input\n")
        os.link(out, self.path("hard.h5"))  # the same inode under another name
        r = run(["export", out, "--csv", self.path("hard.h5")], check=2)
        self.assertIn("is also the results file being exported", r.stderr)
        self.assertEqual(digest(out), before)

    def test_run_onto_its_study_ref_or_input_file_is_refused(self):
        study = self.write_study("s.json", SMALL)
        before = digest(study)
        r = run(["run", study, "-o", study, "--force"], check=2)
        self.assertEqual(r.stderr, f"sweep: {study}: is also the study file ({study}): an output must not overwrite an input\n")
        self.assertEqual(digest(study), before)
        self.write_study("base.json", {"t_end_s": 0.05, "dt_s": 0.01})
        with_ref = self.write_study("r.json", dict(SMALL, base={"$ref": "base.json"}))
        r = run(["run", with_ref, "-o", self.path("base.json"), "--force"], check=2)
        self.assertEqual(r.stderr, f"sweep: {self.path('base.json')}: is also a $ref file of the study "
                                   f"({self.path('base.json')}): an output must not overwrite an input\n")
        self.assertEqual(sorted(os.listdir(self.dir)), ["base.json", "r.json", "s.json"])

    def test_run_onto_a_profile_the_runs_read_is_refused(self):
        profile = self.path("road.csv")
        shutil.copy(os.path.join(SOURCE_DIR, "configs", "profiles", "dymol-rough-road.csv"), profile)
        shutil.copytree(os.path.join(SOURCE_DIR, "configs", "vehicles"), self.path("vehicles"))
        with open(os.path.join(SOURCE_DIR, "configs", "dymol-measured-profile-speed.json")) as f:
            import json
            study = json.load(f)
        study["base"]["profile"]["measured"]["file"] = profile
        study["axes"] = [{"param": "speed_mph", "values": [20, 30]}]
        path = self.write_study("d.json", study)
        before = digest(profile)
        r = run(["run", path, "-o", profile, "--force"], binary=SWEEP, check=2)
        self.assertEqual(r.stderr, f"sweep: {profile}: is also an input file the runs read ({profile}): "
                                   "an output must not overwrite an input\n")
        self.assertEqual(digest(profile), before)

    def test_merge_onto_one_of_its_parts_is_refused(self):
        study = self.write_study("s.json", SMALL)
        parts = [self.path(f"p{k}.h5") for k in range(2)]
        for k, part in enumerate(parts):
            run(["run", study, "-o", part, "--shard", f"{k}/2", "-q"], check=0)
        before = digest(parts[0])
        r = run(["merge", parts[0], *parts, "--force"], check=2)
        self.assertEqual(r.stderr, f"sweep: {parts[0]}: is also a part being merged ({parts[0]}): "
                                   "an output must not overwrite an input\n")
        self.assertEqual(digest(parts[0]), before)

    def test_import_onto_its_deck_and_nrmm_table_onto_its_results_are_refused(self):
        deck = self.path("deck.dat")
        shutil.copy(os.path.join(SOURCE_DIR, "tests", "data", "dymol", "bumps_20mph_deck.dat"), deck)
        before = digest(deck)
        r = run(["import", "dymol-deck", deck, "-o", deck], binary=SWEEP, check=2)
        self.assertEqual(r.stderr, f"sweep: {deck}: is also the file being imported ({deck}): an output must not overwrite an input\n")
        self.assertEqual(digest(deck), before)
        out = self.path("x.h5")
        run(["run", self.write_study("s.json", SMALL), "-o", out, "-q"], check=0)
        before = digest(out)
        r = run(["nrmm-table", out, "-o", out], binary=SWEEP, check=2)
        self.assertEqual(r.stderr, f"sweep: {out}: is also an input of this command ({out}): an output must not overwrite an input\n")
        self.assertEqual(digest(out), before)


class OutputIsNotARegularFile(TempDirTest):
    def refused(self, target, why, commands=("run", "export", "import")):
        """Every writing command refuses `target` with `why`, leaving nothing beside it."""
        study = self.write_study("s.json", SMALL)
        results = self.path("x.h5")
        if not os.path.exists(results):
            run(["run", study, "-o", results, "-q"], check=0)
        listing = sorted(os.listdir(self.dir))
        deck = os.path.join(SOURCE_DIR, "tests", "data", "dymol", "bumps_20mph_deck.dat")
        argv = {"run": (["run", study, "-o", target, "--force", "-q"], TESTBIN),
                "merge": (["merge", target, results, "--force"], TESTBIN),
                "export": (["export", results, "--csv", target], TESTBIN),
                "import": (["import", "dymol-deck", deck, "-o", target], SWEEP)}
        for command in commands:
            with self.subTest(command=command):
                args, binary = argv[command]
                r = run(args, binary=binary, check=2)
                self.assertEqual(r.stderr, f"sweep: {target}: {why}\n")
                self.assertEqual(r.stdout, "")
                self.assertEqual(sorted(os.listdir(self.dir)), listing)

    def test_a_device_is_refused(self):
        self.refused("/dev/null", "is a device, not a regular file: refusing to replace it", ("run", "merge", "export", "import"))
        self.assertTrue(os.path.exists("/dev/null") and not os.path.isfile("/dev/null"))
        self.assertFalse(os.path.exists("/dev/null.lock"))

    def test_a_fifo_is_refused(self):
        fifo = self.path("pipe")
        os.mkfifo(fifo)
        self.refused(fifo, "is a named pipe (FIFO), not a regular file: refusing to replace it", ("run", "merge", "export", "import"))

    def test_a_socket_is_refused(self):
        path = self.path("sock")
        server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        server.bind(path)
        try:
            self.refused(path, "is a socket, not a regular file: refusing to replace it")
        finally:
            server.close()

    def test_a_directory_is_refused_before_any_run(self):
        folder = self.path("out.h5")
        os.mkdir(folder)
        slow = self.write_study("slow.json", {"model": "oscillator", "base": {"sleep_s": 0.5},
                                              "axes": [{"param": "x0_m", "values": [0.01, 0.02, 0.03, 0.04]}]})
        started = time.monotonic()
        r = run(["run", slow, "-o", folder, "--force", "-j", "1"], check=2)
        self.assertLess(time.monotonic() - started, 1.5, "refused before the 2 s of runs")
        self.assertEqual(r.stderr, f"sweep: {folder}: is a directory (expected a file name)\n")
        self.assertEqual(os.listdir(folder), [])
        self.assertFalse(os.path.exists(folder + ".partial"))
        self.refused(folder, "is a directory (expected a file name)", ("run", "merge", "export", "import"))

    def test_a_folder_that_is_a_file_is_refused(self):
        plain = self.write_study("plain", {})
        self.refused(os.path.join(plain, "x.h5"), f"its folder {plain} is not a directory")

    def test_a_link_out_of_the_folder_is_refused_and_its_target_kept(self):
        with open(self.path("precious"), "w") as f:
            f.write("keep me\n")
        os.mkdir(self.path("work"))
        link = self.path("work/out.h5")
        os.symlink("../precious", link)
        self.dir = self.path("work")  # the listing checked is the link's folder
        self.refused(link, "is a symbolic link to ../precious, outside the output's folder: refusing to write through it "
                           "(remove the link or name another output)", ("run", "merge", "export", "import"))
        with open(os.path.join(os.path.dirname(self.dir), "precious")) as f:
            self.assertEqual(f.read(), "keep me\n")


class RegularFilesAreReplaced(TempDirTest):
    def test_export_replaces_by_rename_and_a_link_inside_the_folder_writes_its_target(self):
        out = self.path("x.h5")
        run(["run", self.write_study("s.json", SMALL), "-o", out, "-q"], check=0)
        csv = self.path("x.csv")
        with open(csv, "w") as f:
            f.write("old\n")
        os.link(csv, self.path("old.csv"))  # a second name for the old file's inode
        run(["export", out, "--csv", csv], check=0)
        with open(self.path("old.csv")) as f:
            self.assertEqual(f.read(), "old\n", "the old file was replaced, not truncated and rewritten")
        with open(csv) as f:
            self.assertIn("run_id", f.readline().strip().split(","))
        os.symlink("x.csv", self.path("latest.csv"))
        os.remove(csv)
        run(["export", out, "--csv", self.path("latest.csv"), "--columns", "run_id,x0_m"], check=0)
        self.assertTrue(os.path.islink(self.path("latest.csv")))
        with open(csv) as f:
            self.assertEqual(f.read(), "run_id,x0_m\n0,0.01\n1,0.02\n2,0.03\n")
        self.assertEqual(sorted(n for n in os.listdir(self.dir) if ".tmp-" in n), [])


class StaleTemporaries(TempDirTest):
    def test_what_dead_processes_left_is_removed_and_nothing_else(self):
        out = self.path("x.h5")
        study = self.write_study("s.json", SMALL)
        dead, alive = dead_pid(), os.getpid()
        stale = [f"x.h5.tmp-{dead}-0", f"x.h5.tmp-{dead}-17"]
        kept = [f"x.h5.tmp-{alive}-0", "x.h5.tmp-notapid-0", f"y.h5.tmp-{dead}-0", f"x.h5.tmp-{dead}", "x.h5.tmpfile"]
        for name in stale + kept:
            with open(self.path(name), "w") as f:
                f.write("left behind\n")
        os.makedirs(self.path(f"x.h5.partial.done-{dead}/inner"))
        os.makedirs(self.path(f"x.h5.partial.done-{alive}"))
        run(["run", study, "-o", out, "-q"], check=0)
        self.assertEqual(sorted(os.listdir(self.dir)), sorted(kept + ["s.json", "x.h5", f"x.h5.partial.done-{alive}"]))
        # export cleans its own output's leftovers too
        with open(self.path(f"x.csv.tmp-{dead}-3"), "w") as f:
            f.write("half a table\n")
        run(["export", out, "--csv", self.path("x.csv")], check=0)
        self.assertFalse(os.path.exists(self.path(f"x.csv.tmp-{dead}-3")))


if __name__ == "__main__":
    unittest.main()
