#!/usr/bin/python3
"""The bad-study catalogue: every file in tests/data/bad_studies/ exits 2 with its exact message
and leaves no output (nor a temporary file) behind."""
import glob
import os
import shutil
import tempfile
import unittest

from support import SOURCE_DIR, run

CATALOGUE = os.path.join(SOURCE_DIR, "tests", "data", "bad_studies")


class BadStudies(unittest.TestCase):
    def test_catalogue(self):
        studies = sorted(glob.glob(os.path.join(CATALOGUE, "[0-9]*.json")))
        self.assertGreaterEqual(len(studies), 15)
        with tempfile.TemporaryDirectory(prefix="sweep-bad-") as work:
            shutil.copytree(CATALOGUE, os.path.join(work, "bad"))
            folder = os.path.join(work, "bad")
            for study in studies:
                name = os.path.basename(study)
                with self.subTest(study=name):
                    with open(study[:-5] + ".expected") as f:
                        first, message = f.read().split("\n", 1)
                    before = set(os.listdir(folder))
                    r = run(["run", name, "-o", "OUT.h5"], cwd=folder)
                    self.assertEqual(f"exit {r.returncode}", first)
                    self.assertEqual(r.stderr, message)
                    self.assertEqual(set(os.listdir(folder)), before, "no output or temporary file is left")
                    v = run(["validate", name], cwd=folder)
                    self.assertEqual(v.returncode, 2)
                    self.assertEqual(v.stderr, message)


if __name__ == "__main__":
    unittest.main()
