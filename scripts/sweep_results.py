#!/usr/bin/python3
"""Read sweep results files (HDF5) into pandas.

    import sys; sys.path.insert(0, "scripts")
    import sweep_results
    df = sweep_results.load("results/m151-obstacle.h5")      # one row per run, run_id order
    df[df.status_name == "ok"]                                # clean runs ("failed", "flagged", "not run")
    df.attrs["units"]["clrmin_in"]                             # -> "in"
    df.flag                                                   # integer outputs: Int64, <NA> for failed runs
    x = sweep_results.series("out.h5", "coupler_force_kips", run_id=3)
    df = sweep_results.load("big.h5", columns=["speed_mph", "peak_load_1r_lb"], where="speed_mph >= 30 and status == ok")
    grid = sweep_results.table("grid.h5")                     # xarray.Dataset: dims = axes, coords, units

Uses Debian's /usr/bin/python3 with python3-h5py and python3-pandas (table(): python3-xarray,
python3-h5netcdf). Installed with sweep (`cmake --install build --prefix P`) it is
P/share/sweep/python/sweep_results.py: put that folder on PYTHONPATH (`sweep --version` prints it).
"""
import difflib
import json
import re

import h5py
import numpy as np
import pandas as pd

__version__ = "0.1.0"  # sweep's version (CMakeLists.txt project()); tests/cli/test_install.py keeps them equal


# /runs/status codes. flagged: the run completed and its numbers are stored as the original program
# would have printed them, but the model says they are not reliable (reason in "failure").
STATUS_NAMES = {0: "ok", 1: "failed", 2: "not run", 3: "flagged"}


def _text(value):
    return value.decode("utf-8") if isinstance(value, bytes) else value


# Rows read at a time when a `where` filter or a column subset is read: memory is the result plus one block.
BLOCK_ROWS = 1 << 20
STATUS_CODES = {"ok": 0, "failed": 1, "not_run": 2, "flagged": 3}


