#!/usr/bin/python3
"""How the brittle indentation peak scales with the tensile strength.

The similarity law. Up to its first broken bond the brittle lattice of in.indentation
(linear springs k, linear dashpots b, a linear penalty indentor, driven edges) has no
stress scale but the element strength Ft = sigma_t l h: multiply Ft and the driving
velocity v by lambda, and the motion with every displacement (from the jittered start),
velocity and force multiplied by lambda satisfies the same equations at the same times
(exactly for the dashpot, the threshold and the penalty on the indentor's face; to first
order in the strain for the springs, whose elongation is linear in the displacements
only for small rotations). If that held to the peak, peak / sigma_t would depend on
v / sigma_t alone, and doubling the strength at fixed v would be halving v at fixed
strength. This script measures how far it holds.

Parts (--parts, default both):
  similarity  lattice seeds 1..N (--seeds, default 100) at one v / sigma_t:
              (0.2 MPa, 0.0275 m/s), (0.4 MPa, 0.055 m/s), (0.8 MPa, 0.11 m/s), and
              (0.4 MPa, 0.11 m/s). Prints (1) before the first broken bond, how much the
              stress curve of a run divided by lambda differs from the one before it in
              that chain; (2) the mean peak / sigma_t of each (equal if the law held to
              the peak); (3) the paired changes (per seed; the fracture is chaotic, a
              change of 1e-4 in the step moves one peak by about 12 %, so the means over
              the seeds are compared): the law along the chain, halving v at 0.4 MPa,
              and doubling the strength at 0.11 m/s split into the two.
  jitter      peak against sigma_t = 0.2 ... 1.0 MPa for lattice irregularities
              +-0.0 ... 0.3 l (--jitters, --sigts; seeds 1..--jseeds, default 8), the
              paper's v, b, dt; table of mean (range) and peak / sigma_t; figure
              doc/figures/strength-jitter.png with the field ranges.

  /usr/bin/python3 bench/strength_scaling.py                   # both: about 13 min with 2 runs at once
  /usr/bin/python3 bench/strength_scaling.py --parts similarity --seeds 20
  /usr/bin/python3 bench/strength_scaling.py --no-run          # tables from <work>/runs.json

Options: --lmp (default build/lmp_ice), --work (default bench/work-strength), --jobs
(default 2), --figdir (default doc/figures). Runs already in <work>/runs.json are not
repeated. Debian's /usr/bin/python3 with numpy and matplotlib.
"""

import argparse
import json
import os
import statistics
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import speed_accuracy as sa  # noqa: E402

FIELD_SEA = (3.0, 6.1)      # Croasdale 1970, MPa: the field range for 0.2-0.6 MPa
FIELD_FRESH = (5.4, 9.0)    # Miller et al. 1974, MPa: the field range for 1.0 MPa
CHAIN = [(0.2e6, 0.0275), (0.4e6, 0.055), (0.8e6, 0.11)]   # one v / sigma_t: similar if the law holds


def dmax_for(sigt):
    """run length: every peak of the deck's sheet is before 0.25 m per MPa (+ 0.05 m)."""
    return round(0.05 + 0.25 * sigt / 1e6, 3)


def setting(sigt, v, jitter):
    s = sa.setting(v=v, sigt=sigt)
    s["dmax"] = dmax_for(sigt)
    s["extra"] = {"jitter": "%g" % jitter}
    return s


def store_key(seed, s):
    return "%s|%d" % (sa.key(s, seed), seed)


