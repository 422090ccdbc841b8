#!/usr/bin/python3
"""Read sweep results files (HDF5) into pandas.

    import sys; sys.path.insert(0, "scripts")
    import sweep_results
    df = sweep_results.load("results/m151-obstacle.h5")      # one row per run, run_id order
    df[df.status_name == "ok"]                                # clean runs ("failed", "flagged", "not run")
    df.attrs["units"]["clrmin_in"]                             # -> "in"
    x = sweep_results.series("out.h5", "coupler_force_kips", run_id=3)

Uses Debian's /usr/bin/python3 with python3-h5py and python3-pandas. Installed with sweep
(`cmake --install build --prefix P`) it is P/share/sweep/python/sweep_results.py: put that folder on
PYTHONPATH (`sweep --version` prints it).
"""
import json

import h5py
import numpy as np
import pandas as pd

__version__ = "0.1.0"  # sweep's version (CMakeLists.txt project()); tests/cli/test_install.py keeps them equal


# /runs/status codes. flagged: the run completed and its numbers are stored as the original program
# would have printed them, but the model says they are not reliable (reason in "failure").
STATUS_NAMES = {0: "ok", 1: "failed", 2: "not run", 3: "flagged"}


def _text(value):
    return value.decode("utf-8") if isinstance(value, bytes) else value


def load(path, columns=None):
    """All /runs columns (or `columns`) as a DataFrame; units, roles and the study in df.attrs."""
    with h5py.File(path, "r") as f:
        runs = f["runs"]
        names = list(columns) if columns else list(runs.keys())
        data, units, roles, descriptions = {}, {}, {}, {}
        for name in names:
            dataset = runs[name]
            values = dataset[()]
            if values.dtype.kind in ("O", "S"):
                values = np.array([_text(v) for v in values], dtype=object)
            data[name] = values
            units[name] = _text(dataset.attrs.get("units", ""))
            roles[name] = _text(dataset.attrs.get("role", ""))
            descriptions[name] = _text(dataset.attrs.get("description", ""))
        order = ["run_id", "point_hash", "status", "wall_s"]
        ordered = [n for n in order if n in data] + sorted(n for n in data if n not in order)
        frame = pd.DataFrame({n: data[n] for n in ordered})
        if "status" in frame:
            frame["status_name"] = pd.Categorical([STATUS_NAMES.get(int(v), "unknown") for v in frame["status"]],
                                                  categories=list(STATUS_NAMES.values()) + ["unknown"])
        if "failures" in f and "status" in frame and "run_id" in frame:
            ids = f["failures/run_id"][()].tolist()
            messages = [_text(m) for m in f["failures/message"][()]]
            codes = [_text(c) for c in f["failures/outcome"][()]] if "outcome" in f["failures"] else [""] * len(ids)
            by_id = dict(zip(ids, messages))
            code_by_id = dict(zip(ids, codes))
            frame["failure"] = [by_id.get(int(r), "") for r in frame["run_id"]]
            frame["failure_code"] = [code_by_id.get(int(r), "") for r in frame["run_id"]]
        frame.attrs["units"] = units
        frame.attrs["roles"] = roles
        frame.attrs["descriptions"] = descriptions
        frame.attrs["study"] = json.loads(_text(f["study/json"][()]))
        frame.attrs["model"] = _text(f["study"].attrs["model"])
        return frame


def series(path, name, run_id):
    """The history `name` of run `run_id` as a numpy array (empty when the run stored none)."""
    with h5py.File(path, "r") as f:
        if "series" not in f or name not in f["series"]:
            available = sorted(f["series"].keys()) if "series" in f else []
            raise KeyError(f"{path}: no series '{name}' (stored: {', '.join(available) or 'none; run with outputs.series = true'})")
        ids = f["runs/run_id"][()]
        row = int(np.searchsorted(ids, run_id))
        if row >= len(ids) or ids[row] != run_id:
            raise KeyError(f"{path}: no run_id {run_id} in this file")
        offsets = f[f"series/{name}/offsets"]
        start, stop = int(offsets[row]), int(offsets[row + 1])
        return f[f"series/{name}/values"][start:stop]


def units(path):
    """{column: unit} for every /runs column."""
    with h5py.File(path, "r") as f:
        return {k: _text(v.attrs.get("units", "")) for k, v in f["runs"].items()}