class _Where:
    """`where` of load(): the grammar of `sweep export --where` (comparisons == != < <= > >= of
    columns, numbers, 'strings' and status names; and, or, not, parentheses), on numpy arrays."""

    _TOKEN = re.compile(r"\s*(?:(?P<number>[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)|(?P<text>'[^']*'|\"[^\"]*\")|"
                        r"(?P<op>==|!=|<=|>=|<|>)|(?P<paren>[()])|(?P<ident>[A-Za-z_][A-Za-z0-9_.\[\]{}]*))")

    def __init__(self, expression, names):
        self.names, self.tokens, self.columns = list(names), [], []
        position = 0
        while position < len(expression):
            if expression[position:].strip() == "":
                break
            m = self._TOKEN.match(expression, position)
            if not m or m.end() == position:
                at = len(expression[:position]) - len(expression[:position].lstrip()) + position + 1
                raise ValueError(f"where: position {at}: unexpected character {expression[position:].lstrip()[:1]!r}")
            kind = m.lastgroup
            self.tokens.append((kind, m.group(kind), m.start(kind) + 1))
            position = m.end()
        self.tokens.append(("end", "", len(expression) + 1))
        self.next = 0
        self.tree = self._or()
        if self._peek()[0] != "end":
            self._fail(self._peek()[2], f"expected and, or or the end of the expression, got {self._peek()[1]!r}")

    def _fail(self, position, message):
        raise ValueError(f"where: position {position}: {message}")

    def _peek(self):
        return self.tokens[self.next]

    def _take(self):
        self.next += 1
        return self.tokens[self.next - 1]

    def _keyword(self, word):
        kind, text, _ = self._peek()
        return kind == "ident" and text == word

    def _or(self):
        node = self._and()
        while self._keyword("or"):
            self._take()
            node = ("or", node, self._and())
        return node

    def _and(self):
        node = self._not()
        while self._keyword("and"):
            self._take()
            node = ("and", node, self._not())
        return node

    def _not(self):
        if self._keyword("not"):
            self._take()
            return ("not", self._not())
        if self._peek()[0] == "paren" and self._peek()[1] == "(":
            opened = self._take()[2]
            node = self._or()
            if self._peek()[1] != ")":
                self._fail(self._peek()[2], f"expected \")\" to close the \"(\" at position {opened}")
            self._take()
            return node
        left = self._operand()
        if self._peek()[0] != "op":
            if left[0] != "column":
                self._fail(self._peek()[2], "expected a comparison operator (== != < <= > >=)")
            return ("truthy", left)
        op = self._take()[1]
        right = self._operand()
        left, right = self._status_code(left, right), self._status_code(right, left)
        return ("compare", op, left, right)

    def _status_code(self, operand, other):
        """status == 'not run': the status name as its code."""
        if other == ("column", "status") and operand[0] == "value" and isinstance(operand[1], str):
            code = STATUS_CODES.get(operand[1].replace(" ", "_"))
            if code is None:
                self._fail(operand[2], f"{operand[1]!r} is not a status (ok, failed, flagged, not_run)")
            return ("value", code, operand[2])
        return operand

    def _operand(self):
        kind, text, position = self._take()
        if kind == "number":
            return ("value", float(text), position)
        if kind == "text":
            return ("value", text[1:-1], position)
        if kind != "ident" or text in ("and", "or", "not"):
            self._fail(position, "expected a column, a number, a 'string' or a status name" +
                       (f", got {text!r}" if text else ""))
        if text in self.names:
            if text not in self.columns:
                self.columns.append(text)
            return ("column", text)
        if text in STATUS_CODES:
            return ("value", STATUS_CODES[text], position)
        if text in ("true", "false"):
            return ("value", text == "true", position)
        guess = difflib.get_close_matches(text, self.names + list(STATUS_CODES), n=1)
        self._fail(position, f"no column {text!r}" + (f" (did you mean {guess[0]!r}?)" if guess else ""))

    def mask(self, block):
        """Boolean array over the rows of `block` ({column: array})."""
        def value(operand):
            return block[operand[1]] if operand[0] == "column" else operand[1]

        def walk(node):
            kind = node[0]
            if kind == "or":
                return walk(node[1]) | walk(node[2])
            if kind == "and":
                return walk(node[1]) & walk(node[2])
            if kind == "not":
                return ~walk(node[1])
            if kind == "truthy":
                v = value(node[1])
                return (v != 0) & ~np.isnan(v) if v.dtype.kind == "f" else v != 0
            op, a, b = node[1], value(node[2]), value(node[3])
            return {"==": np.equal, "!=": np.not_equal, "<": np.less, "<=": np.less_equal,
                    ">": np.greater, ">=": np.greater_equal}[op](a, b)

        return np.asarray(walk(self.tree), dtype=bool)


def _column(dataset, start=None, stop=None):
    """A /runs column (or rows start:stop of it) with its natural numpy dtype (text as str objects)."""
    values = dataset[()] if start is None else dataset[start:stop]
    if values.dtype.kind in ("O", "S"):
        values = np.array([_text(v) for v in values], dtype=object)
    return values


# An integer output (int64 /runs column or /tables grid) stores this in its cells without a value
# (a failed or not-run run, an index the run did not emit), named by its `missing_value` attribute.
MISSING_INTEGER = -(2 ** 63)


def _missing(dataset, values):
    """The cells of `values` (read from `dataset`) that hold no value, or None for a column that cannot."""
    if values.dtype.kind != "i" or "missing_value" not in dataset.attrs:
        return None
    return values == dataset.attrs["missing_value"]


def _typed(dataset, values):
    """An integer output as pandas' nullable Int64 (<NA> where no value); any other column as read."""
    missing = _missing(dataset, values)
    if missing is None:
        return values
    return pd.arrays.IntegerArray(values.astype(np.int64, copy=False), missing)


def _testable(dataset, values):
    """Values as `where` compares them: an integer output's missing cells as NaN (no comparison holds)."""
    missing = _missing(dataset, values)
    if missing is None or not missing.any():
        return values
    out = values.astype(np.float64)
    out[missing] = np.nan
    return out


def _status_names(status):
    codes = np.where((status >= 0) & (status <= 3), status, 4).astype(np.int8)
    return pd.Categorical.from_codes(codes, categories=list(STATUS_NAMES.values()) + ["unknown"])


