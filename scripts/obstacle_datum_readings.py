#!/usr/bin/python3
"""The vehicle-file datum: every defensible reading of what the heights of an OBS78B vehicle file
are measured from, run through the sweep CLI on the Appendix C table and scored against the
published Appendix D rows.

    scripts/obstacle_datum_readings.py [build/sweep]

A reading is a transformation of configs/vehicles/{m151,m60a1}.json: the heights the reading says
are measured from another datum (the hitch, the wheel centres, the body's lowest point) are turned
into heights above the ground, which is what the model (and OBS78B, which subtracts REFHT1 from
each of them) reads. Prints, per reading and tolerance mode, the M151 agreement on the 25 legible
rows (CLRMIN within 0.5 in, FOOMAX within 5 %), the M60A1 agreement on its 15 legible rows, and for
the M60A1 the largest FOOMAX over the table against the statics bound W sin A (A <= 45 deg) and the
port's FOOMAX on the published rows that sit above that bound. Needs Debian's /usr/bin/python3
(h5py, pandas).
"""
import copy
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_results  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
HEIGHTS = [3.15, 15.75, 33.46]
ANGLES = [112, 142, 154, 164, 196, 206, 218, 248]
WIDTHS = [5.88, 29.88, 141.6]
ABOVE_BOUND_ROWS = [18, 42, 63, 65]  # M60A1 published FOOMAX above W sin A


def shift(v, cg=0.0, payload=0.0, profile=0.0, hitch=0.0, spridlers=0.0):
    """The vehicle with its heights raised: a height read from a datum d in above the ground."""
    v = copy.deepcopy(v)
    v["cg_height_in"] += cg
    v["payload"]["z_in"] += payload
    v["hitch_height_in"] += hitch
    for p in v["bottom_profile"]:
        p["z_in"] += profile
    for s in v.get("spridlers", []):
        s["z_in"] += spridlers
    return v


def floor_under(v, x):
    """Height of the bottom profile at x (linear between its points, front to rear)."""
    pts = v["bottom_profile"]
    for a, b in zip(pts, pts[1:]):
        if b["x_in"] <= x <= a["x_in"]:
            t = (x - b["x_in"]) / (a["x_in"] - b["x_in"])
            return b["z_in"] + t * (a["z_in"] - b["z_in"])
    return min(p["z_in"] for p in pts)


def readings(v):
    """(name, what it says, vehicle) for every reading of the file's heights."""
    hitch = v["hitch_height_in"]
    axle = v["supports"][0]["radius_in"]  # wheel-centre height at rest (EFFRAD)
    body = min(p["z_in"] for p in v["bottom_profile"])  # the body's lowest point
    cg = v["cg_height_in"]
    floor = floor_under(v, v["payload"]["x_in"])
    out = [
        ("ground", "every height from the ground (Table III.A.1, Fig. III.A.1, the listing)", v),
        ("cg-hitch", f"CGZ1 from the hitch (+{hitch:g})", shift(v, cg=hitch)),
        ("cg-axle", f"CGZ1 from the wheel centres (+{axle:g})", shift(v, cg=axle)),
        ("cg-body", f"CGZ1 from the body's lowest point (+{body:g})", shift(v, cg=body)),
        ("payload-hitch", f"ZEE1 from the hitch (+{hitch:g})", shift(v, payload=hitch)),
        ("payload-axle", f"ZEE1 from the wheel centres (+{axle:g})", shift(v, payload=axle)),
        ("payload-cg", f"ZEE1 above the empty CG (+{cg:g})", shift(v, payload=cg)),
        ("payload-floor", f"ZEE1 above the body floor under it (+{floor:.2f})", shift(v, payload=floor)),
        ("cg+payload-hitch", f"CGZ1 and ZEE1 from the hitch (+{hitch:g})", shift(v, cg=hitch, payload=hitch)),
        ("cg+payload-axle", f"CGZ1 and ZEE1 from the wheel centres (+{axle:g})", shift(v, cg=axle, payload=axle)),
        ("cg+payload-body", f"CGZ1 and ZEE1 from the body's lowest point (+{body:g})",
         shift(v, cg=body, payload=body)),
        ("profile-axle", f"bottom profile from the wheel centres (+{axle:g})", shift(v, profile=axle)),
        ("hitch-axle", f"REFHT1 from the wheel centres (+{axle:g})", shift(v, hitch=axle)),
        ("all-hitch", f"CGZ1, ZEE1, YCLC1, ZS from the hitch (+{hitch:g})",
         shift(v, cg=hitch, payload=hitch, profile=hitch, spridlers=hitch)),
        ("all-axle", f"CGZ1, ZEE1, YCLC1, ZS from the wheel centres (+{axle:g})",
         shift(v, cg=axle, payload=axle, profile=axle, spridlers=axle)),
    ]
    if v.get("spridlers"):
        out.append(("spridlers-axle", f"ZS from the wheel centres (+{axle:g})", shift(v, spridlers=axle)))
        out.append(("spridlers-hitch", f"ZS from the hitch (+{hitch:g})", shift(v, spridlers=hitch)))
    return out


