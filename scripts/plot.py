#!/usr/bin/python3
"""Plot a sweep results file (HDF5) as PNG; `sweep plot` runs this script.

    plot.py OUT.h5 [--kind nrmm|impact|dlc|series|sensitivity] [-o DIR] [--run-id N[,N...]] [--series NAME]
    plot.py OUT.h5 --x PARAM --y OUTPUT [--hue PARAM] [--col PARAM] [-o DIR]
    common: [--format png|pdf|svg] [--title TEXT]

  nrmm    obstacle: heat maps of CLRMIN and FOOMAX over height x approach angle, one panel per width
  impact  train: peak impacted-coupler force vs impact speed, one line per consist (x impacted end)
  dlc     dymol: dynamic load coefficient vs speed, one line per crossing geometry
  series  any model: the /series history NAME of one or several runs (overlaid), against the
          model's time or distance; several values a step (cars, couplers) are separate lines
  --x/--y any study: an output against a parameter, a line per --hue value (and per value of every
          other swept parameter: never averaged), a panel per --col value
  sensitivity  any model: the Sobol' or Morris indices `sweep analyze` wrote (plot_sensitivity.py)

Without --kind the kind follows the file's model. PNGs go to DIR (default: next to the results
file); the paths written are printed, one a line. Bad input: `sweep: ...` on stderr, exit 2.
Uses Debian's /usr/bin/python3 with python3-matplotlib, python3-h5py and python3-pandas.
"""
import argparse
import math
import os
import sys
import traceback

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_xy  # noqa: E402
import plot_sensitivity  # noqa: E402
import sweep_results  # noqa: E402

KINDS = {"nrmm": "obstacle", "impact": "train", "dlc": "dymol", "series": None, "sensitivity": None}
DEFAULT_KIND = {model: kind for kind, model in KINDS.items() if model}
# The model's own abscissa for a history, in order of preference (time first, then distance).
X_SERIES = ["time_s", "print_time_s", "distance_in", "cg_x_in"]
DPI = 110
FORMATS = ("png", "pdf", "svg")
FORMAT = "png"  # set from --format


matplotlib = plt = None  # imported by use_matplotlib() once the input is known good: it takes a second


def use_matplotlib():
    global matplotlib, plt
    if plt is None:
        import matplotlib as mpl
        mpl.use("Agg")
        import matplotlib.colors  # noqa: F401  (the submodules used below)
        import matplotlib.pyplot
        import matplotlib.ticker  # noqa: F401
        matplotlib, plt = mpl, matplotlib.pyplot


class PlotError(Exception):
    """Bad input: printed as `sweep: MESSAGE`, exit 2."""


# ---- labels -------------------------------------------------------------------------------------

def unit_of(df, column):
    return df.attrs["units"].get(column, "")


def with_unit(text, unit):
    """An axis label with its unit; "1" (dimensionless) shows as "–"."""
    return f"{text} ({'–' if unit == '1' else unit})" if unit else text


def pretty(column, unit=""):
    """`crossing.ramp_rise_in` -> `ramp rise`: the last path step, without its unit suffix."""
    name = column.split(".")[-1]
    if unit:
        suffix = "_" + unit.replace("/", "_per_").replace("^", "")
        if name.endswith(suffix):
            name = name[: -len(suffix)]
    return name.replace("_", " ")


def number(value):
    if isinstance(value, (bool, np.bool_)):  # swept booleans are stored as booleans
        return "yes" if value else "no"
    if isinstance(value, (float, np.floating)):
        return f"{value:g}"
    if isinstance(value, str) and value[:1] in ("[", "{"):  # a list- or object-valued axis: a short digest
        return plot_xy.short_value(value)
    return {"true": "yes", "false": "no"}.get(value, str(value))


STATUS_NAMES = sweep_results.STATUS_NAMES


