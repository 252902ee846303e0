#!/usr/bin/python3
"""Plot and fit the output of the IceLattice uniaxial compression example.

Reads one or more files written by the `fix ave/time` of
examples/uniaxial/in.uniaxial ('#' comment lines, then the columns
TimeStep time stress axial_strain lateral_strain; stress in Pa with
compression positive, axial strain negative in compression) and writes a PNG
with two panels:

  left:  stress vs |axial strain|
  right: lateral strain vs |axial strain|

For each file it fits, over the loading phase (the samples up to the one where
|axial strain| first reaches its maximum), by least squares:

  E  = slope of stress vs -axial strain                (Pa)
  nu = -slope of lateral strain vs axial strain

and, when the file goes on past the loading (a hold at fixed strain), also
prints the averages over the second half of the hold, stress/(-axial) and
-lateral/axial, which are what in.uniaxial prints at its end.

Usage (Debian's python3, numpy and matplotlib):
  /usr/bin/python3 tools/plot_uniaxial.py uniaxial.dat -o uniaxial.png
  /usr/bin/python3 tools/plot_uniaxial.py regular.dat jittered.dat \
      --labels regular jittered -o uniaxial.png
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ave_time  # noqa: E402
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# column names in the header that fix ave/time writes for in.uniaxial
NAMES = {"time": "v_t", "stress": "v_stress", "axial": "v_eax", "lateral": "v_elat"}


def read_columns(path):
    """Return time, stress, axial, lateral strain arrays of one file."""
    names = [NAMES[k] for k in ("time", "stress", "axial", "lateral")]
    # without a header: TimeStep time stress axial lateral, or time stress axial lateral
    return ave_time.columns(path, names, {5: [1, 2, 3, 4], 4: [0, 1, 2, 3]})


def analyse(t, stress, axial, lateral, fit_lo, fit_hi):
    """Fit E and nu over the loading phase; averages over the second half of the hold."""
    comp = -axial    # positive in compression
    mag = np.abs(axial)
    emax = mag.max()
    if emax <= 0.0:
        raise ValueError("axial strain is zero throughout")
    iend = int(np.nonzero(mag >= emax * (1.0 - 1e-6))[0][0])    # end of the loading
    load = np.arange(len(t)) <= iend
    sel = load & (mag >= fit_lo * emax) & (mag <= fit_hi * emax)
    if sel.sum() < 2:
        raise ValueError("fewer than 2 samples in the fit range")
    E, s0 = np.polyfit(comp[sel], stress[sel], 1)
    slope_lat, lat0 = np.polyfit(axial[sel], lateral[sel], 1)
    res = {
        "E": E, "s0": s0, "nu": -slope_lat, "lat0": lat0, "nfit": int(sel.sum()),
        "emax": emax, "t_load": t[iend], "sel": sel,
    }
    hold = np.arange(len(t)) > iend
    if hold.sum() >= 2:
        th = t[hold]
        half = hold & (t >= th[0] + 0.5 * (th[-1] - th[0]))
        res["E_hold"] = stress[half].mean() / comp[half].mean()
        res["nu_hold"] = -lateral[half].mean() / axial[half].mean()
        res["n_hold"] = int(half.sum())
    return res


def main(argv=None):
    ap = argparse.ArgumentParser(
        description="Plot stress-strain and lateral-axial strain of IceLattice uniaxial runs "
        "and fit Young's modulus E and Poisson's ratio nu.")
    ap.add_argument("inputs", nargs="+", metavar="FILE",
                    help="fix ave/time output(s) of examples/uniaxial/in.uniaxial")
    ap.add_argument("-o", "--output", default=None,
                    help="PNG to write (default: the first input with .png instead of .dat)")
    ap.add_argument("--labels", nargs="+", default=None,
                    help="legend labels, one per input (default: the file names)")
    ap.add_argument("--fit-range", nargs=2, type=float, default=(0.1, 1.0), metavar=("LO", "HI"),
                    help="fit over the loading samples with LO*max <= |axial strain| <= HI*max "
                    "(default 0.1 1.0: skips the start-up transient)")
    ap.add_argument("--dpi", type=int, default=120)
    args = ap.parse_args(argv)

    if args.labels is not None and len(args.labels) != len(args.inputs):
        ap.error(f"--labels needs {len(args.inputs)} label(s), got {len(args.labels)}")
    labels = args.labels or [os.path.basename(p) for p in args.inputs]
    out = args.output or os.path.splitext(args.inputs[0])[0] + ".png"
    lo, hi = args.fit_range

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    for k, (path, label) in enumerate(zip(args.inputs, labels)):
        try:
            t, stress, axial, lateral = read_columns(path)
            r = analyse(t, stress, axial, lateral, lo, hi)
        except (OSError, ValueError) as exc:
            print(f"plot_uniaxial: {exc}", file=sys.stderr)
            return 1
        color = f"C{k}"
        mag = np.abs(axial)
        ax1.plot(mag, stress / 1e6, "-", color=color, lw=1.0, label=label)
        xs = np.array([lo, hi]) * r["emax"]
        ax1.plot(xs, (r["E"] * xs + r["s0"]) / 1e6, "--", color=color, lw=1.0,
                 label=f"fit E = {r['E'] / 1e9:.4g} GPa")
        ax2.plot(mag, lateral, "-", color=color, lw=1.0, label=label)
        ax2.plot(xs, r["nu"] * xs + r["lat0"], "--", color=color, lw=1.0,
                 label=f"fit nu = {r['nu']:.4f}")
        line = (f"{path}: E = {r['E']:.6e} Pa, nu = {r['nu']:.5f} "
                f"(loading fit, {r['nfit']} samples with {lo:g}-{hi:g} of max |axial strain| "
                f"{r['emax']:.5g}, loading ends at t = {r['t_load']:.5g} s)")
        print(line)
        if "E_hold" in r:
            print(f"{path}: hold, second half ({r['n_hold']} samples): "
                  f"stress/(-axial) = {r['E_hold']:.6e} Pa, -lateral/axial = {r['nu_hold']:.5f}")

    ax1.set_xlabel("|axial strain|")
    ax1.set_ylabel("stress (MPa, compression > 0)")
    ax1.set_title("stress vs axial strain")
    ax2.set_xlabel("|axial strain|")
    ax2.set_ylabel("lateral strain")
    ax2.set_title("lateral vs axial strain")
    for ax in (ax1, ax2):
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=args.dpi)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
