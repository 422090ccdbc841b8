#!/usr/bin/python3
"""The bad-deck catalogue: every broken legacy input in tests/data/bad_decks/<importer>/ makes
`sweep import <importer> FILE -o OUT.json` exit 2 with its exact message and write nothing."""
import glob
import os
import shutil
import tempfile
import unittest

from support import SOURCE_DIR, SWEEP, run

CATALOGUE = os.path.join(SOURCE_DIR, "tests", "data", "bad_decks")
IMPORTERS = ["train-deck", "dymol-deck", "obs78b-vehicle", "obs78b-terrain"]


class BadDecks(unittest.TestCase):
    def test_every_importer_has_cases(self):
        for kind in IMPORTERS:
            with self.subTest(importer=kind):
                self.assertGreaterEqual(len(glob.glob(os.path.join(CATALOGUE, kind, "[0-9]*.dat"))), 3)
        self.assertGreaterEqual(len(glob.glob(os.path.join(CATALOGUE, "*", "[0-9]*.dat"))), 15)

    def test_catalogue(self):
        for kind in IMPORTERS:
            decks = sorted(glob.glob(os.path.join(CATALOGUE, kind, "[0-9]*.dat")))
            with tempfile.TemporaryDirectory(prefix="sweep-bad-deck-") as work:
                folder = os.path.join(work, kind)
                shutil.copytree(os.path.join(CATALOGUE, kind), folder)
                for deck in decks:
                    name = os.path.basename(deck)
                    with self.subTest(importer=kind, deck=name):
                        with open(deck[:-4] + ".expected") as f:
                            first, message = f.read().split("\n", 1)
                        before = set(os.listdir(folder))
                        r = run(["import", kind, name, "-o", "OUT.json"], binary=SWEEP, cwd=folder)
                        self.assertEqual(first, "exit 2", "every catalogue entry is bad input")
                        self.assertEqual(f"exit {r.returncode}", first)
                        self.assertEqual(r.stderr, message)
                        self.assertEqual(r.stdout, "")
                        self.assertEqual(set(os.listdir(folder)), before, "no OUT.json (nor anything else) is written")

    def test_every_deck_has_its_expected_file(self):
        for deck in glob.glob(os.path.join(CATALOGUE, "*", "[0-9]*.dat")):
            self.assertTrue(os.path.exists(deck[:-4] + ".expected"), deck)
            self.assertIn(os.path.basename(os.path.dirname(deck)), IMPORTERS, deck)


if __name__ == "__main__":
    unittest.main()
