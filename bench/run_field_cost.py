#!/usr/bin/python3
"""Cost of heterogeneous ice (fix ice/field): per step, and to set the field up.

1. Per step: bench/in.bondbench (intact 2-D lattice, --nx x --ny nodes) with
   bond_style harmonic, ice/brittle (b = 0), and ice/brittle with per-bond Ft and k
   factors (two fix ice/field, corr 5), interleaved, --repeats times, in this one
   invocation; the Bond section time per bond and step (ns), its minimum and median, and
   the ratio of the medians to harmonic.
2. Set-up: a lattice of 1e4, 1e5 and 1e6 nodes (--sizes) with and without a correlated
   field (Weibull 5, corr 5 m, grid L/8): the time fix ice/field reports for its
   Gaussian field, and the wall time of `run 0` with and without the fix.

Timings on small shared machines are bimodal: compare only ratios from one invocation.

  /usr/bin/python3 bench/run_field_cost.py [--repeats 5] [--nx 240 --ny 200] [--sizes 1e4,1e5,1e6]
"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BOND = re.compile(r"^Bond\s*\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)")
FIELD = re.compile(r"Fix ice/field \S+: Gaussian field on (\d+) x (\d+) x \d+ points \(transform (\d+) x (\d+) x \d+\), spacing \S+, in ([0-9.eE+-]+) s")

SETUP = """
units si
dimension 2
boundary s s p
atom_style bond
atom_modify map array
variable ay equal sqrt(3.0)
lattice custom 1.0 a1 1.0 0.0 0.0 a2 0.0 ${ay} 0.0 a3 0.0 0.0 1.0 basis 0.0 0.0 0.0 basis 0.5 0.5 0.0
region ice block 0 ${nx} 0 $(v_ny/2) -0.5 0.5 units lattice
create_box 1 ice bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 10
create_atoms 1 region ice
mass 1 788.0
special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0
pair_style zero 1.2
pair_coeff * *
create_bonds many all all 1 0.9 1.1
pair_style none
comm_modify cutoff 3.0
bond_style ice/brittle
bond_coeff 1 1.0e9 0.0 4.0e5
if "${field} == yes" then "fix fld all ice/field property ft dist weibull 5 corr 5 seed 1"
timer full
run 0
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp_ice"))
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--nx", type=int, default=240)
    ap.add_argument("--ny", type=int, default=200)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--sizes", default="1e4,1e5,1e6")
    a = ap.parse_args()
    cases = [("harmonic", {"style": "harmonic"}), ("ice/brittle", {"style": "ice/brittle", "b": 0}),
             ("ice/brittle + field (ft, k)", {"style": "ice/brittle", "b": 0, "field": "yes"})]
    times = {c: [] for c, _ in cases}
    nbonds = 3 * a.nx * a.ny
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.repeats):
            for label, v in cases[r % 3:] + cases[:r % 3]:
                cmd = [a.lmp, "-in", os.path.join(HERE, "in.bondbench"), "-log", "none", "-echo", "none",
                       "-var", "nx", str(a.nx), "-var", "ny", str(a.ny), "-var", "steps", str(a.steps)]
                for k, val in v.items():
                    cmd += ["-var", k, str(val)]
                out = subprocess.run(cmd, cwd=tmp, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     check=True).stdout
                m = [BOND.match(line) for line in out.splitlines()]
                m = [x for x in m if x][-1]
                times[label].append(float(m.group(2)) / a.steps / nbonds * 1e9)
        base = statistics.median(times["harmonic"])
        print(f"per step: {a.nx} x {a.ny} nodes, about {nbonds} bonds, {a.steps} steps, {a.repeats} repeats interleaved")
        print("| case | min (ns/bond-step) | median | median / harmonic |")
        print("| --- | --- | --- | --- |")
        for label, _ in cases:
            t = times[label]
            print(f"| {label} | {min(t):.2f} | {statistics.median(t):.2f} | {statistics.median(t)/base:.3f} |")
        print()
        print("set-up: lattice of N nodes, run 0 (wall time of the process), Weibull 5, corr 5 m")
        print("| nodes | field grid (transform) | Gaussian field (s) | run with field (s) | without (s) |")
        print("| --- | --- | --- | --- | --- |")
        deck = os.path.join(tmp, "in.setup")
        with open(deck, "w") as f:
            f.write(SETUP)
        for n in [float(x) for x in a.sizes.split(",")]:
            nx = int(round((n / (2 / (3 ** 0.5))) ** 0.5 * 1.0))
            ny = 2 * int(round(n / nx / 2))
            res = {}
            for field in ("yes", "no"):
                t0 = time.time()
                out = subprocess.run([a.lmp, "-in", deck, "-log", "none", "-echo", "none", "-var", "nx", str(nx),
                                      "-var", "ny", str(ny), "-var", "field", field], cwd=tmp,
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, check=True).stdout
                res[field] = (time.time() - t0, out)
            m = FIELD.search(res["yes"][1])
            print(f"| {nx * ny} | {m.group(1)} x {m.group(2)} ({m.group(3)} x {m.group(4)}) | {float(m.group(5)):.3f} | "
                  f"{res['yes'][0]:.2f} | {res['no'][0]:.2f} |")


if __name__ == "__main__":
    main()