def failed_note(df):
    """What was left out: failed, flagged (completed, numbers not reliable) and not-run runs."""
    counts = df["status"].value_counts()
    parts = [f"{int(counts[code])} {STATUS_NAMES[code]}" for code in (1, 3, 2) if counts.get(code, 0)]
    if not parts:
        return "no failed or flagged runs"
    total = sum(int(counts.get(code, 0)) for code in (1, 2, 3))
    return ", ".join(parts) + f" run{'s' * (total != 1)} left out"


def save(fig, out_dir, name, description):
    """Writes the figure in FORMAT; `description` (what, from which file, failures) goes into its
    metadata (PNG tEXt, SVG <desc>, PDF Subject)."""
    stem = name[:-4] if name.endswith(".png") else name
    path = os.path.join(out_dir, f"{stem}.{FORMAT}")
    metadata = {"png": {"Title": stem, "Description": description, "Software": "sweep scripts/plot.py"},
                "svg": {"Title": stem, "Description": description, "Creator": "sweep scripts/plot.py"},
                "pdf": {"Title": stem, "Subject": description, "Creator": "sweep scripts/plot.py"}}[FORMAT]
    fig.savefig(path, dpi=DPI, metadata=metadata)
    plt.close(fig)
    print(path)
    return path


# ---- the results file ---------------------------------------------------------------------------

def output_dir(args):
    out_dir = args.output_dir or os.path.dirname(os.path.abspath(args.results))
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        raise PlotError(f"{out_dir}: cannot create the output folder ({e.strerror})") from None
    return out_dir


def open_results(path):
    open_results_file(path)
    return sweep_results.load(path)


def open_results_file(path):
    if os.path.isdir(path):
        raise PlotError(f"{path}: is a folder, not a results file (a journal of a study still running? see sweep info)")
    if os.path.isfile(path) and not h5py.is_hdf5(path):
        raise PlotError(f"{path}: not an HDF5 file (expected a sweep results file, OUT.h5)")
    try:
        with h5py.File(path, "r") as f:
            if sweep_results._text(f.attrs.get("format", "")) != "sweep-results":
                raise PlotError(f"{path}: not a sweep results file (expected the attribute format = \"sweep-results\")")
    except OSError as e:
        reason = "no such file" if not os.path.exists(path) else str(e).split("(")[0].strip()
        raise PlotError(f"{path}: cannot open the results file ({reason})") from None


def require(df, path, kind, columns):
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise PlotError(f"{path}: --kind {kind} needs the column{'s' * (len(missing) > 1)} {', '.join(missing)} "
                        f"(this study sweeps {', '.join(parameters(df)) or 'nothing'}; see sweep info)")


def parameters(df):
    """The swept columns in the study's axis order (first axis first)."""
    names = []
    for index, axis in enumerate(df.attrs["study"].get("axes", [])):
        if "param" in axis:
            names.append(axis["param"])
        elif "zip" in axis:
            names.extend(axis["zip"])
        elif "cases" in axis:
            names.append(axis.get("name", "case" if index == 0 else f"case_{index}"))
        elif "sample" in axis:
            names.extend(axis["sample"].get("params", {}))
    return [c for c in names if c in df.columns]


def case_labels(df, column):
    """Legend text for each value of a `cases` axis column: its labels, else a digest of the case."""
    if column + "_label" in df.columns:
        pairs = df[[column, column + "_label"]].drop_duplicates()
        return {int(k): v for k, v in zip(pairs[column], pairs[column + "_label"])}
    study = df.attrs["study"]
    for index, axis in enumerate(study.get("axes", [])):
        if "cases" in axis and axis.get("name", "case" if index == 0 else f"case_{index}") == column:
            return {i: describe_case(case) for i, case in enumerate(axis["cases"])}
    return {}


def describe_case(case):
    """{"consist": [a, a, a, b], "impacted_car": 4} -> "3×a + b, impacted car 4"."""
    parts = []
    for key, value in case.items():
        if isinstance(value, list) and all(isinstance(v, str) for v in value):
            parts.append(plot_xy.names_digest(value))
        else:
            parts.append(f"{key.replace('_', ' ')} {value}")
    return ", ".join(parts)


