#!/usr/bin/python3
"""Cost of the contacts for a scene without them: the brittle indentation, now and before.

Runs the brittle plane indentation (examples/indentation/in.indentation, sea ice,
default 0.4 MPa, 50 x 60 nodes, no pair style, water or clearing: -var contacts no -var water no -var clear no) with

  new   this tree's deck and --lmp (default build/lmp_ice)
  old   the deck and binary of a tree from before pair_style ice/contact and the
        hand-over existed (--old-root, default /tmp/old: commit 30f04fc, built with
        the same CMAKE_BUILD_TYPE as build/):

          git archive 30f04fc | tar -x -C /tmp/old
          cmake -S /tmp/old -B /tmp/old/build -DCMAKE_BUILD_TYPE=Release
          cmake --build /tmp/old/build --target lmp_ice

interleaved (the order alternates), --repeats times, in this one invocation, each
from its own examples/indentation folder (-var out in a temporary folder). For each
run it takes the Loop time and the Bond line of LAMMPS's timing breakdown (avg column)
and the peak mean indentor stress the deck prints; it prints min and median of both
times, the ratio new/old, and checks that every run printed the same peak (the physics
unchanged: exit status 1 if not).

Timings on small shared machines are bimodal: compare only ratios from one invocation.

  /usr/bin/python3 bench/run_scene_cost.py [--old-root /tmp/old] [--repeats 5] [--sigt 0.4e6]
"""

import argparse
import hashlib
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

LOOP = re.compile(r"^Loop time of\s+([0-9.eE+-]+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps\s+with\s+(\d+)\s+atoms",
                  re.M)
BOND_LINE = re.compile(r"^Bond\s+\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|", re.M)
PEAK = re.compile(r"ICELATTICE indentation: peak mean indentor stress = (\S+) Pa at displacement (\S+) m")


def find_lmp(path):
    for cand in (path, os.path.join(ROOT, path)):
        if os.path.isfile(cand) and os.access(cand, os.X_OK):
            return os.path.abspath(cand)
    sys.exit(f"run_scene_cost: no executable LAMMPS binary at '{path}'")


def run_one(lmp, folder, variables, workdir, tag):
    out_file = os.path.join(workdir, f"{tag}.dat")
    cmd = [lmp, "-in", "in.indentation", "-log", "none", "-nocite", "-echo", "none", "-var", "out", out_file,
           "-var", "contacts", "no", "-var", "water", "no", "-var", "clear", "no", "-var", "budget", "no"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    proc = subprocess.run(cmd, cwd=folder, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True)
    out = proc.stdout
    if proc.returncode != 0:
        sys.exit(f"run_scene_cost: failed ({proc.returncode}) in {folder}: {' '.join(cmd)}\n" + out[-3000:])
    loop, bond, peak = LOOP.search(out), BOND_LINE.search(out), PEAK.search(out)
    if not (loop and bond and peak):
        sys.exit(f"run_scene_cost: could not read Loop / Bond / peak from the output of\n"
                 f"  {' '.join(cmd)} (in {folder})\n" + out[-3000:])
    # the whole history (time, displacement, stress, cracks every 10 steps), comments left out
    with open(out_file) as f:
        data = "".join(line for line in f if not line.startswith("#"))
    return {"loop": float(loop.group(1)), "bond": float(bond.group(2)), "steps": int(loop.group(3)),
            "atoms": int(loop.group(4)), "peak": peak.group(1), "dpeak": peak.group(2),
            "hist": hashlib.sha256(data.encode()).hexdigest(), "rows": data.count("\n")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lmp", default="build/lmp_ice", help="the new binary (default build/lmp_ice)")
    ap.add_argument("--old-root", default="/tmp/old", help="tree of the old commit (default /tmp/old)")
    ap.add_argument("--old-lmp", default=None, help="the old binary (default OLD_ROOT/build/lmp_ice)")
    ap.add_argument("--repeats", "-n", type=int, default=5, help="repeats of each (default 5)")
    ap.add_argument("--sigt", default=None, help="tensile strength (Pa; default: the deck's, 0.4 MPa)")
    args = ap.parse_args()
    if args.repeats < 1:
        sys.exit("run_scene_cost: need --repeats >= 1")
    new_lmp = find_lmp(args.lmp)
    old_lmp = find_lmp(args.old_lmp or os.path.join(args.old_root, "build", "lmp_ice"))
    new_dir = os.path.join(ROOT, "examples", "indentation")
    old_dir = os.path.join(os.path.abspath(args.old_root), "examples", "indentation")
    for d in (new_dir, old_dir):
        if not os.path.isfile(os.path.join(d, "in.indentation")):
            sys.exit(f"run_scene_cost: no in.indentation in {d}")
    variables = {} if args.sigt is None else {"sigt": args.sigt}
    cases = [("new", new_lmp, new_dir), ("old", old_lmp, old_dir)]
    res = {name: [] for name, _, _ in cases}
    print(f"# new: {new_lmp} in {new_dir}\n# old: {old_lmp} in {old_dir}\n"
          f"# {args.repeats} repeats, interleaved", flush=True)
    with tempfile.TemporaryDirectory(prefix="scenecost-") as workdir:
        for rep in range(args.repeats):
            order = cases if rep % 2 == 0 else cases[::-1]
            for name, lmp, folder in order:
                r = run_one(lmp, folder, variables, workdir, f"{name}{rep}")
                res[name].append(r)
                print(f"#   repeat {rep + 1}: {name}  Loop {r['loop']:8.3f} s  Bond {r['bond']:8.3f} s  "
                      f"peak {r['peak']} Pa at {r['dpeak']} m", flush=True)
    r0 = res["new"][0]
    print(f"# brittle indentation, {r0['atoms']} nodes, {r0['steps']} steps, 1 rank; seconds")
    print(f"{'build':<6s} {'section':<6s} {'min':>9s} {'median':>9s}")
    for section in ("loop", "bond"):
        for name, _, _ in cases:
            vals = [r[section] for r in res[name]]
            print(f"{name:<6s} {section.capitalize():<6s} {min(vals):9.3f} {statistics.median(vals):9.3f}")
    for section in ("loop", "bond"):
        nv = [r[section] for r in res["new"]]
        ov = [r[section] for r in res["old"]]
        print(f"ratio new/old {section.capitalize():<5s} min {min(nv) / min(ov):.3f}  "
              f"median {statistics.median(nv) / statistics.median(ov):.3f}")
    peaks = {(r["peak"], r["dpeak"]) for name in res for r in res[name]}
    same = len(peaks) == 1 and len({r["steps"] for name in res for r in res[name]}) == 1
    print(f"peak mean indentor stress: " + ", ".join(f"{p} Pa at {d} m" for p, d in sorted(peaks))
          + (" (identical in every run, old and new)" if same else "   DIFFERENT"))
    hists = {r["hist"] for name in res for r in res[name]}
    print(f"history written by the deck (time, displacement, stress, crack length, broken bonds; "
          f"{r0['rows']} rows): " + ("identical in every run, old and new" if len(hists) == 1 else
                                     f"DIFFERS ({len(hists)} versions)"))
    sys.exit(0 if same and len(hists) == 1 else 1)


if __name__ == "__main__":
    main()
