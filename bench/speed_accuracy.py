#!/usr/bin/python3
"""Speed against accuracy of the brittle plane indentation.

Runs examples/indentation/in.indentation (sea ice, sigma_t = 0.4 MPa, a 50 m x 52 m
sheet, a 6 m indentor, to an indentation of 0.2 m; every peak is before 0.15 m)
through its -var options, and varies one setting at a time from the paper's
(l = 1 m, dt = 1.78e-4 s = 0.2456 dt_crit, v = 0.11 m/s, b = 28 kN s/m):

  dt   dt/dt_crit = 0.05, 0.1, 0.2456 (the paper's 1.78e-4 s), 0.5, 0.8, with the
       deck's indentor penalty kn = 1e10 N/m, and again with kn = 2e9 N/m
       (dt_crit = sqrt(2/3) sqrt(m/k) = 7.248e-4 s of the regular lattice);
       reference: the smallest step, paired per seed
  res  lattice spacing l = 2, 1, 0.5, 0.25 m on the same 50 m x 52 m sheet (25 x 30 to
       200 x 240 nodes), the same continuum: k = sqrt(3)/2 E h (independent of l in
       2-D), Ft = sigma_t l h, node mass rho h sqrt(3)/2 l^2, b and kn as in the deck;
       dt = 1.78e-4 s x l/(1 m) (the same fraction of dt_crit, which scales with l);
       reference: the finest lattice (different lattices per l: unpaired)
  res_K  the same lattices with sigma_t = 0.4 MPa (l / 1 m)^(-1/2): a strength that keeps
       the lattice's fracture toughness (~ sigma_t sqrt(l)) fixed instead of sigma_t
  floor  the paper's step and the paper's step x (1 + 1e-4), a change that alters nothing
       physical: the floor below which paired differences mean nothing (the run is chaotic)
  v    ice velocity 0.011, 0.055, 0.11, 0.275, 0.55, 1.1 m/s; reference: 0.011 m/s,
       paired per seed
  b    dashpot b = 0, 2.8e3, 2.8e4 (paper), 2.8e5 N s/m and 1.2556e6 N s/m, the critical
       damping of one bond 2 sqrt(k m/2); reference: the paper's b (a model parameter,
       not a numerical one: no accuracy target)

over several lattice seeds (the jitter), interleaved seed by seed (all settings of one
seed, then the next), so that the wall-time ratios come from one invocation. The deck's
output is sampled every 1.78e-3 s (10 steps at the paper's dt; -var outevery), and for
v > 0.11 m/s every 0.2 mm of displacement, so that the peak (the largest sample) is
taken on the same grid everywhere.

For every run: peak mean indentor stress, displacement at the peak, crack length per
unit area at the peak, at d = 0.1 m and at d = 0.2 m (the end), broken bonds, wall time
(the whole process) and LAMMPS's loop time, nodes x steps. For every setting: mean and
standard deviation over the seeds, the paired relative difference to the reference
(mean, standard error, RMS), and the median wall-time ratio to the paper's setting of
the same seed. Then the recommendation table. Prints Markdown tables, writes them to
<work>/speed_accuracy.md, the per-run data to <work>/runs.json, and the figures
doc/figures/speed-*.png.

  /usr/bin/python3 bench/speed_accuracy.py            # full study (8-24 seeds; about 28 min on 1 core)
  /usr/bin/python3 bench/speed_accuracy.py --quick    # reduced (2 seeds, fewer settings; about 70 s)
  /usr/bin/python3 bench/speed_accuracy.py --no-run   # tables and figures from <work>/runs.json

Options: --lmp (default build/lmp_ice), --work DIR (default bench/work-speed, or
bench/work-speed-quick with --quick), --seeds, --figdir (default doc/figures; with
--quick: <work>), --studies floor,dt,res,v,b, --jobs N (runs at once; default 1: timings).
Debian's /usr/bin/python3 with numpy and matplotlib.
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

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DECK = os.path.join(ROOT, "examples", "indentation", "in.indentation")
MATERIAL = os.path.join(ROOT, "potentials", "sea_ice.brittle")

# material (potentials/sea_ice.brittle) at l = h = 1 m
K = 1.0e9
RHO = 910.0
M1 = RHO * math.sqrt(3.0) / 2.0          # node mass at l = 1 m (788.083 kg)
DTCRIT1 = math.sqrt(2.0 / 3.0) * math.sqrt(M1 / K)   # 7.248e-4 s at l = 1 m
DT_PAPER = 1.78e-4
B_PAPER = 2.8e4
B_CRIT = 2.0 * math.sqrt(K * M1 / 2.0)   # critical damping of one bond (reduced mass m/2)
KWALL = 1.0e10
V_PAPER = 0.11
JITTER_DECK = 0.15                        # in.indentation's lattice irregularity (l)
SAMPLE_T = 10 * DT_PAPER                  # 1.78e-3 s between samples
SAMPLE_D = 10 * DT_PAPER * V_PAPER        # 0.196 mm
DMAX = 0.2
D_FIXED = 0.1
SIGT = 0.4e6
SEEDS_FULL = [4871, 11, 22, 33, 44, 55, 66, 77]
# more lattices for the paired studies of the numerical settings (floor, dt, v)
SEEDS_MORE = [88, 99, 111, 222] + list(range(1001, 1013))
PAPER = dict(l=1.0, dtr=DT_PAPER / DTCRIT1, v=V_PAPER, b=B_PAPER, kwall=KWALL)


def outevery(dt, v):
    """steps between samples: every SAMPLE_T, and every SAMPLE_D of displacement when faster."""
    return max(1, int(round(min(SAMPLE_T, SAMPLE_D / v) / dt)))


def setting(l=1.0, dtr=None, v=V_PAPER, b=B_PAPER, kwall=KWALL, sigt=SIGT, dtfactor=1.0):
    """dtfactor: the step times this factor (the chaos floor: 1 + 1e-4 changes nothing physical)."""
    if dtr is None:
        dtr = DT_PAPER / DTCRIT1
    dt = dtr * DTCRIT1 * l
    if abs(dtr - DT_PAPER / DTCRIT1) < 1e-9:
        dt = DT_PAPER * l
    dt *= dtfactor
    nx = int(round(50.0 / l))
    ny = int(round(60.0 / l))
    return dict(l=l, dtr=dtr, dt=dt, v=v, b=b, kwall=kwall, nx=nx, ny=ny, sigt=sigt,
                outevery=outevery(dt / dtfactor, v), dtfactor=dtfactor)


def key(s, seed):
    st = "" if s["sigt"] == SIGT else "_sigt%.6g" % s["sigt"]
    if s.get("dtfactor", 1.0) != 1.0:
        st += "_dtx%.8g" % s["dtfactor"]
    if "dmax" in s:                            # a run length of its own (bench/strength_scaling.py)
        st += "_dmax%g" % s["dmax"]
    for k, v in sorted(s.get("extra", {}).items()):   # further -var options: part of the name
        st += "_%s%s" % (k, v)
    return "l%g_dtr%.4g_v%g_b%g_kw%g%s_seed%d" % (s["l"], s["dtr"], s["v"], s["b"], s["kwall"], st, seed)


def studies(quick):
    """{study: (list of (label, setting), index of the reference, seeds)}"""
    if quick:
        dtrs, dtrs_k, ls, vs, bs = [0.1, None, 0.5, 0.8], [], [2.0, 1.0, 0.5], [0.055, 0.11, 0.55], \
            [0.0, B_PAPER]
    else:
        dtrs, dtrs_k = [0.05, 0.1, None, 0.5, 0.8], [0.05, None, 0.5, 0.8]
        ls, vs = [2.0, 1.0, 0.5, 0.25], [0.011, 0.055, 0.11, 0.275, 0.55, 1.1]
        bs = [0.0, 2.8e3, B_PAPER, 2.8e5, B_CRIT]
    st = {}
    # the floor of paired differences: the paper's step made 1e-4 (relative) longer
    st["floor"] = ([("1.78e-4 s", setting()), ("1.78e-4 s x (1 + 1e-4)", setting(dtfactor=1.0001))], 0)
    st["dt"] = ([("%.4g" % (r if r else DT_PAPER / DTCRIT1), setting(dtr=r)) for r in dtrs], 0)
    if dtrs_k:
        st["dt_kw2e9"] = ([("%.4g" % (r if r else DT_PAPER / DTCRIT1), setting(dtr=r, kwall=2.0e9))
                           for r in dtrs_k], 0)
    st["res"] = ([("%g" % l, setting(l=l)) for l in ls], len(ls) - 1)
    # the same with a strength that keeps the lattice's fracture toughness (~ Ft / sqrt(l))
    # fixed: sigma_t = 0.4 MPa x (l / 1 m)^(-1/2), i.e. Ft = 0.4 MN x sqrt(l / 1 m) h
    st["res_K"] = ([("%g" % l, setting(l=l, sigt=SIGT / math.sqrt(l))) for l in ls], len(ls) - 1)
    st["v"] = ([("%g" % v, setting(v=v)) for v in vs], 0)
    st["b"] = ([("%g" % b, setting(b=b)) for b in bs], [i for i, b in enumerate(bs) if b == B_PAPER][0])
    return st


def material_file(work, b):
    if b == B_PAPER:
        return MATERIAL
    path = os.path.join(work, "sea_ice_bh%g.brittle" % b)
    with open(MATERIAL) as f:
        text = f.read()
    new, n = re.subn(r"(?m)^variable ice_bh .*$", "variable ice_bh   equal %.10g   # speed_accuracy.py" % b, text)
    if n != 1:
        sys.exit("speed_accuracy.py: no ice_bh line in " + MATERIAL)
    with open(path, "w") as f:
        f.write(new)
    return path


LOOP = re.compile(r"^Loop time of\s+([0-9.eE+-]+)\s+on\s+(\d+)\s+procs\s+for\s+(\d+)\s+steps\s+with\s+(\d+)\s+atoms",
                  re.M)
PEAK = re.compile(r"^ICELATTICE indentation: peak mean indentor stress = (\S+) Pa at displacement (\S+) m", re.M)


def run_one(lmp, work, s, seed):
    name = key(s, seed)
    dat = os.path.join(work, "runs", name + ".dat")
    log = os.path.join(work, "runs", "log." + name)
    cmd = [lmp, "-in", DECK, "-log", log, "-screen", "none", "-nocite",
           "-var", "material", material_file(work, s["b"]), "-var", "sigt", "%.8g" % s["sigt"],
           "-var", "l", "%g" % s["l"], "-var", "nx", str(s["nx"]), "-var", "ny", str(s["ny"]),
           "-var", "dt", "%.10g" % s["dt"], "-var", "v", "%g" % s["v"], "-var", "dmax", "%g" % s.get("dmax", DMAX),
           "-var", "kwall", "%g" % s["kwall"], "-var", "seed", str(seed),
           "-var", "outevery", str(s["outevery"]), "-var", "out", dat,
           # the paper's scene up to the first peak: no contacts, water drag or clearing
           "-var", "contacts", "no", "-var", "water", "no", "-var", "clear", "no", "-var", "budget", "no"]
    for k, v in s.get("extra", {}).items():   # further -var options of the deck (bench/inertia.py: ramp, jitter)
        cmd += ["-var", k, str(v)]
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, cwd=os.path.join(work, "runs"), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True)
    wall = time.perf_counter() - t0
    text = open(log).read() if os.path.exists(log) else proc.stdout
    if proc.returncode != 0:
        err = [ln for ln in text.splitlines() if "ERROR" in ln]
        return dict(key=name, seed=seed, failed=True, error=(err[-1] if err else proc.stdout[-500:]),
                    wall=wall, **s)
    loop = LOOP.search(text)
    a = np.loadtxt(dat, comments="#")   # TimeStep t d stress crack broken
    d, stress, crack, nb = a[:, 2], a[:, 3], a[:, 4], a[:, 5]
    i = int(np.argmax(stress))
    return dict(key=name, seed=seed, failed=False, wall=wall, loop=float(loop.group(1)),
                steps=int(loop.group(3)), nodes=int(loop.group(4)),
                peak=float(stress[i]), dpeak=float(d[i]), crack_peak=float(crack[i]),
                crack_d01=float(np.interp(D_FIXED, d, crack)), crack_end=float(crack[-1]),
                broken_end=int(nb[-1]), d_end=float(d[-1]),
                curve=[d[::max(1, len(d) // 400)].tolist(), stress[::max(1, len(d) // 400)].tolist()], **s)


def rel(a, b):
    return (a - b) / b


def paired_change(xs, ys):
    """relative change of the mean of ys against that of xs (the same lattices, in order),
    and its standard error from the per-lattice differences over the mean of xs."""
    mx = statistics.mean(xs)
    diff = [(y - x) / mx for x, y in zip(xs, ys)]
    se = statistics.stdev(diff) / math.sqrt(len(diff)) if len(diff) > 1 else float("nan")
    return statistics.mean(diff), se


def summarize(runs, items, iref, seeds, paired, metric):
    """per setting: mean, std, paired diff vs reference (mean, se, rms) of `metric`."""
    byk = {r["key"]: r for r in runs}
    ref_label, ref_s = items[iref]
    out = []
    for label, s in items:
        vals, diffs, walls, wref, ns, failed = [], [], [], [], [], []
        for seed in seeds:
            r = byk.get(key(s, seed))
            rr = byk.get(key(ref_s, seed))
            rp = byk.get(key(setting(), seed))
            if r is None:
                continue
            if r["failed"]:
                failed.append(seed)
                continue
            vals.append(r[metric])
            walls.append(r["wall"])
            ns.append(r["nodes"] * r["steps"])
            if rp is not None and not rp["failed"]:
                wref.append(r["wall"] / rp["wall"])
            if paired and rr is not None and not rr["failed"]:
                diffs.append(rel(r[metric], rr[metric]))
        row = dict(label=label, n=len(vals), failed=failed, s=s)
        if vals:
            row["mean"] = statistics.mean(vals)
            row["std"] = statistics.stdev(vals) if len(vals) > 1 else float("nan")
            row["wall"] = statistics.median(walls)
            row["wall_ratio"] = statistics.median(wref) if wref else float("nan")
            row["nodesteps"] = statistics.median(ns)
        if paired and diffs:
            row["dmean"] = statistics.mean(diffs)
            row["dse"] = statistics.stdev(diffs) / math.sqrt(len(diffs)) if len(diffs) > 1 else float("nan")
            row["drms"] = math.sqrt(sum(x * x for x in diffs) / len(diffs))
            row["dmaxabs"] = max(abs(x) for x in diffs)
        elif not paired and vals:
            # unpaired: difference of the means, its standard error from both spreads
            ref_vals = [byk[key(ref_s, sd)][metric] for sd in seeds
                        if key(ref_s, sd) in byk and not byk[key(ref_s, sd)]["failed"]]
            if ref_vals:
                mr = statistics.mean(ref_vals)
                row["dmean"] = rel(row["mean"], mr)
                var = (row["std"] ** 2 / len(vals) if len(vals) > 1 else 0.0) + \
                      (statistics.stdev(ref_vals) ** 2 / len(ref_vals) if len(ref_vals) > 1 else 0.0)
                row["dse"] = math.sqrt(var) / mr
        out.append(row)
    return out


def fmt(x, f="%.3f"):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f % x


def pct(x):
    return fmt(None if x is None else 100.0 * x, "%+.1f %%")


def tables(runs, st, seeds_of, lines):
    def p(s=""):
        print(s)
        lines.append(s)

    titles = {
        "floor": ("chaos floor: the paper's dt and dt x (1 + 1e-4)", "dt", True),
        "dt": ("time step dt/dt_crit (kn = 1e10 N/m, the deck's)", "dt/dt_crit", True),
        "dt_kw2e9": ("time step dt/dt_crit with indentor penalty kn = 2e9 N/m", "dt/dt_crit", True),
        "res": ("lattice spacing l (m), 50 m x 52 m sheet, w = 6 m", "l (m)", False),
        "res_K": ("lattice spacing l (m) with sigma_t = 0.4 MPa (l / 1 m)^(-1/2) (fixed lattice toughness)", "l (m)", False),
        "v": ("ice velocity v (m/s)", "v (m/s)", True),
        "b": ("dashpot b (N s/m)", "b (N s/m)", True),
    }
    summaries = {}
    for name, (items, iref) in st.items():
        seeds = seeds_of[name]
        title, col, paired = titles[name]
        sm = {m: summarize(runs, items, iref, seeds, paired, m)
              for m in ("peak", "dpeak", "crack_peak", "crack_d01", "crack_end")}
        summaries[name] = sm
        p("")
        p("### %s: %s (reference %s = %s; seeds %s)" % (name, title, col, items[iref][0],
                                                          " ".join(map(str, seeds))))
        p("")
        extra = " | w/l" if name.startswith("res") else ""
        p("| %s%s | runs | peak (MPa) mean +- std | %s peak | %s RMS / max per seed | d at peak (m) | crack/area at peak (1/m) | %s | crack/area at d = 0.1 m | %s | crack/area at d = 0.2 m | nodes x steps | wall (s) | wall / paper's |" % (
            col, extra, "paired diff" if paired else "diff of means",
            "paired" if paired else "(paired only)", "diff", "diff"))
        p("| --- " * (14 + (1 if name.startswith("res") else 0)) + "|")
        for i, row in enumerate(sm["peak"]):
            if row["n"] == 0:
                p("| %s%s | 0 (failed: %s) |" % (row["label"], extra and " | %g" % (6.0 / row["s"]["l"]),
                                                  " ".join(map(str, row["failed"]))) + " - |" * 11)
                continue
            cp, c1, ce, dp = sm["crack_peak"][i], sm["crack_d01"][i], sm["crack_end"][i], sm["dpeak"][i]
            fl = " (%d failed)" % len(row["failed"]) if row["failed"] else ""
            p("| %s%s | %d%s | %.3f +- %.3f | %s +- %s | %s | %.4f | %.4f +- %.4f | %s | %.4f +- %.4f | %s | %.4f | %.3g | %.2f | %.2f |" % (
                row["label"] + (" (ref)" if i == st[name][1] else ""),
                (" | %g" % (6.0 / row["s"]["l"])) if name.startswith("res") else "",
                row["n"], fl, row["mean"] / 1e6, row["std"] / 1e6,
                pct(row.get("dmean")), fmt(100 * row["dse"] if "dse" in row else None, "%.1f %%"),
                ("%s / %s" % (fmt(100 * row["drms"], "%.1f %%"), fmt(100 * row["dmaxabs"], "%.1f %%")))
                if "drms" in row else "-",
                dp["mean"], cp["mean"], cp["std"], pct(cp.get("dmean")), c1["mean"], c1["std"],
                pct(c1.get("dmean")), ce["mean"], row["nodesteps"], row["wall"], row["wall_ratio"]))
        fails = [r for r in runs if r["failed"] and any(r["key"] == key(s, sd) for _, s in items for sd in seeds)]
        for r in fails:
            p("")
            p("Failed: %s: %s" % (r["key"], r["error"].strip()))
    return summaries


def recommend(summaries, lines, targets=(0.01, 0.05, 0.10)):
    """for each target on the peak: the cheapest dt and v whose bias, |paired mean difference to
    the converged reference| + its standard error, is within the target, the lattice spacing
    likewise (res_K: unpaired), and the number of lattice seeds whose mean has a standard error
    within the target; the cost relative to one run at the paper's settings."""
    def p(s=""):
        print(s)
        lines.append(s)

    knobs = [("dt", "dt/dt_crit"), ("v", "v (m/s)")]   # at l = 1 m: l is part of the model (see res, res_K)
    p("")
    p("### Recommendation (peak mean indentor stress)")
    p("")
    p("At l = 1 m (the lattice spacing is part of the model: see the res and res_K tables). "
      "Rule: a value of dt or v meets a target when |mean difference to the converged "
      "reference| + its standard error <= target (paired over the seeds); of those the cheapest (fewest nodes x steps). "
      "'ref' = only the reference itself is shown to be within the target (the study's standard "
      "error is too large to show a cheaper one). Seeds: lattices whose mean peak has a standard "
      "error <= target, N = (CV / target)^2 with CV = std / mean of the peak over the seeds at the "
      "paper's settings. Cost: N x the product of the chosen settings' median wall-time ratios to the "
      "paper's settings (one run at the paper's settings = 1); nodes x steps relative in brackets.")
    p("")
    base = summaries["dt"]["peak"] if "dt" in summaries else None
    paper_row = [r for r in base if r["n"] and _is_paper(r["s"])][0] if base else None
    cv = paper_row["std"] / paper_row["mean"] if paper_row else float("nan")
    p("CV of the peak over %d seeds at the paper's settings: %.1f %%." % (paper_row["n"], 100 * cv))
    p("")
    p("| target | dt/dt_crit (bias +- s.e.; wall [nodes x steps] / paper's) | v (m/s) | seeds | cost (seeds x cost per run / one run at the paper's settings) |")
    p("| --- | --- | --- | --- | --- |")
    rec = {}
    for t in targets:
        cells, cost, cost_ns = [], 1.0, 1.0
        for name, col in knobs:
            if name not in summaries:
                cells.append("-")
                continue
            rows = [r for r in summaries[name]["peak"] if r["n"] and "dmean" in r]
            ok = [r for r in rows if abs(r["dmean"]) + (0.0 if math.isnan(r.get("dse", float("nan"))) else r["dse"]) <= t]
            ref_ns = [r for r in summaries[name]["peak"] if r["n"] and _is_paper(r["s"])]
            ns0 = ref_ns[0]["nodesteps"] if ref_ns else float("nan")
            if not ok:
                cells.append("none measured")
                cost = cost_ns = float("nan")
                continue
            best = min(ok, key=lambda r: (r["nodesteps"], r["wall_ratio"]))
            isref = abs(best.get("dse", 1.0)) < 1e-12 and abs(best["dmean"]) < 1e-12
            cells.append("%s%s (%s +- %s; %.2fx [%.2fx])" % (
                best["label"], " ref" if isref else "", pct(best["dmean"]), fmt(100 * best["dse"], "%.1f %%"),
                best["wall_ratio"], best["nodesteps"] / ns0))
            cost *= best["wall_ratio"]
            cost_ns *= best["nodesteps"] / ns0
            rec.setdefault(t, {})[name] = best["label"]
        nseeds = int(math.ceil((cv / t) ** 2))
        p("| %g %% | %s | %d | %.3gx [%.3gx] |" % (100 * t, " | ".join(cells), nseeds, nseeds * cost, nseeds * cost_ns))
    return rec


