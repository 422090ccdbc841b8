"""The command line guides a user who mistypes: the nearest command or option, --version."""
import subprocess
import unittest

import h5py

from support import SWEEP, TempDirTest, run


class MistypesTest(unittest.TestCase):
    def test_mistyped_command_names_the_nearest(self):
        r = run(["rn", "study.json"], binary=SWEEP)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr, "sweep: 'rn' is not a sweep command; did you mean 'run'? (sweep --help lists them)\n")

    def test_far_command_has_no_guess(self):
        r = run(["frobnicate"], binary=SWEEP)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr, "sweep: 'frobnicate' is not a sweep command (sweep --help lists them)\n")

    def test_no_command(self):
        r = run([], binary=SWEEP)
        self.assertEqual(r.returncode, 2)
        self.assertIn("a command is required", r.stderr)

    def test_mistyped_option_names_the_nearest(self):
        r = run(["run", "--forse", "study.json"], binary=SWEEP)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr, "sweep run: unknown option '--forse'; did you mean '--force'? (see sweep run --help)\n")
        r = run(["plan", "study.json", "--stict"], binary=SWEEP)
        self.assertEqual(r.stderr, "sweep plan: unknown option '--stict'; did you mean '--strict'? (see sweep plan --help)\n")

    def test_unknown_short_option_has_no_guess(self):
        r = run(["info", "-z", "x.h5"], binary=SWEEP)
        self.assertEqual(r.stderr, "sweep info: unknown option '-z' (see sweep info --help)\n")

    def test_option_after_a_short_flag_with_value(self):
        r = run(["run", "-j2", "--resme", "study.json"], binary=SWEEP)
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown option '--resme'; did you mean '--resume'?", r.stderr)

    def test_known_options_keep_their_own_errors(self):
        r = run(["run"], binary=SWEEP)
        self.assertEqual(r.returncode, 2)
        self.assertNotIn("unknown option", r.stderr)
        self.assertIn("required", r.stderr)


class InfoTest(TempDirTest):
    def test_slowest_runs_come_from_the_file_slowest_first(self):
        study = self.write_study("s.json", {"model": "oscillator", "axes": [{"param": "sleep_s", "values": [0, 0.3, 0.1, 0.2]}]})
        out = self.path("out.h5")
        run(["run", study, "-o", out, "-q", "-j", "1"], check=0)
        with h5py.File(out, "r") as f:
            wall = dict(zip(f["runs/run_id"][()], f["runs/wall_s"][()]))
        line = next(l for l in run(["info", out], check=0).stdout.splitlines() if l.startswith("slowest"))
        expected = sorted(wall, key=lambda k: -wall[k])
        self.assertEqual([int(w) for w in line.split()[2::4]], [int(k) for k in expected])
        self.assertEqual(expected[:3], [1, 3, 2])


class VersionTest(unittest.TestCase):
    def test_version_names_version_commit_and_build(self):
        r = run(["--version"], binary=SWEEP)
        self.assertEqual(r.returncode, 0, r.stderr)
        first, second = r.stdout.splitlines()[:2]
        self.assertRegex(first, r"^sweep \d+\.\d+\.\d+ \(commit (?:[0-9a-f]{7,40}|unknown)[;,]")
        self.assertIn(" build, ", first)
        for library in ("Eigen", "oneTBB", "HDF5", "nlohmann-json", "CLI11"):
            self.assertIn(library, second)


if __name__ == "__main__":
    unittest.main()
