"""Plots for any study: an output against a parameter, lines by --hue, panels by --col.

Used by plot.py (`sweep plot OUT.h5 --x PARAM --y OUTPUT [--hue PARAM] [--col PARAM]`). Labels come
from the file's declared descriptions and units; list- or object-valued axes are labelled by their
case labels or a short digest; the members of a zip axis move together and are labelled together.
"""
import json
import math
import re

import numpy as np

# Distinguishable for up to 10 lines (matplotlib's tab10), with a marker cycle for print in grey.
PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*", "<", ">"]
LINESTYLES = ["-", "--", ":", "-."]
MAX_LABEL = 60


def label_text(df, column, pretty, unit_of):
    """The declared name of a column without its unit ("minimum clearance CLRMIN")."""
    return describe(df, column, pretty, lambda text, unit: text, unit_of)


def describe(df, column, pretty, with_unit, unit_of):
    """An axis label from the column's declaration: "CLRMIN: minimum clearance ..." -> "minimum
    clearance CLRMIN (in)"; the column's own name when it declares nothing."""
    unit = unit_of(df, column)
    text = df.attrs.get("descriptions", {}).get(column, "")
    code = ""
    match = re.match(r"^([A-Z][A-Z0-9()]*): (.*)$", text)
    if match:
        code, text = match.group(1), match.group(2)
    else:
        text = text.split(": ")[0]
    text = re.split(r" \(|; |, ", text)[0].strip()
    if not text or len(text) > MAX_LABEL:
        text = pretty(column, unit)
    return with_unit(f"{text} {code}".strip(), unit)


def names_digest(names):
    """["a", "a", "a", "b"] -> "3×a + b": a list of names, runs counted."""
    runs = []
    for v in names:
        if runs and runs[-1][0] == v:
            runs[-1][1] += 1
        else:
            runs.append([v, 1])
    return " + ".join(f"{n}×{v}" if n > 1 else v for v, n in runs)


def short_value(value):
    """A legend text for one axis value: numbers as typed, lists of names as "3×a + b", other JSON
    cut to a short digest."""
    if isinstance(value, (float, np.floating)):
        return f"{value:g}"
    if isinstance(value, (int, np.integer)):
        return str(value)
    text = value.decode() if isinstance(value, bytes) else str(value)
    try:
        parsed = json.loads(text)
    except ValueError:
        return text
    if isinstance(parsed, list) and parsed and all(isinstance(v, str) for v in parsed):
        return names_digest(parsed)
    if isinstance(parsed, (list, dict)):
        compact = json.dumps(parsed, separators=(",", ":"))
        return compact if len(compact) <= 24 else compact[:21] + "..."
    return text


def zip_partners(df, column):
    """The columns that move with `column` (its zip axis), `column` first; [column] otherwise."""
    for axis in df.attrs["study"].get("axes", []):
        if "zip" in axis and column in axis["zip"]:
            return [column] + [c for c in axis["zip"] if c != column and c in df.columns]
    return [column]


def value_text(df, columns, key, cases, pretty, unit_of):
    parts = []
    for column, value in zip(columns, key):
        if column in cases:
            parts.append(cases[column].get(int(value), f"{column} {value}"))
            continue
        unit = unit_of(df, column)
        shown = f" {unit}" if unit not in ("", "1") else ""
        parts.append(f"{pretty(column, unit)} {short_value(value)}{shown}")
    return ", ".join(parts)


def groups_of(df, columns):
    """Sorted distinct keys of `columns` (tuples), in the order the values first appear when
    the values are not numbers."""
    if not columns:
        return [()]
    keys = list(dict.fromkeys(df[columns].itertuples(index=False, name=None)))
    try:
        return sorted(keys)
    except TypeError:
        return keys