def run_all(a, settings):
    """settings: list of (seed, setting); runs what runs.json lacks, returns {store_key: run}."""
    store = os.path.join(a.work, "runs.json")
    done = {}
    if os.path.exists(store):
        done = {r["store_key"]: r for r in json.load(open(store))}
    todo = [(seed, s) for seed, s in settings if store_key(seed, s) not in done]
    if todo and not a.no_run:
        print(f"strength_scaling.py: {len(todo)} runs ({a.jobs} at once), lmp {a.lmp}", flush=True)

        def one(item):
            seed, s = item
            r = sa.run_one(a.lmp, a.work, s, seed)
            r["store_key"] = store_key(seed, s)
            return r
        with ThreadPoolExecutor(max_workers=a.jobs) as ex:
            for k, r in enumerate(ex.map(one, todo)):
                if r["failed"]:
                    sys.exit(f"strength_scaling.py: run {r['key']} failed: {r['error']}")
                if r["dpeak"] > 0.9 * r["d_end"]:
                    print(f"  warning: {r['key']}: the peak is at {r['dpeak']:.3f} m of {r['d_end']:.3f} m",
                          flush=True)
                done[r["store_key"]] = r
                if (k + 1) % 20 == 0 or k + 1 == len(todo):
                    json.dump(list(done.values()), open(store, "w"))
                    print(f"  {k + 1} of {len(todo)} runs", flush=True)
    return done


def first_break_check(a, sa_run, sb_run, lam):
    """largest |stress_b / lam - stress_a| before the first broken bond of either, over the
    stress reached then; and the time of that first break."""
    pa = os.path.join(a.work, "runs", sa_run["key"] + ".dat")
    pb = os.path.join(a.work, "runs", sb_run["key"] + ".dat")
    if not (os.path.exists(pa) and os.path.exists(pb)):
        return None
    da, db = np.loadtxt(pa, comments="#"), np.loadtxt(pb, comments="#")
    n = min(len(da), len(db))
    da, db = da[:n], db[:n]
    broken = (da[:, 5] > 0) | (db[:, 5] > 0)
    i = int(np.argmax(broken)) if broken.any() else n
    if i < 2:
        return None
    ref = np.abs(da[:i, 3]).max()
    return float(np.abs(db[:i, 3] / lam - da[:i, 3]).max() / ref), float(da[i - 1, 1]), float(ref)


