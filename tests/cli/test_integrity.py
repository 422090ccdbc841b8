#!/usr/bin/python3
"""The "wrong number" catalogue: every scenario in tests/data/integrity/ is a sequence of sweep
commands on studies that would give meaningless numbers, another study's results or a silently
dropped failure; each step's exit code and stderr lines and the final results file's status counts
and reasons are asserted exactly. No scenario may end with exit 0 and a meaningless number.

A scenario (NAME.json):
    {"about": "...",
     "files": {"study.json": {...}, "profile.csv": "text"},   written into a fresh folder; configs/ is
                                                             copied beside them as configs/
     "steps": [{"sweep": ["run", "study.json", "-o", "out.h5"],  run in that folder
                "exit": 1,
                "stderr": ["exact line", ...],        each must be a line of stderr ({dir}: the folder)
                "stderr_absent": ["text", ...],       none may appear
                "stdout": ["exact line", ...],        each must be a line of stdout
                "edit": {"file": "profile.csv", "text": "..."}   (instead of "sweep": rewrite a file)
               }, ...],
     "results": {"file": "out.h5", "status": {"ok": 0, "flagged": 72, "failed": 0, "not run": 0},
                 "reasons": {"flagged": ["exact message of some flagged run", ...], "failed": [...]},
                 "codes": {"beyond_vertical": 72}, "suffix": {"failed": "end of every failed run's reason"}}}
"""
import glob
import json
import os
import shutil
import tempfile
import unittest

import h5py

from support import SOURCE_DIR, SWEEP, run

CATALOGUE = os.path.join(SOURCE_DIR, "tests", "data", "integrity")
STATUS = {0: "ok", 1: "failed", 2: "not run", 3: "flagged"}


def results_of(path):
    with h5py.File(path, "r") as f:
        status = [STATUS[int(s)] for s in f["runs/status"][()]]
        ids = [int(i) for i in f["runs/run_id"][()]]
        reasons = {}
        if "failures/run_id" in f:
            for i, o, m in zip(f["failures/run_id"][()], f["failures/outcome"][()], f["failures/message"][()]):
                reasons[int(i)] = (o.decode(), m.decode())
    return dict(zip(ids, status)), reasons


class Integrity(unittest.TestCase):
    def test_catalogue(self):
        scenarios = sorted(glob.glob(os.path.join(CATALOGUE, "*.json")))
        self.assertGreaterEqual(len(scenarios), 20)
        for scenario in scenarios:
            with self.subTest(scenario=os.path.basename(scenario)):
                with open(scenario) as f:
                    self.play(json.load(f))

    def play(self, s):
        with tempfile.TemporaryDirectory(prefix="sweep-integrity-") as work:
            shutil.copytree(os.path.join(SOURCE_DIR, "configs"), os.path.join(work, "configs"))
            for name, content in s.get("files", {}).items():
                with open(os.path.join(work, name), "w") as f:
                    f.write(content if isinstance(content, str) else json.dumps(content, indent=2))
            last_exit = None
            for k, step in enumerate(s["steps"]):
                if "edit" in step:
                    with open(os.path.join(work, step["edit"]["file"]), "w") as f:
                        content = step["edit"]["text"]
                        f.write(content if isinstance(content, str) else json.dumps(content, indent=2))
                    continue
                r = run(step["sweep"], binary=SWEEP, cwd=work)
                where = f"step {k}: sweep {' '.join(step['sweep'])}\nstderr:\n{r.stderr}"
                self.assertEqual(r.returncode, step["exit"], where)
                lines = r.stderr.splitlines()
                for line in step.get("stderr", []):
                    self.assertIn(line.replace("{dir}", work), lines, where)
                for text in step.get("stderr_absent", []):
                    self.assertNotIn(text, r.stderr, where)
                for line in step.get("stdout", []):
                    self.assertIn(line.replace("{dir}", work), r.stdout.splitlines(), where + "\nstdout:\n" + r.stdout)
                if step["sweep"][0] in ("run", "merge"):  # the commands that write results
                    last_exit = r.returncode
            expected = s.get("results")
            if not expected:  # a refused run (or only validate/plan): no numbers to trust
                self.assertNotEqual(last_exit, 0, "a run whose results are not checked must not exit 0")
                return
            status, reasons = results_of(os.path.join(work, expected["file"]))
            counts = {name: 0 for name in STATUS.values()}
            for v in status.values():
                counts[v] += 1
            self.assertEqual({k: counts[k] for k in expected["status"]}, expected["status"])
            for state, suffix in expected.get("suffix", {}).items():
                for i, (_, m) in reasons.items():
                    if status[i] == state:
                        self.assertTrue(m.endswith(suffix), m)
            for state, messages in expected.get("reasons", {}).items():
                stored = {m for i, (_, m) in reasons.items() if status[i] == state}
                for message in messages:
                    self.assertIn(message, stored)
            codes = {}
            for _, (code, _) in reasons.items():
                codes[code] = codes.get(code, 0) + 1
            for code, n in expected.get("codes", {}).items():
                self.assertEqual(codes.get(code, 0), n, code)
            clean = counts["ok"] == len(status)
            if last_exit == 0:
                self.assertTrue(clean, "exit 0 with runs that are not clean")


if __name__ == "__main__":
    unittest.main()