def group_text(df, columns, values, cases):
    parts = []
    for column, value in zip(columns, values):
        if column in cases:
            parts.append(cases[column].get(int(value), f"{column} {value}"))
        else:
            unit = unit_of(df, column)
            separator = ": " if number(value) in ("yes", "no") else " "
            shown = f" {unit}" if unit not in ("", "1") else ""
            parts.append(f"{pretty(column, unit)}{separator}{number(value)}{shown}")
    return ", ".join(parts)


# ---- nrmm: obstacle table heat maps --------------------------------------------------------------

def cell_text(value):
    """Table cells: about four significant digits in at most six characters."""
    return f"{value:.0f}" if abs(value) >= 100 else f"{value:.1f}" if abs(value) >= 10 else f"{value:.2f}"


def table_grid(rows, height, angle, heights, angles, column):
    """(values, why) over heights x angles; NaN and the status name ("failed", "flagged", "not run")
    where a run is not a clean one, "" elsewhere."""
    grid = np.full((len(heights), len(angles)), np.nan)
    why = np.full(grid.shape, "", dtype=object)
    for h, a, status, v in zip(rows[height], rows[angle], rows["status"], rows[column]):
        i, j = heights.index(h), angles.index(a)
        why[i, j] = "" if status == 0 else STATUS_NAMES.get(int(status), "failed")
        grid[i, j] = v if status == 0 else np.nan
    return grid, why


def plot_nrmm(df, path, out_dir, stem):
    use_matplotlib()
    height, angle, width = "obstacle.height_in", "obstacle.approach_angle_deg", "obstacle.width_in"
    require(df, path, "nrmm", [height, angle, "clrmin_in", "foomax_lb"])
    failed = int((df["status"] != 0).sum())
    widths = sorted(df[width].unique()) if width in df.columns else [None]
    heights, angles = sorted(df[height].unique()), sorted(df[angle].unique())
    written = []
    for column, title in (("clrmin_in", "CLRMIN, minimum clearance (negative: the vehicle hangs up)"),
                          ("foomax_lb", "FOOMAX, largest tractive force needed to cross")):
        ok = df[df["status"] == 0][column].to_numpy(dtype=float)
        ok = ok[np.isfinite(ok)]
        vmin, vmax = (ok.min(), ok.max()) if ok.size else (0.0, 1.0)
        vmin, vmax = (vmin - 1, vmax + 1) if vmin == vmax else (vmin, vmax)
        if column == "clrmin_in" and vmin < 0 < vmax:
            # clearance changes meaning at 0: red interferes, blue clears
            norm, cmap = matplotlib.colors.TwoSlopeNorm(0.0, vmin, vmax), plt.get_cmap("RdBu")
        else:
            norm, cmap = matplotlib.colors.Normalize(vmin, vmax), plt.get_cmap("YlOrRd")
        panel_w = max(3.0, 0.62 * len(angles) + 0.9)
        fig, axes = plt.subplots(1, len(widths), figsize=(panel_w * len(widths) + 1.3, 0.55 * len(heights) + 2.6),
                                 squeeze=False, sharey=True, constrained_layout=True)
        for ax, w in zip(axes[0], widths):
            grid, bad = table_grid(df if w is None else df[df[width] == w], height, angle, heights, angles, column)
            image = ax.imshow(np.ma.masked_invalid(grid), origin="lower", aspect="auto", cmap=cmap, norm=norm)
            for i in range(len(heights)):
                for j in range(len(angles)):
                    if bad[i, j]:
                        ax.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, hatch="xxx", color="0.55"))
                        ax.text(j, i, bad[i, j], ha="center", va="center", fontsize=7,
                                bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="none"))
                    elif np.isfinite(grid[i, j]):
                        r, g, b, _ = cmap(norm(grid[i, j]))
                        dark = 0.299 * r + 0.587 * g + 0.114 * b < 0.5
                        ax.text(j, i, cell_text(grid[i, j]), ha="center", va="center", fontsize=7.5,
                                color="white" if dark else "black")
            ax.set_xticks(range(len(angles)), [number(a) for a in angles])
            ax.set_yticks(range(len(heights)), [number(h) for h in heights])
            ax.set_xlabel(with_unit("approach angle", unit_of(df, angle)))
            if w is not None:
                ax.set_title(f"width {number(w)} {unit_of(df, width)}".strip(), fontsize=10)
        axes[0][0].set_ylabel(with_unit("obstacle height", unit_of(df, height)))
        bar = fig.colorbar(image, ax=axes[0].tolist(), label=with_unit(column, unit_of(df, column)), shrink=0.95, pad=0.02)
        if isinstance(norm, matplotlib.colors.TwoSlopeNorm):  # ticks on both halves, whatever their lengths
            locator = matplotlib.ticker.MaxNLocator(4)
            ticks = [t for t in locator.tick_values(vmin, 0.0) if vmin <= t < 0] + \
                    [t for t in locator.tick_values(0.0, vmax) if 0 <= t <= vmax]
            bar.set_ticks(ticks)
            bar.ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
        fig.suptitle(f"{df.attrs['study'].get('name', stem)}: {title}\n{failed_note(df)}"
                     + ("; their cells hatched" if failed else ""), fontsize=10)
        written.append(save(fig, out_dir, f"{stem}-{column.split('_')[0]}.png",
                            f"nrmm {column} of {path}: {failed_note(df)}"))
    return written