def part_similarity(a):
    seeds = list(range(1, a.seeds + 1))
    chain = [setting(s, v, sa.JITTER_DECK) for s, v in CHAIN]       # the same v / sigma_t
    C = setting(0.4e6, 0.11, sa.JITTER_DECK)                          # 0.4 MPa at the paper's v
    done = run_all(a, [(sd, s) for sd in seeds for s in chain + [C]])
    seeds = [sd for sd in seeds if all(store_key(sd, s) in done for s in chain + [C])]
    if len(seeds) < 2:
        print("similarity: fewer than 2 seeds with all runs")
        return
    rr = [[done[store_key(sd, s)] for sd in seeds] for s in chain]
    rc = [done[store_key(sd, C)] for sd in seeds]
    print(f"\n## Similarity: is (lambda sigma_t, lambda v) = lambda x (sigma_t, v)?  "
          f"(jitter {sa.JITTER_DECK} l, b {sa.B_PAPER:g} N s/m, seeds {seeds[0]}-{seeds[-1]}, {len(seeds)})\n")
    print("Before the first broken bond (stress curves, every sample up to the last one with no broken bond in either run):\n")
    header("pair", "lambda", "first break at t (s)", "stress then (MPa)", "largest difference / stress then: median (max)")
    for i in range(len(chain) - 1):
        lam = chain[i + 1]["sigt"] / chain[i]["sigt"]
        c = [first_break_check(a, x, y, lam) for x, y in zip(rr[i], rr[i + 1])]
        c = [x for x in c if x]
        if c:
            print(f"| {label(chain[i])} -> {label(chain[i + 1])} | {lam:g} | {min(x[1] for x in c):.3f} .. "
                  f"{max(x[1] for x in c):.3f} | {min(x[2] for x in c) / 1e6:.2f} .. {max(x[2] for x in c) / 1e6:.2f} | "
                  f"{statistics.median(x[0] for x in c):.1e} ({max(x[0] for x in c):.1e}) |")
    print("\nThe peaks (mean over the seeds; peak / sigma_t is the same for all rows of one v / sigma_t if the law holds):\n")
    header("sigma_t, v", "v / sigma_t (m/s per MPa)", "mean peak (MPa)", "peak / sigma_t", "mean d at peak (m)", "d / sigma_t (m per MPa)")
    for s, runs in list(zip(chain, rr)) + [(C, rc)]:
        mp = statistics.mean(r["peak"] for r in runs) / 1e6
        md = statistics.mean(r["dpeak"] for r in runs)
        print(f"| {label(s)} | {s['v'] / (s['sigt'] / 1e6):.4g} | {mp:.4f} | {mp / (s['sigt'] / 1e6):.3f} | "
              f"{md:.4f} | {md / (s['sigt'] / 1e6):.4f} |")
    print("\nPaired changes (per seed, over the mean of the first; +- standard error):\n")
    header("comparison", "peak", "displacement at the peak")
    for i in range(len(chain) - 1):
        lam = chain[i + 1]["sigt"] / chain[i]["sigt"]
        d, se = sa.paired_change([r["peak"] for r in rr[i]], [r["peak"] / lam for r in rr[i + 1]])
        dd, sed = sa.paired_change([r["dpeak"] for r in rr[i]], [r["dpeak"] / lam for r in rr[i + 1]])
        print(f"| ({label(chain[i + 1])}) / {lam:g} against ({label(chain[i])}): the law | "
              f"{100 * d:+.2f} % +- {100 * se:.2f} % | {100 * dd:+.2f} % +- {100 * sed:.2f} % |")
    ia = [k for k, s in enumerate(chain) if s["sigt"] == C["sigt"]][0]
    ib = [k for k, s in enumerate(chain) if s["v"] == C["v"] and s["sigt"] == 2 * C["sigt"]][0]
    h, seh = sa.paired_change([r["peak"] for r in rc], [r["peak"] for r in rr[ia]])
    dh, sedh = sa.paired_change([r["dpeak"] for r in rc], [r["dpeak"] for r in rr[ia]])
    print(f"| ({label(chain[ia])}) against ({label(C)}): halving v | {100 * h:+.2f} % +- {100 * seh:.2f} % | "
          f"{100 * dh:+.2f} % +- {100 * sedh:.2f} % |")
    s2, ses2 = sa.paired_change([r["peak"] for r in rc], [r["peak"] / 2 for r in rr[ib]])
    print(f"| ({label(chain[ib])}) / 2 against ({label(C)}): doubling sigma_t at fixed v | "
          f"{100 * s2:+.2f} % +- {100 * ses2:.2f} % | |")
    mc = statistics.mean(r["peak"] for r in rc)
    ma = statistics.mean(r["peak"] for r in rr[ia])
    mb = statistics.mean(r["peak"] for r in rr[ib])
    print(f"\ndoubling sigma_t at {C['v']:g} m/s multiplies the mean peak by {mb / mc:.4f} = 2 x "
          f"{ma / mc:.4f} (halving v) x {mb / 2 / ma:.4f} (what is not similar)")


def header(*cols):
    """a Markdown table's header and separator lines."""
    print("| " + " | ".join(cols) + " |")
    print("|" + " --- |" * len(cols))


def label(s):
    return f"{s['sigt'] / 1e6:g} MPa, {s['v']:g} m/s"


