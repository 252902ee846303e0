#!/usr/bin/python3
"""Figures of the pressure-ridge runs (Sayed & Timco 1998, section 5, Figs 15-17, 19, 20).

Reads what examples/ridge/in.ridge1 and in.ridge2 write, for a run with output prefix P:
  P.forces  fix print: '#' comment lines, then time (s), horizontal force on the structure
            (N/m, + = direction of the ice motion), vertical force on the structure (N/m, + = up)
  P.dat     fix ave/time: TimeStep, time, Fx, Fy, drive force, velocities, broken bonds, ...
            (only the broken-bond columns are used: the layer's breaking, ridge 1)
  P.dump    dump custom: id type x y pressure broken-bonds-per-node (pressure maps)
  P.geom    the structure's segments x1 y1 x2 y2 (drawn on the maps)

  --ridge1 P    Fig 15 (horizontal force vs time, with the time the consolidated layer
                breaks), Fig 16 (vertical force vs time) and Fig 17 (pressure maps at
                --times17, default 0.1, 0.2 and 1 s and 0.5 s after the layer breaks)
  --ridge2 P    Fig 19 (horizontal and vertical force vs time) and Fig 20 (pressure maps at
                --times20, default 0.2 s, 1 s and the time of the peak horizontal force)
  --outdir D    where the PNG files go (default: the folder of P): fig15_ridge1_fx.png,
                fig16_ridge1_fy.png, fig17_ridge1_pressure.png, fig19_ridge2_forces.png,
                fig20_ridge2_pressure.png
  --pmax KPA    upper end of the pressure colour scale (kPa, default 50)

The pressure of a node is the mean normal stress -(sxx + syy)/2 of compute stress/atom (pair
and bond terms) over the node's area, compression positive; nodes next to a broken bond are
drawn with a black dot. The map frame used for a time is the dump frame nearest to it.
A Markdown table of the peaks is printed (peak horizontal force and its time, extreme
vertical force, force at 1 s, broken bonds at the end), and for Ridge 1 the failure of the
consolidated layer: the 0.5 s in which most of its bonds break (at least 3, a crack through
its 2 node rows; P.dat's layer column), the peak force before it and the lowest force in
the second after it. Without P.dump (-var dumpdt 0) the maps are left out.

Usage (Debian's python3, numpy and matplotlib):
  /usr/bin/python3 tools/ridge_figures.py --ridge1 examples/ridge/ridge1 --ridge2 examples/ridge/ridge2
"""
import argparse
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ave_time  # noqa: E402
from lammps_dump import read_dump  # noqa: E402

PAPER_PEAK = 0.36e6    # N/m, the paper's peak horizontal force on the structure, Ridge 1


def read_forces(prefix):
    _, d = ave_time.read(prefix + ".forces")
    return d[:, 0], d[:, 1], d[:, 2]


def read_geom(prefix):
    if not os.path.exists(prefix + ".geom"):
        return np.zeros((0, 4))
    return np.atleast_2d(np.loadtxt(prefix + ".geom"))


def peak_table(label, prefix, t, fx, fy):
    i = int(np.argmax(fx))
    j = int(np.argmax(np.abs(fy)))
    k = int(np.argmin(np.abs(t - 1.0)))
    broken = ""
    if os.path.exists(prefix + ".dat"):
        _, d = ave_time.read(prefix + ".dat")
        # columns: TimeStep t Fx Fy Fdrive vx vx broken(all) broken(keel) [broken(layer)] ...
        broken = f"{d[-1, 7]:.0f} (keel {d[-1, 8]:.0f}"
        broken += f", layer {d[-1, 9]:.0f})" if label.startswith("Ridge 1") else ")"
    print(f"| {label} | {fx[i] / 1e6:.3f} MN/m at {t[i]:.2f} s | {fy[j] / 1e6:+.3f} MN/m at {t[j]:.2f} s | "
          f"{fx[k] / 1e6:.3f} MN/m | {t[-1]:.1f} s | {broken} |")
    return t[i]


def force_plot(ax, t, f, label, colour, paper=True):
    ax.plot(t, f / 1e6, color=colour, lw=0.8, label=label)
    if paper:
        ax.axhline(PAPER_PEAK / 1e6, color="0.4", ls="--", lw=0.8,
                   label="paper's peak, Ridge 1 (0.36 MN/m)")
    ax.set_xlabel("time (s)")
    ax.grid(alpha=0.3)


def layer_broken(prefix):
    """time and broken bonds of the consolidated layer (ridge 1's .dat, columns 1 and 9),
    or None without a .dat"""
    if not os.path.exists(prefix + ".dat"):
        return None
    _, d = ave_time.read(prefix + ".dat")
    return d[:, 1], d[:, 9]


