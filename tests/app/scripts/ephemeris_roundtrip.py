#!/usr/bin/env python3
"""A mission flown on the OEM it wrote of itself ("Orbits from an ephemeris file").

  ephemeris_roundtrip.py VIZIR_CLI SCENARIO WORKDIR

1. guidance SCENARIO --format oem --step 1: the orbit over every route and slew;
2. the same scenario with "orbit": {"kind": "ephemeris", "file": "<that OEM>"} (a name relative
   to the scenario's folder), checked;
3. route 1 guided on both orbits: its positions agree within 1 m (the goal) at every row;
4. every route on the OEM: refused (exit 2), the first route needs times before the OEM's first
   state, and the message says so with the span;
5. a plan from targets on that orbit, written to another folder: its "file" still names the OEM
   (relative to the planned scenario's folder), and it passes check.
Standard library only.
"""
import csv
import json
import math
import os
import subprocess
import sys


def run(args, expect_rc=0):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != expect_rc:
        sys.exit("expected exit %d, got %d: %s\nstderr:\n%s" % (expect_rc, p.returncode, " ".join(args), p.stderr))
    return p


def positions(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [(float(r["t_s"]), [float(r["r_eci_%s_m" % a]) for a in "xyz"]) for r in rows]


def main():
    cli, scenario, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    oem = os.path.join(work, "own_orbit.oem")
    run([cli, "guidance", scenario, "--format", "oem", "--step", "1", "--out", oem])
    with open(scenario) as f:
        mission = json.load(f)
    mission["orbit"] = {"kind": "ephemeris", "file": "own_orbit.oem"}
    flown = os.path.join(work, "on_own_oem.json")
    with open(flown, "w") as f:
        json.dump(mission, f, indent=2)
    run([cli, "check", flown])

    direct_csv, flown_csv = os.path.join(work, "direct.csv"), os.path.join(work, "flown.csv")
    run([cli, "guidance", scenario, "--route", "1", "--out", direct_csv])
    run([cli, "guidance", flown, "--route", "1", "--out", flown_csv])
    a, b = positions(direct_csv), positions(flown_csv)
    if len(a) != len(b) or len(a) < 10:
        sys.exit("row counts differ: %d and %d" % (len(a), len(b)))
    worst = 0.0
    for (ta, ra), (tb, rb) in zip(a, b):
        if abs(ta - tb) > 1e-9:
            sys.exit("times differ: %r and %r" % (ta, tb))
        worst = max(worst, math.dist(ra, rb))
    print("route 1 on its own OEM: %d rows, worst |dr| = %.3g m" % (len(a), worst))
    if not worst < 1.0:
        sys.exit("positions differ by %.3g m (goal 1 m)" % worst)

    p = run([cli, "guidance", flown, "--out", os.path.join(work, "never.csv")], expect_rc=2)
    if "outside the ephemeris's span" not in p.stderr or "own_orbit.oem" not in p.stderr:
        sys.exit("the refusal does not name the file and its span:\n" + p.stderr)
    if os.path.exists(os.path.join(work, "never.csv")):
        sys.exit("never.csv written although the command failed")
    print("every route on it: refused as expected:", p.stderr.strip().splitlines()[0])

    # Only route 1 kept (inside the OEM's span), then a plan of the targets written elsewhere.
    mission["routes"] = [mission["routes"][1]]
    with open(flown, "w") as f:
        json.dump(mission, f, indent=2)
    targets = os.path.join(os.path.dirname(os.path.abspath(scenario)), "..", "targets", "demo_targets.geojson")
    planned = os.path.join(work, "elsewhere", "planned.json")
    os.makedirs(os.path.dirname(planned), exist_ok=True)
    start = mission["routes"][0]["start_s"]
    run([cli, "plan", flown, "--targets", targets, "--from", str(start), "--to", str(start + 60), "--out", planned])
    with open(planned) as f:
        named = json.load(f)["orbit"]["file"]
    found = os.path.normpath(os.path.join(os.path.dirname(planned), named))
    if found != os.path.normpath(oem):
        sys.exit("planned.json names the ephemeris %r, that is %s, not %s" % (named, found, oem))
    run([cli, "check", planned])
    print("plan written to another folder: its ephemeris", named, "is still", oem)


if __name__ == "__main__":
    main()
