#!/usr/bin/python3
"""The brittle plane indentation (w = 6 m, h = 1 m, the 50 m x 52 m sheet) at lattice
spacings l = 1, 0.5, 0.25 m (and further ones with --levels or --extra), for the
strength-only material (`old`: potentials/sea_ice.brittle, Ft = sigma_t l h) and the
strength-and-fracture-energy material (potentials/sea_ice_gf.brittle, bond_style
ice/softening) under its two rules (`gf`: the default, ice_rule toughness; `gfs`:
ice_rule strength), over several lattice seeds.

Scene `paper` (default): the paper's scene to d = 0.2 m (no contacts, water or clearing):
the peak mean indentor stress and the crack length per area at d = 0.2 m.
Scene `sustained`: the deck's full scene (contacts, water drag, clearing) to d = DMAX:
also the mean stress over d in [0.3 m, DMAX] (the sustained-loads measure).

Prints, per material and l: mean peak +- standard error over the seeds, its change from
the next coarser l (of the means, and paired by seed), the crack length per area, the
cost (nodes x steps; wall time median) and the error against the finest l; keeps a JSON
per run in --work (a later invocation reuses them) and writes a figure of the peak
against l.

  /usr/bin/python3 bench/resolution_study.py --materials old gfs gf --extra gf:0.125:8   # about 95 min on 2 cores
  /usr/bin/python3 bench/resolution_study.py --materials gf --seeds 24                    # 24 lattices per spacing
  /usr/bin/python3 bench/resolution_study.py --quick         # 2 seeds, l = 1 and 0.5 (about 1 min)
  /usr/bin/python3 bench/resolution_study.py --scene sustained --levels 1 0.5 --materials gf --dmax 1.0
  /usr/bin/python3 bench/resolution_study.py --materials gf --seeds 12 --dmax 0.08 --sheet 25 25.9808 --levels 1 0.5 0.25 0.125 --extra gf:0.0625:8
      # a quarter of the sheet, to past the peak: 73 min

--sheet LX LY runs the deck on another sheet (its -var lx, ly); --dmax shorter than 0.2 m
gives the same peak as the run to 0.2 m where the peak comes before it (the sea_ice_gf
peaks all come at d <= 0.051 m; a run whose peak is within 0.8 dmax of its end is flagged).
"""
import argparse
import json
import math
import os
import re
import statistics
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(ROOT, "examples", "indentation", "in.indentation")
# material: (file, further -var options)
MATERIALS = {"old": (os.path.join(ROOT, "potentials", "sea_ice.brittle"), {}),
             "gf": (os.path.join(ROOT, "potentials", "sea_ice_gf.brittle"), {}),
             "gfs": (os.path.join(ROOT, "potentials", "sea_ice_gf.brittle"), {"ice_rule": "strength"}),
             "gf02": (os.path.join(ROOT, "potentials", "sea_ice_gf.brittle"), {"sigt": "0.2e6"}),
             "coulomb": (os.path.join(ROOT, "potentials", "sea_ice.coulomb"), {})}
LABEL = {"old": "sea_ice.brittle (Ft = sigma_t l h)",
         "gf": "sea_ice_gf.brittle (default: ice_rule toughness)",
         "gfs": "sea_ice_gf.brittle, ice_rule strength",
         "gf02": "sea_ice_gf.brittle, sigma_t 0.2 MPa (l_ch = 1.56 m)",
         "coulomb": "sea_ice.coulomb (bond_style ice/coulomb)"}
SHEET = (50.0, 51.9615)    # the deck's sheet (m): its -var lx, ly defaults
SEEDS = [4871, 11, 22, 33, 44, 55, 66, 77]
LOOP = re.compile(r"^Loop time of\s+([0-9.eE+-]+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps\s+with\s+(\d+)\s+atoms", re.M)
PEAK = re.compile(r"^ICELATTICE indentation: peak mean indentor stress = (\S+) Pa at displacement (\S+) m", re.M)
WALL = re.compile(r"^Total wall time: (\d+):(\d+):(\d+)", re.M)