def layer_breaking(prefix):
    """The first broken bond of the consolidated layer: (its time or None, broken at the end)."""
    tn = layer_broken(prefix)
    if tn is None:
        return None
    t, nl = tn
    first = np.nonzero(nl > 0)[0]
    return (t[first[0]], nl[-1]) if len(first) else (None, 0.0)


def layer_failure(prefix, t, fx, window=0.5, min_bonds=3.0):
    """The failure of the consolidated layer: the `window` (s) in which most of its bonds
    break, if at least `min_bonds` do (a crack through its 2 node rows takes at least 3).
    Returns (time of the first bond broken in that window, bonds broken in it, peak Fx
    before it, lowest Fx in the second after it, the time of that lowest Fx), or None
    without a .dat or without such a window (then the largest number is printed)."""
    tn = layer_broken(prefix)
    if tn is None:
        return None
    td, nl = tn
    j = np.searchsorted(td, td + window, side="right") - 1
    rise = nl[j] - nl
    i = int(np.argmax(rise))
    if rise[i] < min_bonds:
        print(f"{prefix}: the consolidated layer does not break: at most {rise[i]:.1f} of its bonds "
              f"within {window} s ({nl[-1]:.1f} at the end)")
        return None
    k = i + int(np.argmax(nl[i:] > nl[i]))
    tf = td[k]
    before = fx[t <= tf]
    after = (t >= tf) & (t <= tf + 1.0)
    m = int(np.argmin(np.where(after, fx, np.inf)))
    return tf, rise[i], before.max(), fx[m], t[m]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ridge1")
    ap.add_argument("--ridge2")
    ap.add_argument("--outdir")
    ap.add_argument("--dt", type=float, default=2.14e-4, help="time step of the runs (s), for the frame times")
    ap.add_argument("--times17", default="0.1,0.2,1.0,layer",
                    help="times of the Ridge 1 maps (s); 'layer': 0.5 s after the consolidated layer breaks")
    ap.add_argument("--times20", default="0.2,1.0,peak")
    ap.add_argument("--pmax", type=float, default=50.0)
    a = ap.parse_args()
    if not a.ridge1 and not a.ridge2:
        ap.error("give --ridge1 and/or --ridge2")

    print("| run | peak horizontal force | extreme vertical force | horizontal force at 1 s | run time | broken bonds at the end |")
    print("| --- | --- | --- | --- | --- | --- |")
    made = []
    notes = []
    for which, prefix in (("1", a.ridge1), ("2", a.ridge2)):
        if not prefix:
            continue
        outdir = a.outdir or os.path.dirname(os.path.abspath(prefix))
        t, fx, fy = read_forces(prefix)
        tpk = peak_table(f"Ridge {which} ({os.path.basename(prefix)})", prefix, t, fx, fy)
        times = a.times17 if which == "1" else a.times20
        lf = layer_failure(prefix, t, fx) if which == "1" else None
        tl = []
        for w in times.split(","):
            w = w.strip()
            if w == "peak":
                tl.append(("peak: ", tpk))
            elif w == "layer":
                if lf:
                    tl.append(("0.5 s after the layer breaks: ", lf[0] + 0.5))
            else:
                tl.append(("", float(w)))
        if which == "1":
            fig, ax = plt.subplots(figsize=(7, 3.6))
            force_plot(ax, t, fx, "horizontal force on the structure", "tab:red")
            if lf:
                ax.axvline(lf[0], color="k", ls="--", lw=0.8,
                           label=f"the consolidated layer breaks ({lf[0]:.2f} s, {lf[1]:.0f} bonds)")
            ax.set_ylabel("horizontal force (MN/m)")
            ax.set_title("Ridge 1: horizontal force on the pier with cone (paper Fig 15)", fontsize=10)
            ax.legend(fontsize=8)
            fig.tight_layout()
            f15 = os.path.join(outdir, "fig15_ridge1_fx.png")
            fig.savefig(f15, dpi=110)
            plt.close(fig)
            fig, ax = plt.subplots(figsize=(7, 3.6))
            force_plot(ax, t, fy, "vertical force on the structure (+ up)", "tab:blue", paper=False)
            ax.set_ylabel("vertical force (MN/m)")
            ax.set_title("Ridge 1: vertical force on the pier with cone (paper Fig 16)", fontsize=10)
            lb = layer_breaking(prefix)
            if lb and lb[0] is not None:
                ax.axvline(lb[0], color="k", ls=":", lw=0.8, label=f"first broken bond of the layer ({lb[0]:.2f} s)")
            ax.legend(fontsize=8)
            fig.tight_layout()
            f16 = os.path.join(outdir, "fig16_ridge1_fy.png")
            fig.savefig(f16, dpi=110)
            plt.close(fig)
            f17 = os.path.join(outdir, "fig17_ridge1_pressure.png")
            made += [f15, f16]
            if draw_maps(prefix, tl, t, fx, f17, "Ridge 1: node pressure (paper Fig 17)", a.pmax, a.dt):
                made.append(f17)
            if lb:
                notes.append(f"Ridge 1: consolidated layer: first broken bond at "
                             f"{'%.3f s' % lb[0] if lb[0] is not None else 'never'}, {lb[1]:.0f} broken at the end")
            if lf:
                notes.append(f"Ridge 1: the consolidated layer breaks at {lf[0]:.3f} s ({lf[1]:.1f} of its bonds within 0.5 s); "
                             f"peak horizontal force before it {lf[2] / 1e6:.3f} MN/m; lowest in the second after it "
                             f"{lf[3] / 1e6:.3f} MN/m at {lf[4]:.2f} s ({lf[3] / lf[2] - 1:+.0%})")
        else:
            fig, ax = plt.subplots(figsize=(7, 3.6))
            force_plot(ax, t, fx, "horizontal force", "tab:red")
            ax.plot(t, fy / 1e6, color="tab:blue", lw=0.8, label="vertical force (+ up)")
            ax.set_ylabel("force on the structure (MN/m)")
            ax.set_title("Ridge 2: forces on the vertical structure (paper Fig 19)", fontsize=10)
            ax.legend(fontsize=8)
            fig.tight_layout()
            f19 = os.path.join(outdir, "fig19_ridge2_forces.png")
            fig.savefig(f19, dpi=110)
            plt.close(fig)
            f20 = os.path.join(outdir, "fig20_ridge2_pressure.png")
            made.append(f19)
            if draw_maps(prefix, tl, t, fx, f20, "Ridge 2: node pressure (paper Fig 20)", a.pmax, a.dt):
                made.append(f20)
    if notes:
        print()
        print("\n".join(notes))
        print()
    for f in made:
        print("wrote", f)


