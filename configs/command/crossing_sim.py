#!/usr/bin/python3 -S
"""A stand-in for a high-fidelity obstacle-crossing simulator, to show the `command` model.

It talks to sweep the way a Chrono-style executable would: it reads the run's input from a JSON file
(argv[1]), writes the three NRMM obstacle-table values (CLRMIN, FOOMAX, FOO) to out.json in its
working folder, and prints progress on stderr. The numbers come from a closed-form toy, not from
physics: a clearance that falls with the obstacle's height and its steepness, and tractive forces
that grow with height and width. Only the interface is meant to be realistic.
"""
import json
import math
import sys


def crossing(vehicle, obstacle):
    height = obstacle["height_in"]
    steepness = abs(math.sin(math.radians(obstacle["approach_angle_deg"] - 180.0)))
    width = obstacle["width_in"]
    span = vehicle["wheelbase_in"]
    clrmin = vehicle["ground_clearance_in"] - height * (0.4 + 0.6 * steepness) * min(1.0, width / span + 0.5)
    foomax = vehicle["weight_lb"] * (0.05 + 0.02 * height * (0.5 + steepness))
    foo = 0.6 * foomax * (1.0 - math.exp(-width / span))
    return {"clrmin_in": clrmin, "foomax_lb": foomax, "foo_lb": foo}


def main():
    with open(sys.argv[1]) as f:
        run = json.load(f)
    print(f"crossing_sim: height {run['obstacle']['height_in']} in", file=sys.stderr)
    with open("out.json", "w") as f:
        json.dump(crossing(run["vehicle"], run["obstacle"]), f)


if __name__ == "__main__":
    main()