def run_one(lmp, work, scene, mat, l, seed, dmax, sheet=None):
    name = f"{scene}_{mat}_l{l:g}_s{seed}_d{dmax:g}" + (f"_x{sheet[0]:g}y{sheet[1]:g}" if sheet else "")
    res = os.path.join(work, name + ".json")
    if os.path.exists(res):
        return json.load(open(res))
    dat = os.path.join(work, name + ".dat")
    log = os.path.join(work, "log." + name)
    cmd = [lmp, "-in", DECK, "-log", log, "-screen", "none", "-nocite", "-var", "material", MATERIALS[mat][0],
           "-var", "l", "%g" % l, "-var", "seed", str(seed), "-var", "dmax", "%g" % dmax, "-var", "out", dat,
           "-var", "outevery", str(max(1, int(round(10 * l))))]
    for k, v in MATERIALS[mat][1].items():
        cmd += ["-var", k, v]
    if sheet:
        cmd += ["-var", "lx", "%g" % sheet[0], "-var", "ly", "%g" % sheet[1]]
    if scene == "paper":
        cmd += ["-var", "contacts", "no", "-var", "water", "no", "-var", "clear", "no", "-var", "budget", "no"]
    else:
        cmd += ["-var", "budget", "no"]
    text = open(log).read() if os.path.exists(log) else ""
    if os.path.exists(dat) and PEAK.search(text) and WALL.search(text):
        # a finished run of an earlier invocation: its wall time from its log
        h, mi, se = map(int, WALL.search(text).groups())
        wall = 3600 * h + 60 * mi + se
    else:
        t0 = time.perf_counter()
        p = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        wall = time.perf_counter() - t0
        text = open(log).read() if os.path.exists(log) else p.stdout
        if p.returncode != 0:
            raise RuntimeError(f"run {name} failed:\n" + "\n".join(text.splitlines()[-15:]))
    loop = LOOP.search(text)
    rows = [list(map(float, ln.split())) for ln in open(dat) if ln.strip() and not ln.startswith("#")]
    d = [r[2] for r in rows]
    s = [r[3] for r in rows]
    c = [r[4] for r in rows]
    dfix = min(0.2, dmax)
    i = min(range(len(d)), key=lambda j: abs(d[j] - dfix))
    sus = [sv for dv, sv in zip(d, s) if dv >= 0.3]
    out = dict(name=name, scene=scene, mat=mat, l=l, seed=seed, dmax=dmax, sheet=sheet, wall=wall,
               nodes=int(loop.group(4)), steps=int(loop.group(3)), peak=float(PEAK.search(text).group(1)),
               dpeak=float(PEAK.search(text).group(2)), crack=c[i], dcrack=d[i],
               sustained=(statistics.mean(sus) if sus else None))
    json.dump(out, open(res, "w"))
    os.remove(dat)
    return out


