#!/usr/bin/python3
"""A damaged results or journal file is an error (exit 2), never a crash or a hang, for every
command that reads one: info, export, merge, nrmm-table and run --resume. The files under
tests/data/fuzz/regressions/results/H5HG_* crash or hang HDF5 1.10 itself; a forked child reads each file
first (engine/src/h5_vet.cpp) and the command reports the file damaged instead."""
import glob
import os
import random
import shutil
import signal
import subprocess
import time

from support import SOURCE_DIR, SWEEP, TESTBIN, TempDirTest, run

FUZZ = os.path.join(SOURCE_DIR, "tests", "data", "fuzz")
CRASHES = os.path.join(FUZZ, "regressions", "results")
CRASH = os.path.join(CRASHES, "H5HG_read-global-heap-memcpy-overlap.h5")
HANG = os.path.join(CRASHES, "H5HG_read-global-heap-hang.h5")
ADVICE = " (restore it from a copy, or run the study again to rewrite it)\n"


def crashed(path):
    return f"sweep: {path}: the file is damaged: the HDF5 library crashed reading it" + ADVICE


class DamagedResults(TempDirTest):
    def copy(self, source, name):
        shutil.copy(source, self.path(name))
        return self.path(name)

    def test_every_reading_command_reports_a_file_that_crashes_hdf5(self):
        bad = self.copy(CRASH, "bad.h5")
        good = self.copy(os.path.join(FUZZ, "seeds", "results", "oscillator-shard-1-of-2.h5"), "good.h5")
        commands = {
            "info": (TESTBIN, ["info", bad]),
            "export": (TESTBIN, ["export", bad, "--csv", self.path("x.csv")]),
            "merge": (TESTBIN, ["merge", self.path("m.h5"), good, bad]),
            "nrmm-table": (SWEEP, ["nrmm-table", bad, "-o", self.path("t.txt")]),
        }
        for name, (binary, args) in commands.items():
            with self.subTest(command=name):
                r = run(args, binary=binary, cwd=self.dir)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertEqual(r.stderr, crashed(bad))
                self.assertEqual(sorted(os.listdir(self.dir)), ["bad.h5", "good.h5"], "no output")

    def test_the_first_damaged_part_in_order_is_named(self):
        # the parts are read by two children at once (a contiguous half each): whichever crashes
        # first, the error names the first damaged part of the command line
        good = os.path.join(FUZZ, "seeds", "results", "oscillator-shard-1-of-2.h5")
        parts = [self.copy(good, "a.h5"), self.copy(CRASH, "b.h5"), self.copy(CRASH, "c.h5"), self.copy(good, "d.h5")]
        for order in (parts, [parts[0], parts[3], parts[2], parts[1]]):
            with self.subTest(order=[os.path.basename(p) for p in order]):
                r = run(["merge", self.path("m.h5")] + order, binary=TESTBIN)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertEqual(r.stderr, crashed(order[1] if order is parts else order[2]))
                self.assertFalse(os.path.exists(self.path("m.h5")))

    def test_a_file_that_hangs_hdf5_is_reported_after_the_timeout(self):
        bad = self.copy(HANG, "hang.h5")
        r = run(["info", bad])
        self.assertEqual(r.returncode, 2, r.stderr)
        seconds = 30 + os.path.getsize(bad) // (1 << 20)
        self.assertEqual(r.stderr, f"sweep: {bad}: the file is damaged: the HDF5 library did not finish reading it in "
                                   f"{seconds} s" + ADVICE)

    def test_resume_reports_a_damaged_journal_batch(self):
        values = [round(0.01 * (k + 1), 2) for k in range(20)]
        study = self.write_study("s.json", {"model": "oscillator", "base": {"sleep_s": 0.1},
                                            "axes": [{"param": "x0_m", "values": values}]})
        out = self.path("s.h5")
        process = subprocess.Popen([TESTBIN, "run", study, "-o", out, "-j", "1", "-q"], stderr=subprocess.PIPE, text=True)
        while not glob.glob(out + ".partial/batch-*.h5"):
            self.assertIsNone(process.poll(), "the run ended before its first batch")
            time.sleep(0.02)
        process.send_signal(signal.SIGINT)
        process.communicate(timeout=60)
        self.assertEqual(process.returncode, 3)
        batch = sorted(glob.glob(out + ".partial/batch-*.h5"))[0]
        shutil.copy(CRASH, batch)
        r = run(["run", study, "-o", out, "--resume", "-q"])
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertEqual(r.stderr, crashed(batch))
        self.assertFalse(os.path.exists(out))

    def test_mutated_results_files_never_crash_a_reader(self):
        # 150 copies of the seed files with bytes overwritten at random (fixed seed): each command
        # exits 0 or 2 with one "sweep: " line, never on a signal.
        seeds = sorted(glob.glob(os.path.join(FUZZ, "seeds", "results", "*.h5")))
        rng = random.Random(20261218)
        outcomes = {0: 0, 2: 0}
        for k in range(150):
            with open(seeds[k % len(seeds)], "rb") as f:
                data = bytearray(f.read())
            for _ in range(rng.randint(1, 8)):
                at = rng.randrange(len(data))
                data[at:at + 4] = bytes(rng.randrange(256) for _ in range(4))
            path = self.path(f"m{k:03d}.h5")
            with open(path, "wb") as f:
                f.write(data)
            for args in (["info", path], ["export", path, "--csv", self.path("x.csv")]):
                # bytes: what info prints of a damaged string need not be UTF-8
                r = subprocess.run([TESTBIN] + args, capture_output=True, timeout=600)
                r.stderr = r.stderr.decode(errors="replace")
                with self.subTest(file=k, command=args[0]):
                    self.assertIn(r.returncode, (0, 2), f"{args[0]} {path}: {r.returncode}: {r.stderr}")
                    if r.returncode == 2:
                        self.assertRegex(r.stderr, r"^sweep: [^\n]+\n$")
                    outcomes[r.returncode] = outcomes.get(r.returncode, 0) + 1
            os.remove(path)
        self.assertGreater(outcomes[2], 0, "the mutations damage files")


if __name__ == "__main__":
    import unittest
    unittest.main()
