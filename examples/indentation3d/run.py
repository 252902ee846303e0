#!/usr/bin/python3
"""The paper's plane indentation in 3-D (in.indentation3d) against 2-D
(../indentation/in.indentation) at the same in-plane neighbour distance d0, lattice by
lattice (the same seeds), sea ice 0.4 MPa, w = 6 m, h = 1 m, 0.11 m/s, to d = 0.15 m:

  2-D:      the 2-D deck at l = d0 with contacts (no water drag, no clearing: the 3-D
            deck has neither);
  3-D xyz:  nodes moved by +-0.15 d0 in x, y and z (the deck's default);
  3-D xy:   +-0.15 d0 in x and y only (the layers stay flat);
  3-D xyz, no z motion: the default lattice with its nodes held in z (fix setforce;
            a diagnostic: 3-D bonds, in-plane motion only);
  and the regular lattices (no random displacements) of both.

  /usr/bin/python3 run.py              # 2 layers (d0 = 0.612 m), 8 lattices; 3 layers (d0 = 0.408 m), 4 lattices: about 22 min on 2 cores
  /usr/bin/python3 run.py --quick      # 2 layers, 2 lattices (about 2 min)

Writes, in this folder, work/ (logs, records), indentation3d.txt (the tables) and
indentation3d.png (doc/figures keeps the committed copy: cp it there to refresh);
prints the tables.
"""
import math
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
LMP = os.environ.get("ICE_LMP", os.path.join(ROOT, "build", "lmp_ice"))
WORK = os.environ.get("INDENT3D_WORK", os.path.join(HERE, "work"))
PEAK = re.compile(r"^ICELATTICE indentation: peak mean indentor stress = (\S+) Pa at displacement (\S+) m", re.M)
SEEDS = [4871, 11, 22, 33, 44, 55, 66, 77]
H, DMAX = 1.0, 0.15


def d0_of(nlay):
    return math.sqrt(3.0) * H / nlay / math.sqrt(2.0)


def run(job):
    name, deck, var = job
    os.makedirs(WORK, exist_ok=True)
    log = os.path.join(WORK, "log." + name)
    if not os.path.exists(log) or not PEAK.search(open(log).read()):
        cmd = [LMP, "-in", deck, "-log", log, "-screen", "none", "-var", "out", os.path.join(WORK, name + ".dat")]
        for k, v in var.items():
            cmd += ["-var", k, str(v)]
        subprocess.run(cmd, check=True, cwd=os.path.dirname(deck))
    m = PEAK.search(open(log).read())
    return name, float(m.group(1)), float(m.group(2))


def jobs(nlay, seeds):
    d2 = os.path.join(ROOT, "examples", "indentation", "in.indentation")
    d3 = os.path.join(HERE, "in.indentation3d")
    l = d0_of(nlay)
    common = dict(dmax=DMAX)
    out = []
    for s in seeds:
        out.append((f"n{nlay}_2d_s{s}", d2, dict(common, l=f"{l:.9g}", water="no", clear="no", budget="no", seed=s)))
        out.append((f"n{nlay}_3dxyz_s{s}", d3, dict(common, nlay=nlay, seed=s)))
        out.append((f"n{nlay}_3dxy_s{s}", d3, dict(common, nlay=nlay, seed=s, jitterz=0.0)))
        out.append((f"n{nlay}_3dxyzflat_s{s}", d3, dict(common, nlay=nlay, seed=s, zmotion="no")))
    out.append((f"n{nlay}_2d_regular", d2, dict(common, l=f"{l:.9g}", water="no", clear="no", budget="no", jitter=0.0)))
    out.append((f"n{nlay}_3d_regular", d3, dict(common, nlay=nlay, jitter=0.0)))
    return out


def stats(v):
    v = np.asarray(v)
    return v.mean(), (v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else float("nan"))