def mse(xs):
    m = statistics.mean(xs)
    return m, (statistics.stdev(xs) / math.sqrt(len(xs)) if len(xs) > 1 else float("nan"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp_ice"))
    ap.add_argument("--scene", choices=("paper", "sustained"), default="paper")
    ap.add_argument("--levels", type=float, nargs="+", default=[1.0, 0.5, 0.25])
    ap.add_argument("--materials", nargs="+", default=["old", "gf"], choices=list(MATERIALS))
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--dmax", type=float, default=None, help="displacement to run to (m); default 0.2 (paper), 1.0 (sustained)")
    ap.add_argument("--np", type=int, default=2, help="runs at a time")
    ap.add_argument("--extra", nargs="*", default=[], metavar="MAT:L:SEEDS",
                    help="further runs of material MAT at spacing L with the first SEEDS seeds (e.g. gf:0.125:4)")
    ap.add_argument("--sheet", type=float, nargs=2, default=None, metavar=("LX", "LY"),
                    help="sheet width and length (m) instead of the deck's %g m x %g m" % SHEET)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--work", default=os.path.join(ROOT, "bench", "work-resolution"))
    ap.add_argument("--figure", default=os.path.join(ROOT, "doc", "figures", "resolution-peak.png"))
    a = ap.parse_args()
    if a.quick:
        a.levels, a.seeds = [1.0, 0.5], 2
        a.work += "-quick"
        a.figure = os.path.join(a.work, "resolution-peak.png")
    dmax = a.dmax if a.dmax else (0.2 if a.scene == "paper" else 1.0)
    os.makedirs(a.work, exist_ok=True)
    seeds = SEEDS[:a.seeds] if a.seeds <= len(SEEDS) else SEEDS + list(range(1001, 1001 + a.seeds - len(SEEDS)))
    # the most expensive runs first, so that the pool ends evenly
    jobs = [(m, l, s) for m in a.materials for l in a.levels for s in seeds]
    for e in a.extra:
        m, l, n = e.split(":")
        jobs += [(m, float(l), s) for s in seeds[:int(n)] if (m, float(l), s) not in jobs]
    jobs.sort(key=lambda j: j[1])
    t0 = time.perf_counter()
    with ThreadPoolExecutor(max_workers=a.np) as pool:
        futs = [pool.submit(run_one, a.lmp, a.work, a.scene, m, l, s, dmax, a.sheet) for m, l, s in jobs]
        runs = []
        for f in futs:
            r = f.result()
            runs.append(r)
            if r["dpeak"] > 0.8 * dmax:
                print(f"  WARNING: {r['name']} peaks at d = {r['dpeak']:.3f} m, near the run's end (d = {dmax} m): "
                      "a larger peak may lie beyond it; run to a larger --dmax", flush=True)
            print(f"  {r['name']}: peak {r['peak']/1e6:.3f} MPa, crack/area {r['crack']:.4f} 1/m, "
                  f"{r['nodes']} nodes x {r['steps']} steps, {r['wall']:.1f} s", flush=True)
    print(f"# {len(runs)} runs, {time.perf_counter()-t0:.0f} s in this invocation, {a.np} at a time; scene {a.scene}, d to {dmax} m; sheet {'%g m x %g m' % tuple(a.sheet or SHEET)}; seeds {' '.join(map(str, seeds))}")
    print()
    cols = "| material | l (m) | w/l | lattices | mean peak (MPa) +- s.e. | change from coarser l | paired change +- s.e. | error vs finest | crack/area at d = %g m (1/m) +- s.e. |" % min(0.2, dmax)
    if a.scene == "sustained":
        cols += " mean stress d >= 0.3 m (MPa) +- s.e. | its error vs finest |"
    cols += " nodes x steps | wall per run (s, median) |"
    print(cols)
    print("|" + " --- |" * (cols.count("|") - 1))
    summary = {}
    for m in a.materials:
        levels = sorted({r["l"] for r in runs if r["mat"] == m})
        finest = min(levels)
        byl = {l: [r for r in runs if r["mat"] == m and r["l"] == l] for l in levels}
        fin_peak = mse([r["peak"] for r in byl[finest]])[0]
        fin_sus = mse([r["sustained"] for r in byl[finest]])[0] if a.scene == "sustained" else None
        prev = prevl = None
        for l in sorted(levels, reverse=True):
            rs = byl[l]
            pk, pke = mse([r["peak"] for r in rs])
            cr, cre = mse([r["crack"] for r in rs])
            change = "-" if prev is None else "%+.1f %%" % (100 * (pk / prev - 1))
            paired = "-"
            if prevl is not None:
                coarse = {r["seed"]: r["peak"] for r in byl[prevl]}
                ch = [r["peak"] / coarse[r["seed"]] - 1 for r in rs if r["seed"] in coarse]
                if len(ch) > 1:
                    c, ce = mse(ch)
                    paired = "%+.1f +- %.1f %% (%d)" % (100 * c, 100 * ce, len(ch))
            err = "%+.1f %%" % (100 * (pk / fin_peak - 1))
            line = f"| {m} | {l:g} | {6/l:g} | {len(rs)} | {pk/1e6:.3f} +- {pke/1e6:.3f} | {change} | {paired} | {err} | {cr:.4f} +- {cre:.4f} |"
            if a.scene == "sustained":
                su, sue = mse([r["sustained"] for r in rs])
                line += f" {su/1e6:.4f} +- {sue/1e6:.4f} | {(su - fin_sus)/1e6:+.4f} MPa |"
            ns = statistics.median([r["nodes"] * r["steps"] for r in rs])
            wl = statistics.median([r["wall"] for r in rs])
            line += f" {ns:.3g} | {wl:.1f} |"
            print(line)
            summary[(m, l)] = (pk, pke)
            prev, prevl = pk, l
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.ticker
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for m, mk in zip(a.materials, "osd^v"):
            ls = sorted(l for (mm, l) in summary if mm == m)
            ax.errorbar(ls, [summary[(m, l)][0] / 1e6 for l in ls], yerr=[0.0 if math.isnan(summary[(m, l)][1]) else summary[(m, l)][1] / 1e6 for l in ls],
                        marker=mk, capsize=3, label=LABEL[m])
            for l in ls:
                ax.plot([l] * len([r for r in runs if r["mat"] == m and r["l"] == l]),
                        [r["peak"] / 1e6 for r in runs if r["mat"] == m and r["l"] == l], ".", color="grey", ms=3)
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        allls = sorted({l for (_, l) in summary})
        ax.set_xticks(allls)
        ax.set_xticklabels([f"{l:g}" for l in allls])
        ax.set_xlabel("lattice spacing l (m)")
        ax.set_ylabel("peak mean indentor stress (MPa)")
        sheet = "%g m x %g m sheet, " % tuple(a.sheet) if a.sheet else ""
        ax.set_title(f"w = 6 m, h = 1 m, {sheet}to d = {dmax:g} m; mean +- s.e. (grey: each lattice)", fontsize=9)
        ax.legend(fontsize=8)
        fig.tight_layout()
        os.makedirs(os.path.dirname(a.figure), exist_ok=True)
        fig.savefig(a.figure, dpi=120)
        print(f"\nfigure: {os.path.relpath(a.figure, ROOT)}")
    except ImportError:
        pass


if __name__ == "__main__":
    main()
