#!/usr/bin/python3
"""What OBS78B's STEP rule hides: a dense height sweep of the M151 over 68 deg obstacles, FOOMAX and
CLRMIN with the listing's STEP (sampling "legacy") against sampling "refined" (STEP 1/32 in), and
the legacy STEP itself. Writes models/obstacle/doc/step_artefacts.png and prints the worst ratios.

    scripts/obstacle_step_artefacts.py [build/sweep]

Runs the sweep binary on a study it writes to a temporary folder; needs matplotlib, h5py, pandas
(Debian's /usr/bin/python3).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_results  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HEIGHTS = [round(1.0 + 0.25 * k, 2) for k in range(157)]  # 1 to 40 in
ANGLES = [112.0, 248.0]  # 68 deg mound and ditch faces
WIDTH = 141.6


def run(sweep, work, sampling, tolerance):
    study = {"name": f"m151-dense-{sampling}", "model": "obstacle",
             "base": {"vehicle": {"$ref": "m151.json"},
                      "obstacle": {"width_in": WIDTH},
                      "options": {"tolerance": tolerance, "sampling": sampling}},
             "axes": [{"param": "obstacle.approach_angle_deg", "values": ANGLES},
                      {"param": "obstacle.height_in", "values": HEIGHTS}],
             "outputs": {"series": False}}
    path = os.path.join(work, f"{sampling}.json")
    with open(path, "w") as f:
        json.dump(study, f)
    out = os.path.join(work, f"{sampling}.h5")
    r = subprocess.run([sweep, "run", path, "-o", out, "-q", "--force"], check=False, capture_output=True, text=True)
    if not os.path.exists(out):
        sys.exit(f"sweep run {path} wrote no results:\n{r.stderr}")
    return sweep_results.load(out)


def main():
    sweep = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "sweep")
    with tempfile.TemporaryDirectory() as work:
        shutil.copy(os.path.join(ROOT, "configs", "vehicles", "m151.json"), work)
        legacy = run(sweep, work, "legacy", "legacy")
        refined = run(sweep, work, "refined", "tight")
    fig, axes = plt.subplots(3, 1, figsize=(8, 10), sharex=True)
    for angle, style in zip(ANGLES, ["-", "--"]):
        name = "mound" if angle < 180 else "ditch"
        l = legacy[legacy["obstacle.approach_angle_deg"] == angle]
        r = refined[refined["obstacle.approach_angle_deg"] == angle]
        h = l["obstacle.height_in"]
        axes[0].plot(h, l["foomax_lb"], "C0" + style, label=f"legacy STEP, {name}")
        axes[0].plot(r["obstacle.height_in"], r["foomax_lb"], "C1" + style, label=f"refined (1/32 in), {name}")
        axes[1].plot(h, l["clrmin_in"], "C0" + style, label=f"legacy, {name}")
        axes[1].plot(r["obstacle.height_in"], r["clrmin_in"], "C1" + style, label=f"refined, {name}")
        axes[2].plot(h, l["step_in"], "C0" + style, label=f"legacy STEP, {name}")
        flagged = l[l["status_name"] != "ok"]
        axes[0].plot(flagged["obstacle.height_in"], flagged["foomax_lb"], "rx", label=None)
        ratio = (r["foomax_lb"].to_numpy() / l["foomax_lb"].to_numpy())
        gap = (l["clrmin_in"].to_numpy() - r["clrmin_in"].to_numpy())
        print(f"{name}: FOOMAX refined/legacy {ratio.min():.2f}-{ratio.max():.2f}, "
              f"CLRMIN legacy - refined {gap.min():.2f} to {gap.max():.2f} in, legacy STEP "
              f"{l['step_in'].min():.2f}-{l['step_in'].max():.2f} in, "
              f"{len(flagged)} legacy runs not clean")
    axes[0].set_ylabel("FOOMAX, lb")
    axes[1].set_ylabel("CLRMIN, in")
    axes[2].set_ylabel("STEP, in")
    axes[2].set_xlabel("obstacle height, in (M151, 68 deg faces, width 141.6 in)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    axes[0].set_title("OBS78B STEP rule (legacy) against a converged STEP (refined); x: flagged", fontsize=10)
    fig.tight_layout()
    out = os.path.join(ROOT, "models", "obstacle", "doc", "step_artefacts.png")
    fig.savefig(out, dpi=90)
    print("wrote", out)


if __name__ == "__main__":
    main()
