#!/usr/bin/python3
"""Bounded study parsing on inputs too large for the bad-study catalogue: each fails with exit 2
and the limit it broke, and the expansion stops at the limit (the message names the $ref where it
stopped), so memory and time are bounded by the limits, not by the input."""
import json
import os

from support import TempDirTest, run

MIB = 1 << 20


class StudyLimits(TempDirTest):
    def check(self, study, message):
        for command in (["validate", study], ["plan", study], ["run", study, "-o", "OUT.h5"]):
            with self.subTest(command=command[0]):
                r = run(command, cwd=self.dir)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertEqual(r.stderr, message)
                self.assertFalse(os.path.exists(self.path("OUT.h5")))

    def test_hundred_thousand_nested_brackets(self):
        # 200 kB that once overflowed the stack of validate, plan and run
        with open(self.path("deep.json"), "w") as f:
            f.write('{"model": "oscillator", "base": {"mass_kg": ' + "[" * 100_000 + "]" * 100_000 + "}}")
        self.check("deep.json", "sweep: deep.json: line 1, column 107: arrays and objects nested deeper than 64 levels "
                                "(the limit for a study or $ref file)\n")

    def test_sixty_four_levels_are_allowed(self):
        # the study object, base and 62 arrays: 64 levels parse; the value is then the wrong type
        with open(self.path("deep64.json"), "w") as f:
            f.write('{"model": "oscillator", "base": {"mass_kg": ' + "[" * 62 + "]" * 62 + "}}")
        r = run(["validate", "deep64.json"], cwd=self.dir)
        self.assertEqual(r.returncode, 2)
        self.assertNotIn("nested deeper", r.stderr)
        self.assertEqual(r.stderr, "sweep: deep64.json: /base/mass_kg: expected a number for \"mass_kg\", got an array\n")

    def test_chained_refs_stop_at_the_inline_limit(self):
        # 1.4 kB: 12 files, each citing the next four times, 4^11 copies unbounded; the expansion
        # (depth first) stops at the 1001st $ref, having read 1000 files of at most 124 bytes.
        for i in range(1, 13):
            body = {k: {"$ref": f"chain-{i + 1:02d}.json"} for k in "abcd"} if i < 12 else {"mass_kg": 1.0}
            with open(self.path(f"chain-{i:02d}.json"), "w") as f:
                json.dump(body, f)
        self.write_study("bomb.json", {"model": "oscillator", "base": {"$ref": "chain-01.json"}})
        r = run(["validate", "bomb.json"], cwd=self.dir)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr, "sweep: chain-11.json: /a/$ref: more than 1000 $ref files inlined "
                                   "(the limit for one study; a file cited twice counts twice)\n")

    def test_inlined_bytes_stop_at_eight_mib(self):
        # 1,000,000-byte file cited nine times: the ninth (k08) brings the total past 8 MiB
        strings = ["y" * 60_000 for _ in range(16)]
        text = json.dumps({"pad": strings})
        text = text[:-1] + " " * (1_000_000 - len(text)) + "}"
        with open(self.path("block.json"), "w") as f:
            f.write(text)
        self.write_study("heavy.json", {"model": "oscillator",
                                        "base": {f"k{i:02d}": {"$ref": "block.json"} for i in range(12)}})
        self.check("heavy.json", "sweep: heavy.json: /base/k08/$ref: the $ref files inlined add up to more than 8 MiB "
                                 "(8388608 bytes, the limit for one study)\n")

    def test_file_larger_than_eight_mib(self):
        with open(self.path("huge.json"), "w") as f:
            f.write('{"model": "oscillator", "description": "x", "pad": [' + "0," * (4 * MIB + 1) + "0]}")
        self.check("huge.json", "sweep: huge.json: the file is larger than 8 MiB (8388608 bytes), "
                                "the limit for a study or $ref file\n")
        with open(self.path("cites-huge.json"), "w") as f:
            f.write('{"model": "oscillator", "base": {"$ref": "huge.json"}}')
        self.check("cites-huge.json", "sweep: huge.json: the file is larger than 8 MiB (8388608 bytes), "
                                      "the limit for a study or $ref file\n")

    def test_key_too_long(self):
        with open(self.path("key.json"), "w") as f:
            f.write('{"model": "oscillator", "base": {"' + "k" * 70_000 + '": 1}}')
        self.check("key.json", "sweep: key.json: /base: a key of 70000 bytes, longer than the limit of 65536 bytes\n")


if __name__ == "__main__":
    import unittest
    unittest.main()
