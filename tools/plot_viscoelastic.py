#!/usr/bin/python3
"""Plots of the visco-elastic uniaxial compression runs (Sayed & Timco 1998, section 3.2).

Reads files written by the `fix ave/time` of examples/uniaxial/in.uniaxial
('#' comment lines, then the columns TimeStep time stress axial_strain
lateral_strain; stress in Pa, compression positive; axial strain negative in
compression), one run per file, loading only (`-var thold 0`).

  --fig5 FILES  stress (MPa) vs |axial strain|, one curve per file (paper Fig 5)
  --fig6 FILES  log-log plateau stress (MPa) vs strain rate (paper Fig 6) with
                - the model points and a least-squares power law through them,
                - the steady Glen creep of the regular lattice,
                  sigma = sqrt(3) (3/4 - a/4)^(1/3) B l^(1/3) rate^(1/3) / (l h), a = 1/11
                  (= 1.557 B rate^(1/3) for l = h = 1 m; a = lateral/axial strain-rate
                  ratio of steady creep, loading across one bond family, free sides),
                - Timco & Frederking (1990), horizontally loaded columnar sea ice,
                  sigma_c = 37 rate^0.22 (1 - sqrt(nu_T/270)) MPa for total
                  porosities nu_T = 0 (upper bound), 20, 60, 120 ppt, drawn solid
                  over the strain rates their fit is given for (--tf-range,
                  default 1e-7 .. 1e-4 1/s) and dashed outside it;
                and prints a table (Markdown) of rate, model plateau and peak
                stress, the creep-line value and the T&F values.

The strain rate of a run is taken from its data: the least-squares slope of
|axial strain| vs time (the top row moves at constant velocity). The plateau
stress is the mean stress over the samples with |axial strain| in
[--plateau-from * max, max] (default the second half of the loading); the
peak stress is the largest sample with |axial strain| >= 0.1 max (this skips
the start-up transient: the top row starts at full speed); the drift is (mean over the last tenth - mean over the first tenth
of that window) / plateau, a measure of how flat the plateau is.

Usage (Debian's python3, numpy and matplotlib, Agg backend):
  /usr/bin/python3 tools/plot_viscoelastic.py --fig5 ve_1e-3.dat ve_1e-2.dat \
      --fig6 ve_*.dat --fig5-out fig5.png --fig6-out fig6.png
"""

import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ave_time  # noqa: E402
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NAMES = {"time": "v_t", "stress": "v_stress", "axial": "v_eax", "lateral": "v_elat"}
TF_POROSITIES = (0.0, 20.0, 60.0, 120.0)   # ppt


def read_columns(path):
    """time, stress, axial, lateral strain arrays of one file."""
    names = [NAMES[k] for k in ("time", "stress", "axial", "lateral")]
    return ave_time.columns(path, names, {5: [1, 2, 3, 4]})   # TimeStep time stress axial lateral