def part_jitter(a):
    jitters = [float(x) for x in a.jitters.split(",")]
    sigts = [float(x) * 1e6 for x in a.sigts.split(",")]
    seeds = list(range(1, a.jseeds + 1))
    sets = {(j, s): setting(s, sa.V_PAPER, j) for j in jitters for s in sigts}
    done = run_all(a, [(sd, sets[k]) for sd in seeds for k in sets])
    print(f"\n## Peak against strength and lattice irregularity (v 0.11 m/s, b 2.8e4 N s/m, seeds "
          f"{seeds[0]}-{seeds[-1]})\n")
    print("| jitter (l) | " + " | ".join(f"{s / 1e6:g} MPa" for s in sigts) +
          " | peak / sigma_t (MPa/MPa) | targets met |")
    print("| --- | " + " | ".join("---" for _ in sigts) + " | --- | --- |")
    table = {}
    for j in jitters:
        cells, ratio, met = [], [], []
        for s in sigts:
            p = [done[store_key(sd, sets[(j, s)])]["peak"] / 1e6 for sd in seeds
                 if store_key(sd, sets[(j, s)]) in done]
            if not p:
                cells.append("-")
                continue
            m = statistics.mean(p)
            table[(j, s)] = (m, min(p), max(p))
            cells.append(f"{m:.2f} ({min(p):.2f}-{max(p):.2f})")
            ratio.append(m / (s / 1e6))
            lo, hi = FIELD_FRESH if s >= 0.999e6 else FIELD_SEA if s <= 0.601e6 else (None, None)
            if lo is not None:
                met.append(f"{s / 1e6:g}{'+' if lo <= m <= hi else '-'}")
        print(f"| {j:g} | " + " | ".join(cells) + f" | {ratio[0]:.1f} .. {ratio[-1]:.1f} | {' '.join(met)} |"
              if ratio else f"| {j:g} | " + " | ".join(cells) + " | - | - |")
    print("\n(targets: 0.2-0.6 MPa in 3.0-6.1, 1.0 MPa in 5.4-9 MPa; + met by the mean, - not)")
    if not table:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    ax.fill_between([0.15, 0.65], *FIELD_SEA, color="tab:blue", alpha=0.15, label="sea ice, Croasdale 1970")
    ax.fill_between([0.95, 1.05], *FIELD_FRESH, color="tab:green", alpha=0.25, label="freshwater, Miller et al. 1974")
    ax.plot([0.2, 0.6], [3.5, 5.0], "k--", lw=1, label="paper, sea ice 3.5-5.0")
    ax.plot([1.0], [7.5], "k*", ms=10, label="paper, 1.0 MPa: 7.5")
    for j in jitters:
        xs = [s / 1e6 for s in sigts if (j, s) in table]
        ys = [table[(j, s)][0] for s in sigts if (j, s) in table]
        lo = [table[(j, s)][0] - table[(j, s)][1] for s in sigts if (j, s) in table]
        hi = [table[(j, s)][2] - table[(j, s)][0] for s in sigts if (j, s) in table]
        ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", ms=4, capsize=2, lw=1.2,
                    label=f"jitter +-{j:g} l" + (" (deck)" if abs(j - sa.JITTER_DECK) < 1e-9 else ""))
    ax.set_xlabel("tensile strength sigma_t (MPa)")
    ax.set_ylabel("peak mean indentor stress (MPa)")
    ax.set_title(f"Brittle indentation: mean (range) over {len(seeds)} lattices")
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)
    os.makedirs(a.figdir, exist_ok=True)
    out = os.path.join(a.figdir, "strength-jitter.png")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"\nfigure: {os.path.relpath(out, sa.ROOT)}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", default=os.path.join(sa.ROOT, "build", "lmp_ice"))
    ap.add_argument("--work", default=os.path.join(sa.HERE, "work-strength"))
    ap.add_argument("--figdir", default=os.path.join(sa.ROOT, "doc", "figures"))
    ap.add_argument("--parts", default="similarity,jitter")
    ap.add_argument("--seeds", type=int, default=100, help="seeds of the similarity part (default 100)")
    ap.add_argument("--jseeds", type=int, default=8, help="seeds of the jitter part (default 8)")
    ap.add_argument("--jitters", default="0,0.05,0.1,0.15,0.2,0.25,0.3")
    ap.add_argument("--sigts", default="0.2,0.4,0.6,0.8,1.0", help="MPa, comma-separated")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--no-run", action="store_true")
    a = ap.parse_args()
    a.lmp = os.path.abspath(a.lmp)
    os.makedirs(os.path.join(a.work, "runs"), exist_ok=True)
    parts = a.parts.split(",")
    if "similarity" in parts:
        part_similarity(a)
    if "jitter" in parts:
        part_jitter(a)


if __name__ == "__main__":
    main()
