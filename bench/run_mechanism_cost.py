#!/usr/bin/python3
"""Cost per step of each mechanism of the indentation deck, against the plain deck.

Runs examples/indentation/in.indentation (brittle sea ice, 0.4 MPa, 50 x 60 nodes) with

  plain     -var contacts no -var water no -var clear no -var budget no
  contacts  pair_style ice/contact (damped, erest 0.37) and the hand-over
  water     fix ice/water
  clear     fix ice/clear (needs no contacts)
  budget    compute ice/energy and the budget columns (bond tally on)
  defaults  the deck's defaults (contacts, water, clear, budget)

interleaved (the order rotates), --repeats times, in this one invocation, with the same
binary. For each it takes the Loop time per step and prints min and median, and the
ratios of the minima and of the medians to plain. --dmax 0.06 (default) stays before the first failure,
so that every variant computes the same states; --dmax 0.3 includes the failure and
the fragments (the variants then follow different paths).

Timings on small shared machines are bimodal: compare only ratios from one invocation.

  /usr/bin/python3 bench/run_mechanism_cost.py [--repeats 5] [--dmax 0.06] [--lmp build/lmp_ice]
"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
LOOP = re.compile(r"^Loop time of\s+([0-9.eE+-]+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps")
OFF = {"contacts": "no", "water": "no", "clear": "no", "budget": "no"}
VARIANTS = {
    "plain": OFF,
    "contacts": dict(OFF, contacts="yes"),
    "water": dict(OFF, water="yes"),
    "clear": dict(OFF, clear="yes"),
    "budget": dict(OFF, budget="yes"),
    "defaults": {},
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--dmax", type=float, default=0.06)
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp_ice"))
    a = ap.parse_args()
    cwd = os.path.join(ROOT, "examples", "indentation")
    times = {k: [] for k in VARIANTS}
    names = list(VARIANTS)
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.repeats):
            order = names[r % len(names):] + names[:r % len(names)]
            for name in order:
                cmd = [a.lmp, "-in", "in.indentation", "-log", "none", "-echo", "none",
                       "-var", "dmax", str(a.dmax), "-var", "out", os.path.join(tmp, name + ".dat")]
                for k, v in VARIANTS[name].items():
                    cmd += ["-var", k, v]
                out = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                     text=True, check=True).stdout
                m = [LOOP.match(line) for line in out.splitlines()]
                m = [x for x in m if x][-1]
                times[name].append(float(m.group(1)) / int(m.group(3)))
    base = statistics.median(times["plain"])
    base_min = min(times["plain"])
    print(f"indentation deck, dmax {a.dmax} m, {a.repeats} repeats (interleaved), {a.lmp}")
    print("| variant | min (us/step) | median (us/step) | min / plain | median / plain |")
    print("| --- | --- | --- | --- | --- |")
    for name in names:
        t = times[name]
        print(f"| {name} | {min(t)*1e6:.1f} | {statistics.median(t)*1e6:.1f} | {min(t)/base_min:.3f} | "
              f"{statistics.median(t)/base:.3f} |")


if __name__ == "__main__":
    main()
