#!/usr/bin/python3
"""A full disk is an error (exit 2) naming the file, never a crash: run writes into a small tmpfs
mounted for the test (root only) at several free-space sizes; each ends with exit 2, the disk-full
message, no signal (HDF5's exit handler once crashed on the file left open) and no output: with
--no-journal nothing at all, else the journal alone, which resumes once there is space."""
import os
import re
import subprocess
import tempfile
import unittest

from support import TempDirTest, run

STUDY = {"model": "oscillator", "base": {"t_end_s": 2.0, "dt_s": 0.001}, "outputs": {"series": True},
         "axes": [{"param": "x0_m", "linspace": {"start": 0.01, "stop": 0.5, "num": 400}}]}


@unittest.skipUnless(os.geteuid() == 0, "mounting a tmpfs of a given size needs root")
class DiskFull(TempDirTest):
    def mounted(self, size_kib):
        mount = tempfile.mkdtemp(prefix="sweep-full-")  # not under self.dir: cleanups run after tearDown
        self.addCleanup(os.rmdir, mount)
        subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size_kib}k", "tmpfs", mount], check=True)
        self.addCleanup(subprocess.run, ["umount", mount], check=True)
        return mount

    def test_run_on_a_full_disk_exits_2_without_a_signal(self):
        study = self.write_study("s.json", STUDY)
        for size_kib in (8, 24, 64, 160, 400, 1024, 2048, 4096):
            for extra in ([], ["--no-journal"]):
                with self.subTest(size_kib=size_kib, options=extra):
                    mount = self.mounted(size_kib)
                    out = os.path.join(mount, "out.h5")
                    r = run(["run", study, "-o", out, "-q", "-j", "2"] + extra)
                    self.assertEqual(r.returncode, 2, f"{size_kib} KiB {extra}: {r.returncode}: {r.stderr}")
                    # the file being written when the space ran out: the journal's batch, or the output
                    self.assertRegex(r.stderr, "^sweep: (HDF5: )?(creating )?" + mount + r"/out\.h5[^\n]*"
                                               r"(\(no space left on the device\)|\(is the disk full or the folder read-only\?\))\n$")
                    if extra:
                        self.assertEqual(os.listdir(mount), [], "no partial output")
                        continue
                    # only the journal is left (what is durable in it resumes), no temporary file
                    self.assertEqual(os.listdir(mount), ["out.h5.partial"])
                    kept = os.listdir(out + ".partial")
                    self.assertEqual([k for k in kept if not re.fullmatch(r"journal\.json|session-\d+\.json|batch-\d+-\d+\.h5", k)], [])
                    if size_kib == 4096:  # space freed: the run resumes and completes
                        subprocess.run(["mount", "-o", "remount,size=64m", mount], check=True)
                        run(["run", study, "-o", out, "-q", "--resume"], check=0)
                        self.assertEqual(os.listdir(mount), ["out.h5"])


if __name__ == "__main__":
    unittest.main()
