"""Shared helpers for the CLI tests: where the binaries are, temporary folders, running sweep."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import h5py

SOURCE_DIR = os.environ.get("SWEEP_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
TESTBIN = os.environ.get("SWEEP_TESTBIN", os.path.join(SOURCE_DIR, "build", "sweep-testbin"))
SWEEP = os.environ.get("SWEEP_BIN", os.path.join(SOURCE_DIR, "build", "sweep"))
sys.path.insert(0, os.path.join(SOURCE_DIR, "scripts"))


def run(args, binary=TESTBIN, cwd=None, check=None):
    """Runs the binary; returns CompletedProcess (text)."""
    result = subprocess.run([binary] + list(args), cwd=cwd, capture_output=True, text=True, timeout=600)
    if check is not None and result.returncode != check:
        raise AssertionError(f"{args}: exit {result.returncode} (expected {check})\nstdout:\n{result.stdout}\nstderr:\n{result.stderr}")
    return result


def has_model(name, binary=SWEEP):
    """Whether the binary was built with the model (the TSan build has only the test model)."""
    r = subprocess.run([binary, "models"], capture_output=True, text=True, timeout=60)
    return any(line.split()[:1] == [name] for line in r.stdout.splitlines())


class TempDirTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="sweep-cli-")
        self.dir = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def write_study(self, name, study):
        path = self.path(name)
        with open(path, "w") as f:
            json.dump(study, f, indent=2)
        return path


def read_runs(path):
    """(status list, {run_id: (outcome, message)}, {output column: values as numbers}) of a results file."""
    with h5py.File(path, "r") as f:
        status = [int(s) for s in f["runs/status"][()]]
        failures = {}
        if "failures/run_id" in f:
            for i, o, m in zip(f["failures/run_id"][()], f["failures/outcome"][()], f["failures/message"][()]):
                failures[int(i)] = (o.decode(), m.decode())
        outputs = {name: numbers(d) for name, d in f["runs"].items() if d.attrs.get("role", b"") in ("output", b"output")}
    return status, failures, outputs


def numbers(dataset):
    """A /runs column as floats: an integer output's missing_value cells (no value) as NaN."""
    values = dataset[()]
    if "missing_value" not in dataset.attrs:
        return values
    out = values.astype("float64")
    out[values == dataset.attrs["missing_value"]] = float("nan")
    return out