# ---- impact and dlc: an output against speed, one line per group ---------------------------------

def lines_by_group(df, x, y_values, groups, cases):
    """[(label, group values, xs, ys)] for each combination of the group columns, ok runs only."""
    ok = df[df["status"] == 0].assign(_y=y_values[df["status"] == 0])
    out = []
    keyed = ok.groupby(groups if len(groups) > 1 else groups[0], sort=True) if groups else [((), ok)]
    for key, part in keyed:
        key = key if isinstance(key, tuple) else (key,)
        part = part.sort_values(x)
        out.append((group_text(df, groups, key, cases), key, part[x].to_numpy(float), part["_y"].to_numpy(float)))
    return out


def merge_coincident(lines, tolerance):
    """Curves that agree within `tolerance` wherever both have a point become one curve through
    all their points: [(xs, ys, [keys])] in first-seen order. A failed run leaves a gap, not a
    separate curve."""
    merged = []  # [{x: y}, [keys]]
    for _, key, xs, ys in lines:
        points = {x: y for x, y in zip(xs, ys) if np.isfinite(y)}
        for m in merged:
            common = m[0].keys() & points.keys()
            if common and all(abs(m[0][x] - points[x]) <= tolerance for x in common):
                m[0].update(points)
                m[1].append(key)
                break
        else:
            merged.append([points, [key]])
    out = []
    for points, keys in merged:
        xs = np.array(sorted(points))
        out.append((xs, np.array([points[x] for x in xs]), keys))
    return out