def _is_paper(s):
    return abs(s["l"] - 1.0) < 1e-9 and abs(s["dt"] - DT_PAPER) < 1e-12 and s["v"] == V_PAPER \
        and s["b"] == B_PAPER and s["kwall"] == KWALL


def figures(runs, st, summaries, seeds_of, figdir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(figdir, exist_ok=True)
    byk = {r["key"]: r for r in runs}
    made = []

    def panel(name, xfun, xlabel, fname, logx=False, symlog=False, extra=None):
        if name not in summaries:
            return
        items, iref = st[name]
        seeds = seeds_of[name]
        fig, ax = plt.subplots(1, 3, figsize=(15, 4.3))
        overlay = {"dt": "dt_kw2e9", "res": "res_K"}.get(name)
        labels = {"dt": "kn = 1e10 N/m", "dt_kw2e9": "kn = 2e9 N/m", "res": "sigma_t = 0.4 MPa",
                  "res_K": "sigma_t = 0.4 MPa (l/1 m)^-1/2"}
        for nm, mk in ([(name, "o-")] + ([(overlay, "s--")] if overlay in st else [])):
            its, _ = st[nm]
            sm = summaries[nm]
            lab = labels.get(nm) if overlay in st else None
            xs = [xfun(s) for _, s in its]
            for seed in seeds:
                ys = [byk[key(s, seed)]["peak"] / 1e6 if key(s, seed) in byk and not byk[key(s, seed)]["failed"]
                      else np.nan for _, s in its]
                ax[0].plot(xs, ys, mk[0] + "-", color="0.8" if nm == name else "0.9", lw=0.8, ms=3, zorder=1)
            m = np.array([r.get("mean", np.nan) for r in sm["peak"]]) / 1e6
            e = np.array([r.get("std", np.nan) for r in sm["peak"]]) / 1e6
            ax[0].errorbar(xs, m, yerr=e, fmt=mk, capsize=3, label=(lab + ", " if lab else "") + "mean +- std",
                           zorder=3)
            cm = [np.array([r.get("mean", np.nan) for r in sm[c]]) for c in ("crack_peak", "crack_d01", "crack_end")]
            for c, lb, mkk in zip(cm, ("at the peak", "at d = 0.1 m", "at d = 0.2 m"), ("o", "^", "v")):
                ax[1].plot(xs, c, mkk + ("-" if nm == name else "--"), label=lb + (" (" + lab + ")" if lab else ""))
            w = [r.get("wall_ratio", np.nan) for r in sm["peak"]]
            ax[2].plot(xs, w, mk, label=lab or "wall time")
        from matplotlib.ticker import FixedLocator, FormatStrFormatter, NullLocator
        xt = [xfun(s) for _, s in items]
        for a in ax:
            a.set_xlabel(xlabel)
            if logx:
                a.set_xscale("log")
            if symlog:
                a.set_xscale("symlog", linthresh=1e3)
            a.xaxis.set_major_locator(FixedLocator(xt))
            a.xaxis.set_minor_locator(NullLocator())
            a.xaxis.set_major_formatter(FormatStrFormatter("%.3g"))
            a.grid(alpha=0.3)
        ax[0].set_ylabel("peak mean indentor stress (MPa)")
        ax[0].set_title("peak (grey: single seeds)")
        ax[1].set_ylabel("crack length per unit area (1/m)")
        ax[1].set_title("crack length per area, mean of the seeds")
        ax[2].set_ylabel("wall time / paper's settings")
        ax[2].set_yscale("log")
        ax[2].set_title("cost (median over the seeds)")
        ax[0].legend(fontsize=8)
        ax[1].legend(fontsize=7)
        ax[2].legend(fontsize=8)
        if extra:
            extra(ax)
        fig.tight_layout()
        path = os.path.join(figdir, fname)
        fig.savefig(path, dpi=90)
        plt.close(fig)
        made.append(path)

    def dtcrit_line(ax):
        for a in ax[:2]:
            a.axvline(DT_PAPER / DTCRIT1, color="k", lw=0.6, ls=":")

    panel("dt", lambda s: s["dtr"], "dt / dt_crit (dt_crit = 7.248e-4 s)", "speed-dt.png", logx=True,
          extra=dtcrit_line)
    panel("res", lambda s: 6.0 / s["l"], "w / l (w = 6 m; l = 2 ... 0.25 m)", "speed-resolution.png", logx=True)
    panel("v", lambda s: s["v"], "ice velocity v (m/s)", "speed-velocity.png", logx=True)
    panel("b", lambda s: s["b"], "dashpot b (N s/m); critical of one bond 1.26e6", "speed-damping.png", symlog=True)

    # stress-displacement curves, first seed, per study
    seed = seeds_of.get("dt", [4871])[0]
    names = [n for n in ("dt", "res", "v", "b") if n in st]
    fig, ax = plt.subplots(1, len(names), figsize=(4.2 * len(names), 3.8), squeeze=False)
    for a, n in zip(ax[0], names):
        items, _ = st[n]
        sd = seeds_of[n][0]
        for label, s in items:
            r = byk.get(key(s, sd))
            if r and not r["failed"]:
                a.plot(r["curve"][0], np.array(r["curve"][1]) / 1e6, lw=0.9, label="%s = %s" % (
                    {"dt": "dt/dt_crit", "res": "l (m)", "v": "v (m/s)", "b": "b (N s/m)"}[n], label))
        a.set_xlabel("displacement (m)")
        a.set_ylabel("mean indentor stress (MPa)")
        a.set_title("%s, seed %d" % ({"dt": "time step", "res": "lattice spacing (sigma_t fixed)",
                                       "v": "loading speed", "b": "dashpot"}[n], sd))
        a.set_xlim(0, 0.15)
        a.legend(fontsize=7)
        a.grid(alpha=0.3)
    fig.tight_layout()
    path = os.path.join(figdir, "speed-curves.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    made.append(path)
    return made


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lmp", default="build/lmp_ice")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--work", default=None)
    ap.add_argument("--seeds", default=None, help="space- or comma-separated lattice seeds")
    ap.add_argument("--res-seeds", type=int, default=4, help="seeds (the first N) for the resolution study (default 4)")
    ap.add_argument("--dtv-seeds", type=int, default=None,
                    help="seeds for the floor, dt (kn = 1e10) and v studies (default 24; --quick 2): "
                         "the seeds, then 88 99 111 222 1001 ...")
    ap.add_argument("--figdir", default=None)
    ap.add_argument("--studies", default="floor,dt,res,v,b")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--no-run", action="store_true", help="only tables and figures from <work>/runs.json")
    ap.add_argument("--reuse", action="store_true", help="keep the runs already in <work>/runs.json")
    args = ap.parse_args()

    lmp = args.lmp if os.path.isabs(args.lmp) else (args.lmp if os.path.exists(args.lmp) else os.path.join(ROOT, args.lmp))
    lmp = os.path.abspath(lmp)
    work = os.path.abspath(args.work or os.path.join(HERE, "work-speed-quick" if args.quick else "work-speed"))
    figdir = os.path.abspath(args.figdir or (work if args.quick else os.path.join(ROOT, "doc", "figures")))
    os.makedirs(os.path.join(work, "runs"), exist_ok=True)
    seeds = [int(x) for x in re.split(r"[ ,]+", args.seeds.strip())] if args.seeds else \
        (SEEDS_FULL[:2] if args.quick else SEEDS_FULL)
    want = args.studies.split(",")
    st = {n: v for n, v in studies(args.quick).items() if n.split("_")[0] in want}
    ndtv = args.dtv_seeds if args.dtv_seeds is not None else (len(seeds) if args.quick or args.seeds else 24)
    more = seeds + [x for x in SEEDS_MORE if x not in seeds]
    seeds_of = {n: (seeds[:min(args.res_seeds, len(seeds))] if n.startswith("res") else
                    more[:max(ndtv, len(seeds))] if n in ("floor", "dt", "v") else seeds) for n in st}
    all_seeds = []
    for n in st:
        all_seeds += [x for x in seeds_of[n] if x not in all_seeds]
    dbfile = os.path.join(work, "runs.json")

    runs = []
    if args.no_run or args.reuse:
        if os.path.exists(dbfile):
            runs = json.load(open(dbfile))
        elif args.no_run:
            sys.exit("speed_accuracy.py: no %s" % dbfile)
    t_start = time.perf_counter()
    if not args.no_run:
        have = {r["key"] for r in runs}
        todo = []
        for seed in all_seeds:                     # interleaved: seed by seed
            for n, (items, _) in st.items():
                if seed not in seeds_of[n]:
                    continue
                for _, s in items:
                    k = key(s, seed)
                    if k not in have and k not in [key(x, sd) for x, sd in todo]:
                        todo.append((s, seed))
        print("# speed_accuracy.py: %s, %d runs, seeds %s, work %s, %d job(s); started %s" % (
            lmp, len(todo), " ".join(map(str, all_seeds)), work, args.jobs, time.strftime("%Y-%m-%d %H:%M:%S")),
            flush=True)

        def task(i_item):
            i, (s, seed) = i_item
            r = run_one(lmp, work, s, seed)
            msg = ("failed: " + r["error"].strip()[:120]) if r["failed"] else \
                "peak %.3f MPa at %.4f m, crack/area %.4f, %.1f s (%d nodes, %d steps)" % (
                    r["peak"] / 1e6, r["dpeak"], r["crack_peak"], r["wall"], r["nodes"], r["steps"])
            print("#  %3d/%d %-46s %s" % (i + 1, len(todo), r["key"], msg), flush=True)
            return r

        if args.jobs > 1:
            with ThreadPoolExecutor(args.jobs) as ex:
                new = list(ex.map(task, enumerate(todo)))
        else:
            new = [task(x) for x in enumerate(todo)]
        runs += new
        with open(dbfile, "w") as f:
            json.dump(runs, f)
    t_total = time.perf_counter() - t_start

    lines = ["# speed_accuracy.py results (%s)" % time.strftime("%Y-%m-%d %H:%M"), "",
             "LAMMPS binary: %s; seeds %s; dmax %g m; sigma_t %g MPa; runs this invocation: %.0f s" % (
                 lmp, " ".join(map(str, seeds)), DMAX, SIGT / 1e6, t_total)]
    print("\n".join(lines))
    summaries = tables(runs, st, seeds_of, lines)
    recommend(summaries, lines)
    made = figures(runs, st, summaries, seeds_of, figdir)
    lines += ["", "Figures: " + " ".join(os.path.relpath(x, ROOT) for x in made)]
    print(lines[-1])
    with open(os.path.join(work, "speed_accuracy.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("# speed_accuracy.py: %.0f s of runs; tables in %s" % (t_total, os.path.join(work, "speed_accuracy.md")))


if __name__ == "__main__":
    main()