def published(name):
    rows = []
    with open(os.path.join(ROOT, "tests", "data", "obstacle", name)) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            num = (lambda s: float(s) if s else math.nan)
            rows.append({"row": int(r["row"]), "clrmin": num(r["CLRMIN"]), "foomax": num(r["FOOMAX"]),
                         "key": (float(r["HOVALS"]), float(r["OBAA_deg"]), float(r["WVALS"])),
                         "legible": r["legible"] == "yes"})
    return rows


def run_table(sweep, work, vehicle, tag, tolerance):
    with open(os.path.join(work, f"{tag}.vehicle.json"), "w") as f:
        json.dump(vehicle, f)
    study = {"name": f"datum-{tag}", "model": "obstacle",
             "base": {"vehicle": {"$ref": f"{tag}.vehicle.json"},
                      "terrain": {"rolling_resistance": {"front": 0.0, "rear": 0.0, "trailer": 0.0}},
                      "grade_percent": 0.0, "options": {"tolerance": tolerance}},
             "axes": [{"param": "obstacle.height_in", "values": HEIGHTS},
                      {"param": "obstacle.approach_angle_deg", "values": ANGLES},
                      {"param": "obstacle.width_in", "values": WIDTHS}],
             "outputs": {"series": False}}
    path = os.path.join(work, f"{tag}.json")
    with open(path, "w") as f:
        json.dump(study, f)
    out = os.path.join(work, f"{tag}.h5")
    r = subprocess.run([sweep, "run", path, "-o", out, "-q", "--force"], check=False, capture_output=True, text=True)
    if not os.path.exists(out):
        sys.exit(f"sweep run {path} wrote no results:\n{r.stderr}")
    df = sweep_results.load(out)
    by_key = {}
    for _, row in df.iterrows():
        key = (round(row["obstacle.height_in"], 2), float(row["obstacle.approach_angle_deg"]),
               round(row["obstacle.width_in"], 2))
        by_key[key] = row
    return df, by_key


def score(rows, by_key):
    n = clr = foo = 0
    for r in rows:
        if not r["legible"]:
            continue
        c = by_key[(round(r["key"][0], 2), r["key"][1], round(r["key"][2], 2))]
        n += 1
        clr += abs(c["clrmin_in"] - r["clrmin"]) <= 0.5
        foo += abs(c["foomax_lb"] - r["foomax"]) <= 0.05 * r["foomax"]
    return n, clr, foo


def bound(weight, angle):
    a = abs(180.0 - angle)
    return weight * math.sin(math.radians(a)) if a <= 45.0 else math.inf


def main():
    sweep = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "sweep")
    with open(os.path.join(ROOT, "configs", "vehicles", "m151.json")) as f:
        m151 = json.load(f)
    with open(os.path.join(ROOT, "configs", "vehicles", "m60a1.json")) as f:
        m60a1 = json.load(f)
    m151_rows, m60a1_rows = published("m151_appendix_d.csv"), published("m60a1_appendix_d.csv")
    with tempfile.TemporaryDirectory() as work:
        print("M151, 25 legible rows: CLRMIN within 0.5 in / FOOMAX within 5 %; runs not ok of 72")
        print(f"{'reading':18s} {'legacy':>14s} {'tight':>14s}  what")
        for name, what, v in readings(m151):
            cells, notes = [], []
            for tol in ("legacy", "tight"):
                df, by_key = run_table(sweep, work, v, f"m151-{name}-{tol}", tol)
                n, clr, foo = score(m151_rows, by_key)
                cells.append(f"{clr:2d}/{foo:2d} ({int((df['status_name'] != 'ok').sum())})")
                notes.extend(f"{tol} {r['obstacle.height_in']:g} x {r['obstacle.approach_angle_deg']:g} x "
                             f"{r['obstacle.width_in']:g}: {r['status_name']} {r.get('failure_code', '')}"
                             for _, r in df[df["status_name"] != "ok"].iterrows())
            print(f"{name:18s} {cells[0]:>14s} {cells[1]:>14s}  {what}")
            for note in notes:
                print(f"{'':18s}   not ok: {note}")
        print("\nM60A1 proposal, 15 legible rows CLRMIN/FOOMAX (runs not ok); largest FOOMAX / W sin A over the"
              " table (A <= 45 deg); the port's FOOMAX / W sin A on the published rows above the bound")
        weight = sum(s["load_lb"] for s in m60a1["supports"]) + m60a1["payload"]["weight_lb"]
        above = [r for r in m60a1_rows if r["row"] in ABOVE_BOUND_ROWS]
        print("published: " + ", ".join(f"row {r['row']} {r['foomax'] / bound(weight, r['key'][1]):.2f}"
                                        for r in above))
        for name, what, v in readings(m60a1):
            df, by_key = run_table(sweep, work, v, f"m60a1-{name}", "legacy")
            n, clr, foo = score(m60a1_rows, by_key)
            worst = max(row["foomax_lb"] / bound(weight, key[1]) for key, row in by_key.items())
            rows = ", ".join(
                f"{r['row']}: {by_key[(round(r['key'][0], 2), r['key'][1], round(r['key'][2], 2))]['foomax_lb'] / bound(weight, r['key'][1]):.2f}"
                for r in above)
            bad = int((df["status_name"] != "ok").sum())
            print(f"{name:18s} {clr:2d}/{foo:2d} ({bad})  max {worst:.2f}  rows {rows}  {what}")


if __name__ == "__main__":
    main()