def plot_xy(df, path, out_dir, stem, options, helpers):
    """One figure: options.y against options.x for the clean runs, a line per --hue value (and per
    combination of every other swept parameter), a panel per --col value."""
    plt, save, parameters, case_labels, pretty, with_unit, unit_of, failed_note, PlotError = helpers
    x, y = options.x, options.y
    swept = parameters(df)
    for flag, column in (("--x", x), ("--y", y), ("--hue", options.hue), ("--col", options.col)):
        if column is not None and column not in df.columns:
            raise PlotError(f"{path}: {flag}: no column \"{column}\" (parameters: {', '.join(swept) or 'none'}; "
                            f"outputs: see sweep info)")
    ok = df[df["status"] == 0]
    if ok.empty:
        raise PlotError(f"{path}: no clean run to plot ({failed_note(df)}; see sweep info --failures)")
    hue = zip_partners(df, options.hue) if options.hue else []
    col = zip_partners(df, options.col) if options.col else []
    fixed = set(zip_partners(df, x)) | set(hue) | set(col)
    rest = [c for c in swept if c not in fixed and ok[c].nunique() > 1]
    lines = hue + rest  # every other swept parameter that varies gets its own line, never averaged
    cases = {c: case_labels(df, c) for c in lines + col if case_labels(df, c)}
    panels = groups_of(ok, col)
    # colour by --hue (else by the other parameters), line style and marker by the other parameters
    colour_cols = hue or rest
    style_cols = rest if hue else []
    colour_keys, style_keys = groups_of(ok, colour_cols), groups_of(ok, style_cols)
    cols = min(len(panels), 4)
    rows = math.ceil(len(panels) / cols)
    legend_lines = len(colour_keys) * len(style_keys) if lines else 0
    legend_rows = math.ceil(legend_lines / 3)
    height = 3.4 * rows + 1.0 + 0.22 * legend_rows
    fig, axes = plt.subplots(rows, cols, figsize=(max(4.2 * cols, 7.5), height), squeeze=False, sharex=True, sharey=True)
    shown = {}
    for n, panel in enumerate(panels):
        ax = axes.flat[n]
        part = ok
        for c, v in zip(col, panel):
            part = part[part[c] == v]
        for ci, ckey in enumerate(colour_keys):
            for si, skey in enumerate(style_keys):
                line = part
                for c, v in zip(colour_cols + style_cols, ckey + skey):
                    line = line[line[c] == v]
                if line.empty:
                    continue
                line = line.sort_values(x)
                label = value_text(df, colour_cols + style_cols, ckey + skey, cases, pretty, unit_of)
                handle, = ax.plot(line[x].to_numpy(float), line[y].to_numpy(float), LINESTYLES[si % len(LINESTYLES)],
                                  marker=MARKERS[(si if style_cols else ci) % len(MARKERS)], markersize=4,
                                  color=PALETTE[ci % len(PALETTE)], label=label)
                shown.setdefault(label, handle)
        if col:
            ax.set_title(value_text(df, col, panel, cases, pretty, unit_of), fontsize=9)
        ax.grid(True, alpha=0.3)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel(describe(df, x, pretty, with_unit, unit_of))
    for ax in axes[:, 0]:
        ax.set_ylabel(describe(df, y, pretty, with_unit, unit_of))
    # room below for the shared legend (matplotlib 3.6 has no "outside" legends)
    bottom = (0.35 + 0.22 * legend_rows) / height if lines else 0
    fig.tight_layout(rect=(0, bottom, 1, 1 - 0.45 / height))
    if lines:
        fig.legend(shown.values(), shown.keys(), loc="lower center", ncol=min(3, len(shown)), fontsize=8,
                   title=failed_note(df), title_fontsize=8, frameon=False)
    else:
        axes.flat[0].text(0.01, 0.99, failed_note(df), transform=axes.flat[0].transAxes, va="top", fontsize=8)
    line_keys = [c + s for c in colour_keys for s in style_keys]
    title = options.title or f"{df.attrs['study'].get('name', stem)}: {label_text(df, y, pretty, unit_of)} vs {label_text(df, x, pretty, unit_of)}"
    fig.suptitle(title, fontsize=10)
    name = f"{stem}-{y.replace('.', '_')}-vs-{x.replace('.', '_')}"
    return [save(fig, out_dir, name, f"{y} vs {x} of {path}: {failed_note(df)}; {len(panels)} panels x {len(line_keys)} lines")]