def analyse(path, plateau_from):
    t, s, eax, elat = read_columns(path)
    e = -eax
    i_end = int(np.argmax(e)) + 1            # loading only (a hold, if any, is cut off)
    t, s, e, elat = t[:i_end], s[:i_end], e[:i_end], elat[:i_end]
    rate = float(np.polyfit(t, e, 1)[0])
    emax = float(e[-1])
    win = e >= plateau_from * emax
    sw = s[win]
    n10 = max(1, len(sw) // 10)
    plateau = float(np.mean(sw))
    drift = (float(np.mean(sw[-n10:])) - float(np.mean(sw[:n10]))) / plateau
    lat_ratio = float(np.polyfit(e[win], elat[win], 1)[0])   # d lateral / d |axial|
    return {"path": path, "e": e, "s": s, "rate": rate, "emax": emax, "plateau": plateau,
            "peak": float(np.max(s[e >= 0.1 * emax])), "end": float(s[-1]), "drift": drift,
            "nwin": int(np.count_nonzero(win)), "lat_ratio": lat_ratio}


def creep_line(rate, B, l, h):
    """Steady Glen creep of the regular lattice, uniaxial, free sides (a = 1/11), Pa."""
    a = 1.0 / 11.0
    return math.sqrt(3.0) * (0.75 - a / 4.0) ** (1.0 / 3.0) * B * l ** (1.0 / 3.0) * np.asarray(rate) ** (1.0 / 3.0) / (l * h)


def timco_frederking(rate, nu_t):
    """Timco & Frederking (1990), horizontally loaded columnar sea ice, MPa."""
    return 37.0 * np.asarray(rate) ** 0.22 * (1.0 - math.sqrt(nu_t / 270.0))


def label_rate(r):
    m, ex = f"{r:.1e}".split("e")
    m = float(m)
    ex = int(ex)
    if abs(m - round(m)) < 0.05:
        m = int(round(m))
    return (f"{m}e{ex}" if m != 1 else f"1e{ex}")


def plot_fig5(runs, B, l, h, out):
    fig, ax = plt.subplots(figsize=(7.0, 5.0))
    colors = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange"]
    for i, r in enumerate(sorted(runs, key=lambda x: x["rate"])):
        c = colors[i % len(colors)]
        ax.plot(r["e"], r["s"] / 1e6, color=c, lw=1.6,
                label=f"model, strain rate {label_rate(r['rate'])} 1/s (plateau {r['plateau']/1e6:.2f} MPa)")
        ax.axhline(creep_line(r["rate"], B, l, h) / 1e6, color=c, ls=":", lw=1.2,
                   label=f"regular-lattice steady creep at {label_rate(r['rate'])} 1/s "
                         f"({creep_line(r['rate'], B, l, h)/1e6:.2f} MPa)")
    ax.set_xlabel("|axial strain|")
    ax.set_ylabel("axial stress (MPa, compression)")
    ax.set_xlim(0.0, max(r["emax"] for r in runs) * 1.02)
    ax.set_ylim(0.0, None)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right", fontsize=8.5)
    ax.set_title("Visco-elastic lattice, uniaxial compression (paper Fig 5)\n"
                 f"60 x 50 nodes, jitter 0.15 l, B = {B/1e6:g} MN s$^{{1/3}}$ m$^{{-1/3}}$, no fracture",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)


def plot_fig6(runs, B, l, h, tf_range, fit, out):
    rates = np.array([r["rate"] for r in runs])
    plat = np.array([r["plateau"] for r in runs]) / 1e6
    lo, hi = 1e-8, 1.0
    x = np.logspace(math.log10(lo), math.log10(hi), 400)
    fig, ax = plt.subplots(figsize=(8.0, 6.0))
    tf_colors = ["black", "tab:brown", "tab:green", "tab:purple"]
    for nu_t, c in zip(TF_POROSITIES, tf_colors):
        y = timco_frederking(x, nu_t)
        inside = (x >= tf_range[0]) & (x <= tf_range[1])
        what = "upper bound" if nu_t == 0 else ""
        lab = f"Timco & Frederking (1990), $\\nu_T$ = {nu_t:g} ppt" + (f" ({what})" if what else "")
        ax.plot(x[inside], y[inside], color=c, lw=1.5, label=lab)
        ax.plot(np.where(x < tf_range[0], x, np.nan), y, color=c, lw=1.0, ls="--")
        ax.plot(np.where(x > tf_range[1], x, np.nan), y, color=c, lw=1.0, ls="--")
    ax.plot([], [], color="gray", ls="--", lw=1.0,
            label=f"  dashed: outside {tf_range[0]:.0e} - {tf_range[1]:.0e} 1/s (extrapolated)")
    ax.plot(x, creep_line(x, B, l, h) / 1e6, color="tab:blue", ls=":", lw=1.6,
            label="regular-lattice steady creep 1.557 B $\\dot\\varepsilon^{1/3}$/(l h)")
    k, c0 = fit
    xf = np.logspace(math.log10(rates.min()), math.log10(rates.max()), 50)
    ax.plot(xf, 10 ** c0 * xf ** k, color="tab:red", lw=1.3,
            label=f"power-law fit to the model: {10**c0:.1f} MPa $\\dot\\varepsilon^{{{k:.3f}}}$")
    ax.plot(rates, plat, "o", color="tab:red", ms=7, mfc="white", mew=1.6,
            label="lattice model (this work), plateau stress", zorder=5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo, hi)
    ax.set_ylim(0.05, 50.0)
    ax.set_xlabel("strain rate (1/s)")
    ax.set_ylabel("compressive strength / plateau stress (MPa)")
    ax.grid(True, which="major", alpha=0.35)
    ax.grid(True, which="minor", alpha=0.1)
    ax.legend(loc="upper left", fontsize=8.0, framealpha=0.9)
    ax.set_title("Visco-elastic lattice: plateau stress vs strain rate (paper Fig 6)\n"
                 f"60 x 50 nodes, B = {B/1e6:g} MN s$^{{1/3}}$ m$^{{-1/3}}$; Timco & Frederking "
                 f"solid over {tf_range[0]:.0e} - {tf_range[1]:.0e} 1/s, dashed beyond",
                 fontsize=9.5)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--fig5", nargs="+", default=[], metavar="FILE")
    p.add_argument("--fig6", nargs="+", default=[], metavar="FILE")
    p.add_argument("--fig5-out", default="fig5_viscoelastic_stress_strain.png")
    p.add_argument("--fig6-out", default="fig6_strength_vs_rate.png")
    p.add_argument("--B", type=float, default=19.0e6, help="Glen dashpot constant (N s^(1/3) m^(-1/3)), default 19e6")
    p.add_argument("--l", type=float, default=1.0, help="lattice spacing (m)")
    p.add_argument("--h", type=float, default=1.0, help="thickness (m)")
    p.add_argument("--plateau-from", type=float, default=0.5,
                   help="plateau window starts at this fraction of the maximum |axial strain| (0.5)")
    p.add_argument("--tf-range", nargs=2, type=float, default=[1e-7, 1e-4], metavar=("LO", "HI"),
                   help="strain rates over which the Timco & Frederking line is drawn solid (1e-7 1e-4)")
    a = p.parse_args(argv)
    if not a.fig5 and not a.fig6:
        p.error("nothing to do: give --fig5 and/or --fig6")

    if a.fig5:
        runs5 = [analyse(f, a.plateau_from) for f in a.fig5]
        plot_fig5(runs5, a.B, a.l, a.h, a.fig5_out)
        print(f"wrote {a.fig5_out}")

    if a.fig6:
        runs = sorted((analyse(f, a.plateau_from) for f in a.fig6), key=lambda r: r["rate"])
        rates = np.array([r["rate"] for r in runs])
        plat = np.array([r["plateau"] for r in runs]) / 1e6
        if len(runs) >= 2:
            k, c0 = np.polyfit(np.log10(rates), np.log10(plat), 1)
        else:
            k, c0 = float("nan"), float("nan")
        print(f"plateau stress = mean stress over {a.plateau_from:g}-1 of the max |axial strain| of each run; "
              f"peak = largest stress at 0.1-1 of it; drift = (last tenth - first tenth of the plateau window)/plateau; "
              f"lateral/axial = slope of lateral vs |axial| strain over the plateau window")
        tfh = " | ".join(f"T&F nu_T={n:g} (MPa)" for n in TF_POROSITIES)
        print(f"| rate (1/s) | model plateau (MPa) | model peak (MPa) | drift | lateral/axial | "
              f"creep line (MPa) | model/creep | {tfh} |")
        print("| " + " | ".join(["---"] * (7 + len(TF_POROSITIES))) + " |")
        for r in runs:
            cl = creep_line(r["rate"], a.B, a.l, a.h) / 1e6
            star = "" if a.tf_range[0] <= r["rate"] * (1 + 1e-6) and r["rate"] <= a.tf_range[1] * (1 + 1e-6) else "*"
            tf = " | ".join(f"{timco_frederking(r['rate'], n):.2f}{star}" for n in TF_POROSITIES)
            print(f"| {label_rate(r['rate'])} | {r['plateau']/1e6:.3f} | {r['peak']/1e6:.3f} | "
                  f"{100*r['drift']:+.1f} % | {r['lat_ratio']:.3f} | {cl:.3f} | {r['plateau']/1e6/cl:.3f} | {tf} |")
        print(f"(* outside {a.tf_range[0]:g} - {a.tf_range[1]:g} 1/s, the range of the Timco & Frederking fit: extrapolated)")
        print(f"power-law fit over {len(runs)} runs ({label_rate(rates.min())} - {label_rate(rates.max())} 1/s): "
              f"plateau = {10**c0:.3f} MPa * rate^{k:.4f} (steady creep: exponent 1/3 = 0.3333; "
              f"Timco & Frederking: 0.22)")
        plot_fig6(runs, a.B, a.l, a.h, a.tf_range, (k, c0), a.fig6_out)
        print(f"wrote {a.fig6_out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