def plot_impact(df, path, out_dir, stem):
    use_matplotlib()
    speed, force = "impact_speed_mph", "impacted_coupler_peak_buff_force_kips"
    require(df, path, "impact", [speed, force])
    failed = int((df["status"] != 0).sum())
    groups = [c for c in parameters(df) if c != speed]
    cases = {c: case_labels(df, c) for c in groups if case_labels(df, c)}
    consist = [c for c in groups if c in cases]
    others = [c for c in groups if c not in cases]
    # compressive force is negative in the model (buff); its magnitude reads as "how hard"
    lines = lines_by_group(df, speed, -df[force].to_numpy(float), consist + others, cases)
    # Several consists (and IC = 0/1 when the impacted car is the last) give the same peak: one
    # line for them, its legend naming them all, instead of lines hidden under each other.
    finite = np.concatenate([ys[np.isfinite(ys)] for *_, ys in lines]) if lines else np.array([0.0])
    tolerance = 1e-3 * max(np.ptp(finite), 1e-12)
    merged = merge_coincident(lines, tolerance)
    fig, ax = plt.subplots(figsize=(9, 5.8), constrained_layout=True)
    markers = ["o", "s", "^", "D", "v", "P", "X", "*"]
    for n, (xs, ys, keys) in enumerate(merged):
        by_consist = {}
        for key in keys:
            by_consist.setdefault(key[: len(consist)], []).append(key[len(consist):])
        label = []
        for ckey, okeys in by_consist.items():
            text = group_text(df, consist, ckey, cases)
            if len(others) == 1:  # "impacted end coupled: no, yes"
                unit = unit_of(df, others[0])
                shown = f" {unit}" if unit not in ("", "1") else ""
                variants = f"{pretty(others[0], unit)}: {', '.join(number(o[0]) for o in okeys)}{shown}"
                text = f"{text} ({variants})" if text else variants
            elif others:
                variants = " or ".join(group_text(df, others, o, cases) for o in okeys)
                text = f"{text} ({variants})" if text else variants
            label.append(text)
        ax.plot(xs, ys, "-", marker=markers[n % len(markers)], markersize=4, color=f"C{n % 10}", label="\n".join(label))
    ax.set_xlabel(with_unit("impact speed", unit_of(df, speed)))
    # the model stores buff (compressive) forces as negative numbers; the plot shows their magnitude
    ax.set_ylabel(with_unit("|peak buff force| at the impacted coupler (stored < 0: compression)", unit_of(df, force)))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", title_fontsize=8,
              title=f"{failed_note(df)}; curves within 0.1 % of the force range drawn once")
    ax.set_title(f"{df.attrs['study'].get('name', stem)}: impacted-coupler force vs impact speed")
    curves = " | ".join(h.get_label().replace("\n", " & ") for h in ax.get_lines())
    return [save(fig, out_dir, f"{stem}-impact.png", f"impact of {path}: {failed_note(df)}; {len(merged)} curves: {curves}")]