def draw_maps(prefix, times, t, fx, out, title, pmax, dt):
    if not os.path.exists(prefix + ".dump"):
        print(f"no {prefix}.dump (a run with -var dumpdt 0): no pressure maps")
        return False
    frames = read_dump(prefix + ".dump")
    geom = read_geom(prefix)
    if not frames:
        raise SystemExit(f"{prefix}.dump: no frames")
    # the dump starts at t = 0 (step 0 of the impact stage): time = step * dt
    tframe = np.array([s for s, _ in frames], dtype=float) * dt
    fig, axs = plt.subplots(len(times), 1, figsize=(7.5, 3.9 * len(times)), squeeze=False)
    xs = np.concatenate([f["x"] for _, f in frames])
    ys = np.concatenate([f["y"] for _, f in frames])
    xlo = np.percentile(xs, 0.05) - 1.0
    xhi = max(np.percentile(xs, 99.95), geom[:, [0, 2]].max() if len(geom) else -1e9) + 1.0
    ylo, yhi = ys.min() - 0.8, max(ys.max(), 0.0) + 1.0
    sc = None
    for ax, (lab, tw) in zip(axs[:, 0], times):
        k = int(np.argmin(np.abs(tframe - tw)))
        step, f = frames[k]
        p = f["v_press"] / 1e3
        order = np.argsort(p)
        sc = ax.scatter(f["x"][order], f["y"][order], c=p[order], s=16, cmap="YlOrRd", vmin=0.0, vmax=pmax,
                        linewidths=0)
        b = f["c_ca"] > 0
        ax.scatter(f["x"][b], f["y"][b], s=1.2, c="k", linewidths=0)
        for s in geom:
            ax.plot([s[0], s[2]], [s[1], s[3]], color="tab:blue", lw=2.5, solid_capstyle="round")
        ax.axhline(0.0, color="tab:blue", lw=0.6)
        ax.set_xlim(xlo, xhi)
        ax.set_ylim(ylo, yhi)
        ax.set_aspect("equal")
        i = int(np.argmin(np.abs(t - tframe[k])))
        ax.set_title(f"{lab}t = {tframe[k]:.2f} s: horizontal force {fx[i] / 1e6:.3f} MN/m", fontsize=9)
        ax.set_ylabel("y (m)")
    axs[-1, 0].set_xlabel("x (m)")
    cb = fig.colorbar(sc, ax=axs[:, 0], shrink=0.8)
    cb.set_label("pressure (kPa), compression +; black: next to a broken bond")
    fig.suptitle(title, fontsize=10)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return True


if __name__ == "__main__":
    main()
