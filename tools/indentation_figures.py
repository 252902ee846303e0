#!/usr/bin/python3
"""Figures of the plane-indentation runs (Sayed & Timco 1998, section 4, Figs 9-13).

Reads the files written by the `fix ave/time` of examples/indentation/in.indentation:
'#' comment lines, then the columns TimeStep, time (s), indentor displacement (m),
mean indentor stress F/(w h) (Pa), crack length per unit area (1/m), broken bonds;
one run per file.

  --fig9 FILES    mean indentor stress (MPa) vs displacement, brittle, one curve per
                  strength (paper Fig 9), with the paper's predicted peaks and the
                  field data it compares with drawn as bands
  --fig10 FILES   crack length per unit area (1/m) vs displacement (paper Fig 10)
  --fig11 FILES   visco-elastic: mean indentor stress vs displacement, one curve per
                  velocity (paper Fig 11)
  --fig12 LABEL FILES  (repeat once per strength) maximum mean indentor stress vs the
                  nominal strain rate v/(4 w) (paper Fig 12); LABEL names the group
                  (e.g. "sea ice, 0.4 MPa"); runs at the same velocity
                  (several seeds) are drawn as their mean with the range as error bar
  --fig13 FILES   visco-elastic: crack length per unit area vs displacement, one curve
                  per velocity (paper Fig 13)

Each figure goes to the PNG given by --figN-out (default figN_indentation.png in the
current directory), and a Markdown table of its runs is printed: peak (largest
sample) mean stress, the displacement at the peak, crack length per area and broken
bonds at the end. The velocity of a run is the least-squares slope of displacement
vs time over the second half of the run (the deck's displacement is v t, or v (t - T/2)
after a ramp of T); the nominal strain rate is v/(4 w) with --w (default 6 m).
With --seed-mean, runs whose labels agree (file names that differ only in the seed)
are drawn as one mean curve with their range shaded (the tables still list every run).
Curve labels come from the file names (`_s0.4` = sigma_t 0.4 MPa, `_v0.011` = velocity,
`_seed11` = seed; run_sweep.sh and run_viscoelastic.sh name their files so), or from
--labels9 ... --labels13.

Usage (Debian's python3, numpy and matplotlib, Agg backend):
  /usr/bin/python3 tools/indentation_figures.py --fig9 brittle_s*_seed4871.dat \\
      --fig10 brittle_s*_seed4871.dat --fig9-out fig9.png --fig10-out fig10.png
  /usr/bin/python3 tools/indentation_figures.py \\
      --fig11 visco_sea_v*.dat --fig13 visco_sea_v*.dat \\
      --fig12 "sea ice, 0.4 MPa" visco_sea_v*.dat --fig12 "freshwater ice, 1.0 MPa" visco_fresh_v*.dat
"""

import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ave_time  # noqa: E402
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


W_INDENTOR = 6.0   # m, set from --w in main()


def read_run(path):
    """dict of arrays t, d, s (Pa), c (1/m), nb of one data file."""
    try:
        _, a = ave_time.read(path)    # TimeStep time disp stress crack broken
    except ValueError:
        sys.exit("indentation_figures.py: no data in %s" % path)
    return {"path": path, "t": a[:, 1], "d": a[:, 2], "s": a[:, 3], "c": a[:, 4], "nb": a[:, 5]}


def velocity(run):
    """least-squares slope of displacement vs time over the second half of the run."""
    t, d = run["t"], run["d"]
    n = len(t)
    if n < 4:
        return d[-1] / t[-1] if t[-1] > 0 else float("nan")
    i0 = n // 2
    return float(np.polyfit(t[i0:], d[i0:], 1)[0])


def peak(run):
    i = int(np.argmax(run["s"]))
    return run["s"][i], run["d"][i]


def name_label(path, what):
    """label from the file name: sigma_t, velocity, seed, as the name tells."""
    base = os.path.basename(path)
    parts = []
    m = re.search(r"_s([0-9.]+?)(?:_|\.dat$)", base)
    if m and what in ("sigma", "both"):
        parts.append(r"$\sigma_t$ = %s MPa" % m.group(1))
    if what == "v":
        m = re.search(r"_s([0-9.]+?)(?:_|\.dat$)", base)
        if m:
            parts.append(r"$\sigma_t$ = %s MPa" % m.group(1))
    m = re.search(r"_v([0-9.]+?)(?:_|\.dat$)", base)
    if m and what in ("v", "both"):
        v = float(m.group(1))
        parts.append("v = %s m/s, v/(4w) = %.2g 1/s" % (m.group(1), v / (4.0 * W_INDENTOR)))
    m = re.search(r"_seed([0-9]+)", base)
    if m and what == "both":
        parts.append("seed %s" % m.group(1))
    return ", ".join(parts) if parts else base