def plot_dlc(df, path, out_dir, stem):
    use_matplotlib()
    speed = "speed_mph"
    coefficients = [c for c in df.columns if c.startswith("load_coefficient_")]
    require(df, path, "dlc", [speed] + (coefficients or ["load_coefficient_<wheel>"]))
    failed = int((df["status"] != 0).sum())
    wheels = ", ".join(c[len("load_coefficient_"):].upper() for c in coefficients)
    dlc = df[coefficients].to_numpy(float).max(axis=1)
    geometry = [c for c in parameters(df) if c != speed]
    cases = {c: case_labels(df, c) for c in geometry if case_labels(df, c)}
    # small multiples when one panel would hold too many lines: the last geometry axis varies
    # within a panel, the others across panels (first axis down the rows, second across)
    counts = [df[c].nunique() for c in geometry]
    in_panel = geometry[-1:] if math.prod(counts) > 8 else geometry
    across = [c for c in geometry if c not in in_panel]
    panel_keys = sorted(df[across].drop_duplicates().itertuples(index=False, name=None)) if across else [()]
    if len(across) == 2:
        rows, cols = counts[0], counts[1]
    else:
        cols = math.ceil(math.sqrt(len(panel_keys)))
        rows = math.ceil(len(panel_keys) / cols)
    height = max(2.3 * rows + 1.4, 5.5)
    width = max(min(3.1 * cols + 1.0, 16), 8.0)
    fig, axes = plt.subplots(rows, cols, figsize=(width, height), squeeze=False, sharex=True, sharey=True)
    colours = plt.cm.viridis(np.linspace(0.0, 0.85, max(df[in_panel].drop_duplicates().shape[0], 1)))
    line_keys = sorted(df[in_panel].drop_duplicates().itertuples(index=False, name=None)) if in_panel else [()]
    for n, key in enumerate(panel_keys):
        ax = axes.flat[n]
        part = df
        for c, v in zip(across, key):
            part = part[part[c] == v]
        for label, lkey, xs, ys in lines_by_group(part, speed, dlc[part.index], in_panel, cases):
            ax.plot(xs, ys, "-o", markersize=3, color=colours[line_keys.index(lkey)], label=label)
        if across:
            ax.set_title(group_text(df, across, key, cases), fontsize=8)
        ax.grid(True, alpha=0.3)
    for ax in axes.flat[len(panel_keys):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel(with_unit("speed", unit_of(df, speed)))
    for ax in axes[:, 0]:
        ax.set_ylabel(with_unit("dynamic load coefficient", unit_of(df, coefficients[0])))
    handles, labels = axes.flat[0].get_legend_handles_labels()
    seen = {lab: h for lab, h in zip(labels, handles) if lab}
    for ax in axes.flat[1 : len(panel_keys)]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab:
                seen.setdefault(lab, h)
    # room below for the shared legend and above for the title (matplotlib 3.6: no "outside" legends)
    legend_rows = math.ceil(len(seen) / 6) if seen else 0
    bottom, top = (0.4 + 0.2 * legend_rows) / height, 1 - 0.6 / height
    fig.tight_layout(rect=(0, bottom, 1, top))
    if seen:
        fig.legend(seen.values(), seen.keys(), loc="lower center", ncol=min(len(seen), 6), fontsize=8,
                   title=failed_note(df), title_fontsize=8, frameon=False)
    fig.suptitle(f"{df.attrs['study'].get('name', stem)}: dynamic load coefficient vs speed\n"
                 f"(peak / static wheel load, largest of wheels {wheels})", fontsize=10)
    shape = f"{len(panel_keys)} panels x {len(line_keys)} lines"
    return [save(fig, out_dir, f"{stem}-dlc.png", f"dlc of {path}: {failed_note(df)}; {shape}")]


# ---- series: one run's history -------------------------------------------------------------------

def series_names(path):
    with h5py.File(path, "r") as f:
        return sorted(f["series"].keys()) if "series" in f else []


def series_attr(path, name, key):
    with h5py.File(path, "r") as f:
        group = f[f"series/{name}"]
        for obj in (group, group["values"]):
            if key in obj.attrs:
                return sweep_results._text(obj.attrs[key])
    return ""


def plot_series(df, path, out_dir, stem, name, run_ids):
    stored = series_names(path)
    if not name:
        raise PlotError(f"{path}: --kind series needs --series NAME (stored: {', '.join(stored) or 'none; run with outputs.series = true'})")
    if not run_ids:
        ok = df[df["status"] == 0]
        if ok.empty:
            raise PlotError(f"{path}: no ok run to plot ({failed_note(df)}; see sweep info --failures)")
        run_ids = [int(ok["run_id"].iloc[0])]
    if len(run_ids) > 1:
        return [plot_several_series(df, path, out_dir, stem, name, run_ids)]
    run_id = run_ids[0]
    try:
        y = np.asarray(sweep_results.series(path, name, run_id), dtype=float)
    except KeyError as e:
        raise PlotError(e.args[0]) from None
    row = df[df["run_id"] == run_id].iloc[0]
    if row["status"] != 0:
        raise PlotError(f"{path}: run {run_id} failed ({row.get('failure', '')}); it has no history to plot")
    if y.size == 0:
        raise PlotError(f"{path}: run {run_id} stored no values of series '{name}'")
    x_name = next((s for s in X_SERIES if s in stored and s != name), None)
    x = np.asarray(sweep_results.series(path, x_name, run_id), dtype=float) if x_name else np.array([])
    per_step = y.size // x.size if x.size and y.size % x.size == 0 else 0
    if not per_step:
        x_name, x, per_step = None, np.arange(y.size, dtype=float), 1
    y = y.reshape(x.size, per_step)  # print-major: several values (cars, couplers) per step
    use_matplotlib()
    fig, ax = plt.subplots(figsize=(9, 5), constrained_layout=True)
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, per_step)) if per_step > 1 else ["C0"]
    description = series_attr(path, name, "description")
    for k in range(per_step):
        ax.plot(x, y[:, k], color=colours[k], linewidth=1.2, label=f"i = {k + 1}" if per_step > 1 else description)
    if per_step > 1 or description:
        ax.legend(fontsize=8, title=description if per_step > 1 else None, title_fontsize=8, ncol=math.ceil(per_step / 10))
    ax.set_xlabel(with_unit(x_name, series_attr(path, x_name, "units")) if x_name else "sample index")
    ax.set_ylabel(with_unit(name, series_attr(path, name, "units")))
    ax.grid(True, alpha=0.3)
    params = [c for c in parameters(df)]
    cases = {c: case_labels(df, c) for c in params if case_labels(df, c)}
    where = group_text(df, params, [row[c] for c in params], cases)
    ax.set_title(f"{df.attrs['study'].get('name', stem)}: run {run_id}" + (f"\n{where}" if where else ""), fontsize=10)
    return [save(fig, out_dir, f"{stem}-{name}-run{run_id}.png", f"series {name} of run {run_id} of {path}")]


