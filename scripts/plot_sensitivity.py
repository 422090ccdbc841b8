"""`sweep plot --kind sensitivity`: the indices `sweep analyze` wrote under /analysis, as bars with
their bootstrap intervals. One PNG per analysed output:

  sobol   S1 and ST per input, side by side (S2, when designed, is not drawn: see sweep analyze)
  morris  mu* per input with its interval, and sigma against mu* (Morris' own chart)

Reads only /analysis and the inputs' units: a results file of any size plots in constant memory.
"""
import os

import h5py
import numpy as np


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def analyses(path):
    """[(method, output, {dataset: array}, {attr: value})] of the file's /analysis, sorted."""
    found = []
    with h5py.File(path, "r") as f:
        if "analysis" not in f:
            return found
        for method in sorted(f["analysis"]):
            for output in sorted(f["analysis"][method]):
                g = f["analysis"][method][output]
                data = {name: g[name][()] for name in g}
                data["input"] = [_text(s) for s in data["input"]]
                found.append((method, output, data, {k: _text(v) if isinstance(v, bytes) else v for k, v in g.attrs.items()}))
    return found


def short_names(names):
    """Labels that stay apart: the first path step and the shortest tail no other input shares,
    `pavement.stiffness_lb_per_in`, `vehicle.supports[0].load_lb`, `x1`."""
    parts = [n.split(".") for n in names]

    def label(p, k):
        return ".".join(p[-k:]) if k >= len(p) - 1 else p[0] + "." + ".".join(p[-k:])

    out = []
    for p in parts:
        k = 1
        while k < len(p) and sum(label(q, k) == label(p, k) for q in parts) > 1:
            k += 1
        out.append(label(p, k))
    return out


def _errors(data, name):
    est = np.asarray(data[name], dtype=float)
    return est, np.vstack([est - data[name + "_low"], data[name + "_high"] - est]).clip(min=0.0)


def _subtitle(attrs):
    dropped = int(attrs.get("blocks_dropped", 0))
    conf = float(attrs.get("confidence", 0.95))
    reps = int(attrs.get("bootstrap_replicates", 0))
    what = f"{int(attrs.get('sample_size', 0))} blocks ({int(attrs.get('runs_used', 0))} runs)"
    what += f", {dropped} dropped" if dropped else ""
    return what + (f"; {conf:.0%} bootstrap intervals ({reps} replicates)" if reps else "; no intervals (--bootstrap 0)")


def plot_one(plt, method, output, data, attrs, out_dir, stem, source):
    names = data["input"]
    x = np.arange(len(names))
    if method == "sobol":
        fig, ax = plt.subplots(figsize=(max(5.0, 1.1 * len(names) + 2.0), 4.2))
        for offset, name, label in ((-0.2, "S1", "first order S1"), (0.2, "ST", "total ST")):
            est, err = _errors(data, name)
            ax.bar(x + offset, est, 0.4, yerr=err, capsize=3, label=label)
        ax.set_ylabel("Sobol' index")
        ax.axhline(0.0, color="black", linewidth=0.6)
        ax.legend()
        axes = [ax]
    else:
        fig, axes = plt.subplots(1, 2, figsize=(max(9.0, 1.1 * len(names) + 6.0), 4.2))
        est, err = _errors(data, "mu_star")
        axes[0].bar(x, est, 0.6, yerr=err, capsize=3)
        axes[0].set_ylabel("μ* (mean |elementary effect|, unit-cube scale)")
        axes[1].scatter(data["mu_star"], data["sigma"])
        for name, m, s in zip(short_names(names), data["mu_star"], data["sigma"]):
            axes[1].annotate(name, (m, s), textcoords="offset points", xytext=(4, 4), fontsize=8)
        axes[1].set_xlabel("μ*")
        axes[1].set_ylabel("σ (interaction or non-linearity)")
    axes[0].set_xticks(x)
    axes[0].set_xticklabels(short_names(names), rotation=30, ha="right")
    fig.suptitle(f"{'Sobol' if method == 'sobol' else 'Morris'}' sensitivity of {output}", fontsize=11)
    axes[0].set_title(_subtitle(attrs), fontsize=8)
    fig.tight_layout()
    name = f"{stem}-sensitivity-{method}-{output}.png"
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=110, metadata={"Title": os.path.splitext(name)[0], "Software": "sweep scripts/plot.py",
                                         "Description": f"{method} indices of {output} from {source}: {_subtitle(attrs)}"})
    plt.close(fig)
    print(path)
    return path


def plot(path, out_dir, stem, error):
    found = analyses(path)
    if not found:
        raise error(f"{path}: --kind sensitivity needs indices under /analysis (run sweep analyze sobol|morris {path} --output NAME first)")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return [plot_one(plt, m, o, d, a, out_dir, stem, os.path.basename(path)) for m, o, d, a in found]