def labels_for(files, given, what):
    if given:
        if len(given) != len(files):
            sys.exit("indentation_figures.py: %d labels for %d files" % (len(given), len(files)))
        return given
    return [name_label(f, what) for f in files]


def table(runs, labels, w):
    print("| run | label | v (m/s) | v/(4w) (1/s) | peak (MPa) | at d (m) | crack length per area at end (1/m) | broken bonds at end | end d (m) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r, lab in zip(runs, labels):
        p, dp = peak(r)
        v = velocity(r)
        print("| %s | %s | %.4g | %.3g | %.3f | %.4f | %.4f | %d | %.3f |" % (
            os.path.basename(r["path"]), lab.replace("$\\sigma_t$", "sigma_t"), v, v / (4.0 * w),
            p / 1e6, dp, r["c"][-1], int(r["nb"][-1]), r["d"][-1]))
    print()


def curves(ax, runs, labels, key, scale, seed_mean=False, legend_loc="best"):
    """one curve per run; with seed_mean, runs with the same label (file names that
    differ only in the seed) are drawn as their mean over a common displacement grid,
    with the range (min-max) over the seeds shaded."""
    if not seed_mean:
        for r, lab in zip(runs, labels):
            ax.plot(r["d"], r[key] * scale, lw=1.0, label=lab)
    else:
        groups = {}
        order = []
        for r, lab in zip(runs, labels):
            if lab not in groups:
                groups[lab] = []
                order.append(lab)
            groups[lab].append(r)
        for lab in order:
            g = groups[lab]
            dend = min(r["d"][-1] for r in g)
            grid = np.linspace(0.0, dend, 600)
            ys = np.array([np.interp(grid, r["d"], r[key]) for r in g]) * scale
            line, = ax.plot(grid, ys.mean(axis=0), lw=1.2, label="%s (mean of %d seeds)" % (lab, len(g)))
            ax.fill_between(grid, ys.min(axis=0), ys.max(axis=0), color=line.get_color(), alpha=0.15, lw=0)
    ax.set_xlim(left=0.0)
    ax.set_xlabel("indentor displacement (m)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc=legend_loc)


def fig_stress(files, labels, out, title, w, bands, seed_mean=False):
    runs = [read_run(f) for f in files]
    print("### %s (%s)" % (title, out))
    table(runs, labels, w)
    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    if bands:
        ax.axhspan(3.0, 6.1, color="tab:blue", alpha=0.08, lw=0)
        ax.axhspan(5.4, 9.0, color="tab:red", alpha=0.06, lw=0)
        ax.axhspan(3.5, 5.0, xmin=0.97, xmax=1.0, color="tab:blue", alpha=0.6, lw=0)
        ax.axhline(7.5, xmin=0.94, xmax=1.0, color="tab:red", lw=3)
        ax.text(0.99, 3.05, "field, sea ice 3.0-6.1 MPa (Croasdale 1970)", transform=ax.get_yaxis_transform(),
                ha="right", va="bottom", fontsize=7, color="tab:blue")
        ax.text(0.99, 8.95, "field, freshwater 5.4-9 MPa (Miller et al. 1974)", transform=ax.get_yaxis_transform(),
                ha="right", va="top", fontsize=7, color="tab:red")
    curves(ax, runs, labels, "s", 1e-6, seed_mean, "upper left" if bands else "best")
    ax.set_ylabel("mean indentor stress F/(w h) (MPa)")
    ax.set_ylim(bottom=0.0)
    if bands:
        ax.set_title(title + "\n(bars at right: the paper's model, sea ice 3.5-5.0 MPa, freshwater 7.5 MPa)", fontsize=9)
    else:
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    print("wrote %s" % out)


def fig_crack(files, labels, out, title, w, seed_mean=False):
    runs = [read_run(f) for f in files]
    print("### %s (%s)" % (title, out))
    table(runs, labels, w)
    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    curves(ax, runs, labels, "c", 1.0, seed_mean)
    ax.set_ylabel("crack length per unit area (1/m)")
    ax.set_ylim(bottom=0.0)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    print("wrote %s" % out)


def fig12(groups, out, w):
    print("### Fig 12: maximum mean indentor stress vs nominal strain rate (%s)" % out)
    print("| group | v (m/s) | v/(4w) (1/s) | max stress (MPa) | at d (m) | file |")
    print("| --- | --- | --- | --- | --- | --- |")
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    markers = "osD^v"
    for k, g in enumerate(groups):
        label, files = g[0], g[1:]
        if not files:
            sys.exit("indentation_figures.py: --fig12 %r has no files" % label)
        pts = []
        for f in files:
            r = read_run(f)
            v = velocity(r)
            p, dp = peak(r)
            pts.append((v / (4.0 * w), p / 1e6))
            print("| %s | %.4g | %.3g | %.3f | %.4f | %s |" % (label, v, v / (4.0 * w), p / 1e6, dp, os.path.basename(f)))
        # runs at the same velocity (several seeds): their mean, with the range as an error bar
        byv = {}
        for x, y in pts:
            byv.setdefault(round(x, 12), []).append(y)
        xs = sorted(byv)
        ym = np.array([np.mean(byv[x]) for x in xs])
        ylo = ym - np.array([min(byv[x]) for x in xs])
        yhi = np.array([max(byv[x]) for x in xs]) - ym
        nmax = max(len(byv[x]) for x in xs)
        lab = label if nmax == 1 else "%s (mean and range of %d seeds)" % (label, nmax)
        ax.errorbar(xs, ym, yerr=[ylo, yhi], fmt="-" + markers[k % len(markers)], capsize=3, label=lab)
        if nmax > 1:
            for x in xs:
                print("| %s | mean of %d | %.3g | %.3f (%.3f-%.3f) | | |" % (
                    label, len(byv[x]), x, np.mean(byv[x]), min(byv[x]), max(byv[x])))
    print()
    ax.set_xscale("log")
    allx = sorted(set(round(float(v) / (4.0 * w), 12) for g in groups for v in
                      [velocity(read_run(f)) for f in g[1:]]))
    ax.set_xticks(allx)
    ax.set_xticklabels(["%.2g" % x for x in allx])
    ax.minorticks_off()
    ax.set_xlim(min(allx) / 1.6, max(allx) * 1.6)
    ax.set_xlabel("nominal strain rate v/(4 w) (1/s)")
    ax.set_ylabel("maximum mean indentor stress (MPa)")
    ax.set_ylim(bottom=0.0)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title("Fig 12 (model): visco-elastic indentation, w = %g m" % w, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    print("wrote %s" % out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fig9", nargs="+", metavar="FILE")
    ap.add_argument("--fig10", nargs="+", metavar="FILE")
    ap.add_argument("--fig11", nargs="+", metavar="FILE")
    ap.add_argument("--fig12", nargs="+", action="append", metavar="LABEL_THEN_FILES")
    ap.add_argument("--fig13", nargs="+", metavar="FILE")
    for n in (9, 10, 11, 13):
        ap.add_argument("--labels%d" % n, nargs="+", metavar="LABEL")
    for n in (9, 10, 11, 12, 13):
        ap.add_argument("--fig%d-out" % n, default="fig%d_indentation.png" % n)
    ap.add_argument("--w", type=float, default=6.0, help="indentor width (m), for v/(4w)")
    ap.add_argument("--no-bands", action="store_true", help="Fig 9 without the paper's and field ranges")
    ap.add_argument("--seed-mean", action="store_true",
                    help="Figs 9, 10, 11, 13: draw runs that differ only in the seed as their mean (min-max shaded)")
    a = ap.parse_args()
    global W_INDENTOR
    W_INDENTOR = a.w
    if not (a.fig9 or a.fig10 or a.fig11 or a.fig12 or a.fig13):
        ap.error("nothing to plot: give at least one of --fig9 ... --fig13")
    if a.fig9:
        fig_stress(a.fig9, labels_for(a.fig9, a.labels9, "sigma"), a.fig9_out,
                   "Fig 9 (model): brittle indentation, w = %g m" % a.w, a.w, not a.no_bands, a.seed_mean)
    if a.fig10:
        fig_crack(a.fig10, labels_for(a.fig10, a.labels10, "sigma"), a.fig10_out,
                  "Fig 10 (model): brittle, crack length per unit area", a.w, a.seed_mean)
    if a.fig11:
        fig_stress(a.fig11, labels_for(a.fig11, a.labels11, "v"), a.fig11_out,
                   "Fig 11 (model): visco-elastic indentation, w = %g m" % a.w, a.w, False, a.seed_mean)
    if a.fig12:
        fig12(a.fig12, a.fig12_out, a.w)
    if a.fig13:
        fig_crack(a.fig13, labels_for(a.fig13, a.labels13, "v"), a.fig13_out,
                  "Fig 13 (model): visco-elastic, crack length per unit area", a.w, a.seed_mean)


if __name__ == "__main__":
    main()