def history(df, path, name, run_id, stored):
    """(x name, x, y reshaped to steps x values-a-step) of one clean run."""
    try:
        y = np.asarray(sweep_results.series(path, name, run_id), dtype=float)
    except KeyError as e:
        raise PlotError(e.args[0]) from None
    row = df[df["run_id"] == run_id].iloc[0]
    if row["status"] != 0:
        raise PlotError(f"{path}: run {run_id} is {STATUS_NAMES.get(int(row['status']), 'failed')} ({row.get('failure', '')}); "
                        "leave it out of --run-id")
    x_name = next((s for s in X_SERIES if s in stored and s != name), None)
    x = np.asarray(sweep_results.series(path, x_name, run_id), dtype=float) if x_name else np.array([])
    per_step = y.size // x.size if x.size and y.size % x.size == 0 else 0
    if not per_step:
        x_name, x, per_step = None, np.arange(y.size, dtype=float), 1
    return x_name, x, y.reshape(x.size, per_step), row


def plot_several_series(df, path, out_dir, stem, name, run_ids):
    """Several runs' histories overlaid: a colour a run, a line style a value of the step."""
    stored = series_names(path)
    use_matplotlib()
    fig, ax = plt.subplots(figsize=(9, 5), constrained_layout=True)
    params = parameters(df)
    cases = {c: case_labels(df, c) for c in params if case_labels(df, c)}
    styles = ["-", "--", ":", "-."]
    x_name = None
    for n, run_id in enumerate(run_ids):
        if not (df["run_id"] == run_id).any():
            raise PlotError(f"{path}: no run_id {run_id} in this file")
        x_name, x, y, row = history(df, path, name, run_id, stored)
        where = group_text(df, params, [row[c] for c in params], cases)
        for k in range(y.shape[1]):
            label = f"run {run_id}" + (f" ({where})" if where else "") + (f", i = {k + 1}" if y.shape[1] > 1 else "")
            ax.plot(x, y[:, k], styles[k % len(styles)], color=plot_xy.PALETTE[n % len(plot_xy.PALETTE)], linewidth=1.2, label=label)
    ax.legend(fontsize=7, ncol=1 if len(ax.get_lines()) <= 10 else 2)
    ax.set_xlabel(with_unit(x_name, series_attr(path, x_name, "units")) if x_name else "sample index")
    ax.set_ylabel(with_unit(series_attr(path, name, "description") or name, series_attr(path, name, "units")))
    ax.grid(True, alpha=0.3)
    ax.set_title(f"{df.attrs['study'].get('name', stem)}: {name}, runs {', '.join(map(str, run_ids))}", fontsize=10)
    return save(fig, out_dir, f"{stem}-{name}-runs{'-'.join(map(str, run_ids))}.png",
                f"series {name} of runs {', '.join(map(str, run_ids))} of {path}")


