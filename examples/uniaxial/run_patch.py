#!/usr/bin/python3
"""Strength of a block of fixed size in metres: in.uniaxial with the material's element
(-var fracture yes), loaded to its peak in compression and in tension, both lattice
orientations, at several lattice spacings l and seeds of the jitter.

    /usr/bin/python3 run_patch.py                                    # the sweep of README.md
    MATERIAL=../../potentials/sea_ice.brittle /usr/bin/python3 run_patch.py
    /usr/bin/python3 run_patch.py -var material ../../potentials/sea_ice.brittle
    LEVELS="1 0.5" SEEDS=1 LOADS=compression ORIENTS=0 CONFINE="0 2e5" /usr/bin/python3 run_patch.py
    /usr/bin/python3 run_patch.py -var ice_rule strength            # any -var goes to every run

Parameters (environment; defaults in brackets):
  MATERIAL  material set, path from this folder [../../potentials/sea_ice_gf.brittle];
            `-var material M` on the command line overrides it
  LEVELS    lattice spacings l (m) ["1 0.5 0.25"]
  SEEDS     seeds of the jitter ["1 2"]
  LOADS     compression and/or tension ["compression tension"]
  ORIENTS   0 and/or 90 ["0 90"]
  CONFINE   confining pressures (Pa) ["0"]
  LX, LY    block width and height (m) [30, 26]
  RATE      axial strain rate (1/s) [5e-4]
  EMAXC, EMAXT  largest axial strain in compression, tension [0.004, 0.0015]
  STOPDROP  end a run once the stress has fallen below STOPDROP x its peak [0.5]
  LMP       the LAMMPS binary [../../build/lmp_ice]; JOBS runs at a time [1]
Every other command-line argument is passed to every run (`-var name value` pairs).

Prints one row per run, then one summary row per (load, orient, l, confine): mean,
min and max over the seeds of the peak stress in units of the material's sigma_t
(ice_sigt), and the mean in Pa. Writes log.patch_* per run.
"""
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))


def env(name, default):
    return os.environ.get(name, default)


args = sys.argv[1:]
if any(a in ("-h", "--help") for a in args):
    print(__doc__)
    sys.exit(0)
material = env("MATERIAL", "../../potentials/sea_ice_gf.brittle")
extra = []
i = 0
while i < len(args):
    if args[i] in ("-var", "-v") and i + 2 < len(args) and args[i + 1] == "material":
        material = args[i + 2]
        i += 3
        continue
    extra.append(args[i])
    i += 1
levels = env("LEVELS", "1 0.5 0.25").split()
seeds = env("SEEDS", "1 2").split()
loads = env("LOADS", "compression tension").split()
orients = env("ORIENTS", "0 90").split()
confines = env("CONFINE", "0").split()
lx, ly = env("LX", "30"), env("LY", "26")
rate = env("RATE", "5e-4")
emax = {"compression": env("EMAXC", "0.004"), "tension": env("EMAXT", "0.0015")}
stopdrop = env("STOPDROP", "0.5")
lmp = env("LMP", "../../build/lmp_ice").split()
jobs = int(env("JOBS", "1"))

PEAK = re.compile(r"^ICELATTICE uniaxial: peak stress = (\S+) Pa \(\w+, at \|axial strain\| (\S+);", re.M)
RATIO = re.compile(r"^ICELATTICE uniaxial: peak_over_sigt = (\S+) \(peak stress / ice_sigt, ice_sigt = (\S+) Pa\)", re.M)
BLOCK = re.compile(r"^ICELATTICE uniaxial block: (\d+) x (\d+) nodes.*time step (\S+) s", re.M)
CRACKS = re.compile(r"^ICELATTICE uniaxial: end of loading: stress = (\S+) axial = (\S+)", re.M)

runs = [(load, orient, l, p, seed) for load in loads for orient in orients for l in levels
        for p in confines for seed in seeds]


def one(run):
    load, orient, l, p, seed = run
    tag = f"{os.path.basename(material)}_{load}_{orient}_{l}_{p}_{seed}"
    cmd = lmp + ["-in", "in.uniaxial", "-log", f"log.patch_{tag}", "-screen", "none",
                 "-var", "material", material, "-var", "fracture", "yes",
                 "-var", "lx", lx, "-var", "ly", ly, "-var", "l", l, "-var", "seed", seed,
                 "-var", "load", load, "-var", "orient", orient, "-var", "confine", p,
                 "-var", "rate", rate, "-var", "emax", emax[load], "-var", "thold", "0",
                 "-var", "stopdrop", stopdrop, "-var", "out", f"patch_{tag}.dat"] + extra
    t0 = time.time()
    proc = subprocess.run(cmd, cwd=HERE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.time() - t0
    log = open(os.path.join(HERE, f"log.patch_{tag}")).read() if os.path.exists(os.path.join(HERE, f"log.patch_{tag}")) else ""
    m, r, b = PEAK.search(log), RATIO.search(log), BLOCK.search(log)
    if proc.returncode != 0 or not m:
        return dict(run=run, ok=False, wall=wall, msg=(proc.stdout + log)[-600:])
    return dict(run=run, ok=True, wall=wall, peak=float(m.group(1)), strain=float(m.group(2)),
                ratio=float(r.group(1)) if r else float("nan"), sigt=float(r.group(2)) if r else float("nan"),
                nodes=f"{b.group(1)} x {b.group(2)}", dt=float(b.group(3)))


print(f"ICELATTICE patch: material {material}, block {lx} m x {ly} m, rate {rate} 1/s, "
      f"emax {emax['compression']} (compression) / {emax['tension']} (tension), stopdrop {stopdrop}, "
      f"{len(runs)} runs" + (f", extra: {' '.join(extra)}" if extra else ""))
print()
print("| load | orient | l (m) | confine (Pa) | seed | nodes | dt (s) | peak (Pa) | peak / sigma_t | |axial strain| at peak | wall (s) |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
t0 = time.time()
results = []
with ThreadPoolExecutor(max_workers=jobs) as pool:
    for res in pool.map(one, runs):
        load, orient, l, p, seed = res["run"]
        if not res["ok"]:
            print(f"| {load} | {orient} | {l} | {p} | {seed} | FAILED | | | | | {res['wall']:.1f} |")
            print(res["msg"], file=sys.stderr)
        else:
            print(f"| {load} | {orient} | {l} | {p} | {seed} | {res['nodes']} | {res['dt']:.4g} | {res['peak']:.4e} | "
                  f"{res['ratio']:.3f} | {res['strain']:.3e} | {res['wall']:.1f} |", flush=True)
        results.append(res)

print()
print("| load | orient | l (m) | confine (Pa) | runs | peak / sigma_t: mean | min | max | mean peak (Pa) |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for load in loads:
    for orient in orients:
        for l in levels:
            for p in confines:
                rs = [r for r in results if r["ok"] and r["run"][:4] == (load, orient, l, p)]
                if not rs:
                    print(f"| {load} | {orient} | {l} | {p} | 0 | | | | |")
                    continue
                q = [r["ratio"] for r in rs]
                pk = sum(r["peak"] for r in rs) / len(rs)
                print(f"| {load} | {orient} | {l} | {p} | {len(rs)} | {sum(q)/len(q):.3f} | {min(q):.3f} | {max(q):.3f} | {pk:.4e} |")
nfail = sum(not r["ok"] for r in results)
print()
print(f"ICELATTICE patch: {len(results) - nfail} runs in {time.time() - t0:.0f} s" + (f", {nfail} FAILED" if nfail else ""))
sys.exit(1 if nfail else 0)
