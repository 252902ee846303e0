#!/usr/bin/python3
"""The 3-D bond loop against LAMMPS's bond_style harmonic in the same binary: a periodic
fcc block (4 n^3 nodes, 24 n^3 bonds, intact), `--repeats` interleaved runs of each
style, the Bond-section time per bond per step (minimum and median over the repeats) and
its ratio to harmonic's; then the cost of a 3-D scene per node-step (examples/flexure,
mode float) and the largest sheet that scene's run length allows in 10 minutes on 1 and
on 2 ranks, estimated from that cost.

  /usr/bin/python3 bench/run_bond_bench3d.py            # about 2 min
"""
import argparse
import os
import re
import statistics
import subprocess
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BOND = re.compile(r"^Bond\s+\|\s+\S+\s+\|\s+(\S+)", re.M)
LOOP = re.compile(r"^Loop time of\s+(\S+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps\s+with\s+(\d+)\s+atoms", re.M)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp_ice"))
    ap.add_argument("--n", type=int, default=24)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args()
    styles = ["harmonic", "ice/brittle", "ice/softening"]
    t = {s: [] for s in styles}
    nb = 24 * a.n ** 3
    for rep in range(a.repeats):
        for s in styles:
            p = subprocess.run([a.lmp, "-in", os.path.join(ROOT, "bench", "in.bondbench3d"), "-log", "none",
                                "-var", "style", s, "-var", "n", str(a.n), "-var", "steps", str(a.steps)],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, check=True)
            t[s].append(float(BOND.search(p.stdout).group(1)) / (nb * a.steps) * 1e9)
    print(f"# 3-D fcc block, {4 * a.n ** 3} nodes, {nb} bonds, {a.steps} steps, {a.repeats} interleaved repeats, 1 rank")
    print("| style | Bond time per bond-step, min (ns) | median (ns) | ratio to harmonic (min) | (median) |")
    print("| --- | --- | --- | --- | --- |")
    for s in styles:
        print(f"| {s} | {min(t[s]):.2f} | {statistics.median(t[s]):.2f} | {min(t[s]) / min(t['harmonic']):.2f} | "
              f"{statistics.median(t[s]) / statistics.median(t['harmonic']):.2f} |")
    # the scene: examples/flexure, mode float (gravity, buoyancy, viscous), 4 layers
    costs = {}
    for np_ in (1, 2):
        cmd = [a.lmp, "-in", os.path.join(ROOT, "examples", "flexure", "in.flexure"), "-log", "none",
               "-var", "mode", "float", "-var", "P", "15e3", "-var", "tset", "5", "-var", "out", "/dev/null"]
        if np_ == 2:
            cmd = ["mpirun", "--allow-run-as-root", "-np", "2"] + cmd
        t0 = time.perf_counter()
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, check=True)
        wall = time.perf_counter() - t0
        loops = LOOP.findall(p.stdout)
        node_steps = sum(int(l[2]) * int(l[3]) for l in loops)
        costs[np_] = (sum(float(l[0]) for l in loops) / node_steps, wall, node_steps)
    print()
    print("| ranks | scene cost (s per node-step, loop time) | wall of the 2 x 25000-step run (s) | nodes in 600 s for 100,000 steps (20 s at dt 2e-4) |")
    print("| --- | --- | --- | --- |")
    for np_, (c, wall, ns) in costs.items():
        print(f"| {np_} | {c:.3g} | {wall:.1f} | {600.0 / (c * 1e5):.3g} |")


if __name__ == "__main__":
    main()