def require_clean_runs(df, path):
    if not (df["status"] == 0).any():
        raise PlotError(f"{path}: no clean run to plot ({failed_note(df)}; see sweep info --failures)")


# ---- command line --------------------------------------------------------------------------------

class Parser(argparse.ArgumentParser):
    def error(self, message):
        raise PlotError(f"plot: {message}")


def main(argv):
    parser = Parser(prog="sweep plot", description=__doc__.split("\n\n")[0])
    parser.add_argument("results")
    parser.add_argument("--kind")
    parser.add_argument("-o", "--output-dir")
    parser.add_argument("--run-id")
    parser.add_argument("--series")
    parser.add_argument("--x")
    parser.add_argument("--y")
    parser.add_argument("--hue")
    parser.add_argument("--col")
    parser.add_argument("--format", default="png")
    parser.add_argument("--title")
    args = parser.parse_args(argv)
    global FORMAT
    if args.format not in FORMATS:
        raise PlotError(f"--format: unknown format \"{args.format}\" (expected png, pdf or svg)")
    FORMAT = args.format
    try:
        run_ids = [int(r) for r in args.run_id.split(",")] if args.run_id else []
    except ValueError:
        raise PlotError(f"--run-id: expected run ids separated by commas, got \"{args.run_id}\"") from None
    if (args.x is None) != (args.y is None):
        raise PlotError("--x and --y go together: --x PARAM --y OUTPUT")
    if args.x is not None and args.kind is not None:
        raise PlotError("--x/--y draw their own plot: leave out --kind")
    if args.x is None and (args.hue or args.col):
        raise PlotError("--hue and --col need --x PARAM --y OUTPUT")
    if args.kind is not None and args.kind not in KINDS:
        raise PlotError(f"--kind: unknown plot kind \"{args.kind}\" (expected nrmm, impact, dlc, series or sensitivity)")
    if args.kind == "sensitivity":  # reads /analysis only: no table of the runs
        open_results_file(args.results)
        out_dir = output_dir(args)
        plot_sensitivity.plot(args.results, out_dir, os.path.splitext(os.path.basename(args.results))[0], PlotError)
        return 0
    df = open_results(args.results)
    model = df.attrs["model"]
    if args.x is not None:
        return plot_any(df, args)
    kind = args.kind or DEFAULT_KIND.get(model)
    if kind is None:
        raise PlotError(f"{args.results}: no default plot for model {model} (use --kind series --series NAME)")
    if KINDS[kind] and KINDS[kind] != model:
        raise PlotError(f"{args.results}: --kind {kind} plots {KINDS[kind]} results; this file is from model {model}")
    out_dir = output_dir(args)
    stem = os.path.splitext(os.path.basename(args.results))[0]
    if kind != "series":
        require_clean_runs(df, args.results)
    if kind == "nrmm":
        plot_nrmm(df, args.results, out_dir, stem)
    elif kind == "impact":
        plot_impact(df, args.results, out_dir, stem)
    elif kind == "dlc":
        plot_dlc(df, args.results, out_dir, stem)
    else:
        plot_series(df, args.results, out_dir, stem, args.series, run_ids)
    return 0


def plot_any(df, args):
    use_matplotlib()
    helpers = (plt, save, parameters, case_labels, pretty, with_unit, unit_of, failed_note, PlotError)
    stem = os.path.splitext(os.path.basename(args.results))[0]
    plot_xy.plot_xy(df, args.results, output_dir(args), stem, args, helpers)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except PlotError as e:
        print(f"sweep: {e}", file=sys.stderr)
        sys.exit(2)
    except Exception as e:  # a bug or an unexpected file: keep the trace, but not exit 1 ("some runs failed")
        traceback.print_exc()
        print(f"sweep: plot.py failed on {sys.argv[1:]}: {e}", file=sys.stderr)
        sys.exit(2)