def _failures(f, run_ids):
    """(message, code) per row, "" where the run did not fail or flag: by search, not per-row lookups."""
    messages = np.full(len(run_ids), "", dtype=object)
    codes = np.full(len(run_ids), "", dtype=object)
    if "failures" not in f or "run_id" not in f["failures"]:
        return messages, codes
    ids = f["failures/run_id"][()]
    rows = np.searchsorted(run_ids, ids)
    found = (rows < len(run_ids)) & (run_ids[np.minimum(rows, len(run_ids) - 1)] == ids) if len(run_ids) else rows < 0
    messages[rows[found]] = np.array([_text(m) for m in f["failures/message"][()]], dtype=object)[found]
    if "outcome" in f["failures"]:
        codes[rows[found]] = np.array([_text(c) for c in f["failures/outcome"][()]], dtype=object)[found]
    return messages, codes


def _read(runs, names, where):
    """{name: array} of the rows `where` keeps, read BLOCK_ROWS at a time."""
    total = runs["run_id"].shape[0] if "run_id" in runs else len(runs[names[0]])
    if where is None:
        return {n: _column(runs[n]) for n in names}
    parts = {n: [] for n in names}
    for start in range(0, total, BLOCK_ROWS):
        stop = min(total, start + BLOCK_ROWS)
        keep = where.mask({n: _testable(runs[n], _column(runs[n], start, stop)) for n in where.columns})
        if not keep.any():
            continue
        for n in names:
            parts[n].append(_column(runs[n], start, stop)[keep])
    return {n: np.concatenate(p) if p else _column(runs[n], 0, 0) for n, p in parts.items()}


def load(path, columns=None, where=None):
    """The /runs columns (all, or `columns` in that order) of the rows `where` keeps, as a
    DataFrame; units, roles and the study in df.attrs. Reads only the columns asked for (and
    those `where` tests), a block at a time when filtering. `where` is an expression as for
    `sweep export --where`, e.g. "speed_mph >= 30 and status == ok"."""
    with h5py.File(path, "r") as f:
        runs = f["runs"]
        available = list(runs.keys())
        if columns is not None:
            for name in columns:
                if name not in available:
                    guess = difflib.get_close_matches(name, available, n=1)
                    raise KeyError(f"{path}: no column {name!r}" + (f" (did you mean {guess[0]!r}?)" if guess else ""))
            names = list(columns)
        else:
            order = ["run_id", "point_hash", "status", "wall_s"]
            names = [n for n in order if n in available] + sorted(n for n in available if n not in order)
        test = _Where(where, available) if where else None
        data = _read(runs, names, test)
        frame = pd.DataFrame(index=pd.RangeIndex(len(next(iter(data.values()))) if data else 0))
        for name in names:  # one block per column: no consolidated copy of the whole table
            frame[name] = _typed(runs[name], data.pop(name))
        if "status" in frame:
            frame["status_name"] = _status_names(frame["status"].to_numpy())
        if columns is None and "status" in frame and "run_id" in frame:
            frame["failure"], frame["failure_code"] = _failures(f, frame["run_id"].to_numpy())
        frame.attrs["units"] = {n: _text(runs[n].attrs.get("units", "")) for n in names}
        frame.attrs["roles"] = {n: _text(runs[n].attrs.get("role", "")) for n in names}
        frame.attrs["descriptions"] = {n: _text(runs[n].attrs.get("description", "")) for n in names}
        frame.attrs["study"] = json.loads(_text(f["study/json"][()]))
        frame.attrs["model"] = _text(f["study"].attrs["model"])
        return frame


def table(path):
    """The study's N-D grid (/tables/<model>) as an xarray.Dataset: one variable per gridded
    output, one dimension per axis with its values as coordinates, units in each one's attrs.
    Only files of whole studies over pure numeric grids have one."""
    import xarray

    with h5py.File(path, "r") as f:
        model = _text(f["study"].attrs["model"])
        if "tables" not in f or model not in f["tables"]:
            raise KeyError(f"{path}: no /tables/{model} (written only for a whole study whose axes are all numeric "
                           "single-parameter axes)")
    return xarray.open_dataset(path, group=f"tables/{model}", engine="h5netcdf")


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
