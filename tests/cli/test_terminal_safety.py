#!/usr/bin/python3
"""Text from a study on its way to the terminal: control characters are escaped, never sent raw;
and a tiny time budget is a budget, not "no budget"."""
import unittest

from support import TempDirTest, run


class TerminalSafety(TempDirTest):
    def test_control_characters_in_names_are_escaped(self):
        name = "x\u001b[2J\u001b[31mred\rover\u0007"
        study = self.write_study("s.json", {"name": name, "model": "oscillator", "base": {"fail_above_stiffness": 50},
                                            "axes": [{"param": "stiffness_n_per_m", "values": [10, 100]}]})
        r = run(["run", study, "-o", self.path("out.h5"), "-q"], check=1)
        self.assertEqual(r.stderr, "sweep: x\\x1b[2J\\x1b[31mred\\rover\\x07: 0 flagged, 1 failed, 0 not run of 2 runs "
                                   f"(sweep info {self.path('out.h5')} --failures)\n")
        info = run(["info", self.path("out.h5")], check=0).stdout
        self.assertIn("study      x\\x1b[2J\\x1b[31mred\\rover\\x07 (sha256 ", info)
        self.assertNotIn("\u001b", info)
        bad = self.write_study("bad.json", {"name": "n", "model": "oscillator\u001b[31m"})
        r = run(["validate", bad], check=2)
        self.assertNotIn("\u001b", r.stderr)
        self.assertIn('unknown model \\"oscillator\\x1b[31m\\"', r.stderr.replace('"', '\\"'))

    def test_a_budget_below_a_nanosecond_is_still_a_budget(self):
        study = self.write_study("s.json", {"name": "tiny", "model": "oscillator", "base": {"sleep_s": 0.05},
                                            "axes": [{"param": "stiffness_n_per_m", "values": [10, 20]}]})
        r = run(["run", study, "-o", self.path("out.h5"), "-q", "--time-budget", "1e-10"], check=1)
        self.assertIn("0 flagged, 2 failed, 0 not run of 2 runs", r.stderr)


if __name__ == "__main__":
    unittest.main()