def main():
    quick = "--quick" in sys.argv
    plan = [(2, SEEDS[:2])] if quick else [(2, SEEDS), (3, SEEDS[:4])]
    alljobs = [j for nlay, seeds in plan for j in jobs(nlay, seeds)]
    with ThreadPoolExecutor(max_workers=2) as pool:
        res = {name: (p, d) for name, p, d in pool.map(run, alljobs)}
    lines = ["| layers | d0 (m) | lattice | lattices | mean peak (MPa) | standard error (MPa) | range (MPa) | mean d at the peak (m) | paired change against 2-D (MPa) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for nlay, seeds in plan:
        base = [res[f"n{nlay}_2d_s{s}"][0] / 1e6 for s in seeds]
        for kind, label in (("2d", "2-D, +-0.15 l in x, y"), ("3dxyz", "3-D, +-0.15 d0 in x, y, z"), ("3dxy", "3-D, +-0.15 d0 in x, y"),
                            ("3dxyzflat", "3-D, +-0.15 d0 in x, y, z, no z motion")):
            v = [res[f"n{nlay}_{kind}_s{s}"][0] / 1e6 for s in seeds]
            dp = [res[f"n{nlay}_{kind}_s{s}"][1] for s in seeds]
            m, se = stats(v)
            dm, dse = stats(np.array(v) - np.array(base))
            ch = "" if kind == "2d" else f"{dm:+.3f} +- {dse:.3f}"
            lines.append(f"| {nlay} | {d0_of(nlay):.3f} | {label} | {len(v)} | {m:.3f} | {se:.3f} | {min(v):.2f}-{max(v):.2f} | {np.mean(dp):.3f} | {ch} |")
        for kind, label in (("2d", "2-D, regular"), ("3d", "3-D, regular")):
            p, d = res[f"n{nlay}_{kind}_regular"]
            lines.append(f"| {nlay} | {d0_of(nlay):.3f} | {label} | 1 | {p / 1e6:.3f} | | | {d:.3f} | |")
    text = "\n".join(lines)
    print(text)
    for nlay, seeds in plan:
        for kind in ("2d", "3dxyz", "3dxy", "3dxyzflat"):
            v = [res[f"n{nlay}_{kind}_s{s}"][0] for s in seeds]
            print(f"RESULT nlay {nlay} {kind} mean {np.mean(v):.6g}")
        for kind in ("2d", "3d"):
            print(f"RESULT nlay {nlay} {kind}_regular peak {res[f'n{nlay}_{kind}_regular'][0]:.6g}")
    if quick:
        return
    open(os.path.join(HERE, "indentation3d.txt"), "w").write(text + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
    for ax, name in zip(axes, ("n2_2d_s4871", "n2_2d_regular")):
        for tag, lab, st in (("2d", "2-D", "k-"), ("3dxyz", "3-D, jitter x y z", "r-"), ("3dxy", "3-D, jitter x y", "b-"),
                             ("3d", "3-D", "r-")):
            n = name.replace("_2d_", f"_{tag}_")
            p = os.path.join(WORK, n + ".dat")
            if not os.path.exists(p) or (tag == "3d" and "regular" not in name) or (tag in ("3dxyz", "3dxy") and "regular" in name):
                continue
            a = np.loadtxt(p)
            ax.plot(a[:, 2], a[:, 3] / 1e6, st, lw=0.8, label=lab)
        ax.set_xlabel("indentor displacement d (m)")
        ax.set_title("seed 4871, +-0.15 d0" if "s4871" in name else "regular lattices")
        ax.legend(fontsize=8)
    axes[0].set_ylabel("mean indentor stress (MPa)")
    fig.suptitle("plane indentation, 2 node layers in 3-D (d0 = 0.612 m) and 2-D at l = d0")
    fig.tight_layout()
    out = os.path.join(HERE, "indentation3d.png")   # cp to doc/figures/ to refresh the docs' copy
    fig.savefig(out, dpi=110)
    print("figure:", os.path.relpath(out, ROOT))


if __name__ == "__main__":
    main()
