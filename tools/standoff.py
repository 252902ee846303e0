#!/usr/bin/python3
"""Where the intact sheet is, relative to the indentor, in a long indentation record.

   /usr/bin/python3 tools/standoff.py BONDS_DUMP RECORD [--l 1.0] [--w 6.0] [--min-nodes 20] [--fig FILE]

BONDS_DUMP: the bond dump of examples/indentation/in.indentation with `-var fdump yes`
(rows: atom IDs, Ft, broken; its atom positions in BONDS_DUMP.atoms, the same steps);
RECORD: the deck's output file (time, displacement, mean indentor stress, ...).

At every dumped step: a node is rigid where it keeps at least 4 intact bonds (2 d: the
count a central-force network in d = 2 needs to carry a load, Maxwell's rule; the intact
lattice has 6), and the sheet is every set of at least --min-nodes rigid nodes joined by
intact bonds between rigid nodes (the intact sheet, or its large pieces once it has
split). A damaged node with fewer intact bonds belongs to a floppy network or a loose
chunk: it carries load only through contacts once it is packed. The stand-off is the gap
between the indentor's face and the nearest disk (radius l/2) of the sheet in front of
the indentor (nodes within l/2 of its span along x, their distance to its end points
where they lie beyond its ends); the buffer is the number of nodes in front of the
indentor, nearer to it than the sheet, that are not part of the sheet (loose nodes,
floppy ones, small rigid pieces). The face and the indentor's span come from the deck's
geometry at step 0: face at the front row's lowest y minus l/2, centred on the sheet's x
range, width --w (give the run's -var w). Prints a table and the record's statistics
(tools/sustained_figures.py's definitions); with --fig draws the mean indentor stress
and the stand-off against the displacement.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lammps_dump import read_dump    # noqa: E402
from sustained_figures import analyse    # noqa: E402

RIGID = 4    # intact bonds of a rigid node in 2-D (2 d)


def frames(path):
    """{step: rows} of a LAMMPS text dump, its columns in the dump's order"""
    return {step: np.column_stack(list(cols.values())) for step, cols in read_dump(path)}


def large_clusters(n, pairs, nmin):
    """mask of the n nodes in the sets of at least nmin nodes joined by pairs (indices)"""
    parent = list(range(n))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in pairs:
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
    roots = np.array([find(k) for k in range(n)])
    values, counts = np.unique(roots, return_counts=True)
    return np.isin(roots, values[counts >= nmin])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("bonds")
    ap.add_argument("record")
    ap.add_argument("--l", type=float, default=1.0, help="lattice spacing (m)")
    ap.add_argument("--w", type=float, default=6.0, help="indentor width (m)")
    ap.add_argument("--min-nodes", type=int, default=20, help="smallest rigid piece counted as sheet")
    ap.add_argument("--fig", help="figure to write (png)")
    a = ap.parse_args()

    rec = np.loadtxt(a.record, ndmin=2)
    step_rec, disp_rec, stress_rec = rec[:, 0], rec[:, 2], rec[:, 3]
    where = {int(st): k for k, st in enumerate(step_rec)}
    atoms = frames(a.bonds + ".atoms")
    rows = []
    face = x1 = x2 = None
    for step, b in frames(a.bonds).items():
        if step not in atoms:
            continue
        at = atoms[step]
        ids, x, y = at[:, 0], at[:, 1], at[:, 2]
        if face is None:
            if step != 0:
                sys.exit("standoff.py: the dumps must start at step 0 (the deck's geometry)")
            # the deck's indentor: centred on the sheet, l/2 below its front row (which is
            # jittered along x only, so its lowest y is the row's y)
            face = y.min() - 0.5 * a.l
            xc = 0.5 * (x.min() + x.max())
            x1, x2 = xc - 0.5 * a.w, xc + 0.5 * a.w
        if step not in where:
            sys.exit(f"standoff.py: step {step} of the dumps is not a row of {a.record} "
                     "(dump every a multiple of the deck's outevery)")
        # the intact bonds as pairs of node indices (a bond to a node that left is dropped)
        index = {int(t): k for k, t in enumerate(ids)}
        pairs = np.array([(index[int(i)], index[int(j)]) for i, j, _, broken in b
                          if broken == 0 and int(i) in index and int(j) in index], dtype=int).reshape(-1, 2)
        coord = np.bincount(pairs.ravel(), minlength=len(ids))
        rigid = coord >= RIGID
        sheet = large_clusters(len(ids), pairs[rigid[pairs[:, 0]] & rigid[pairs[:, 1]]], a.min_nodes) & rigid
        # in front of the indentor: the nodes whose disk can reach the segment from the
        # ice's side; their distance from it (to its end points beyond its ends)
        span = (x > x1 - 0.5 * a.l) & (x < x2 + 0.5 * a.l) & (y > face)
        dist = np.hypot(x - np.clip(x, x1, x2), y - face)
        front = span & sheet
        gap = dist[front].min() - 0.5 * a.l if front.any() else np.nan
        reach = dist[front].min() if front.any() else np.inf
        buffer = int((span & ~sheet & (dist < reach)).sum())
        k = where[step]
        rows.append((step, disp_rec[k], gap, buffer, int(sheet.sum()), len(ids)))

    print("| step | displacement (m) | stand-off of the rigid sheet (m) | nodes in the buffer | sheet nodes | nodes |")
    print("| --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| {r[0]} | {r[1]:.3f} | {r[2]:.2f} | {r[3]} | {r[4]} | {r[5]} |")
    after = [r for r in rows if r[1] > 1.0 and np.isfinite(r[2])]
    if after:
        g = np.array([r[2] for r in after])
        print(f"\nafter d = 1 m (dumps at d = {after[0][1]:.2f}-{after[-1][1]:.2f} m): stand-off mean {g.mean():.2f} m, "
              f"min {g.min():.2f} m, max {g.max():.2f} m ({len(after)} dumps); in contact (stand-off < 0.05 l) "
              f"in {np.mean(g < 0.05 * a.l):.0%} of them")
    # the record itself, with the definitions of tools/sustained_figures.py
    _, res = analyse(a.record)
    line = (f"\nrecord: first peak {res['peak'] / 1e6:.2f} MPa at d = {res['dpeak']:.3f} m, "
            f"{res['tend']:.1f} s to d = {res['dend']:.2f} m")
    if "mean" in res:
        line += (f"; after the first peak: mean {res['mean'] / 1e6:.3f} MPa, 99th percentile "
                 f"{res['p99'] / 1e6:.2f} MPa, largest {res['tmax_after'] / 1e6:.2f} MPa, "
                 f"zero load (< 1 kPa) {res['zero']:.0%} of the time")
    if "closure" in res:
        line += f"; energy budget closed within {res['closure']:.2%}, {int(res['removed_nodes'])} nodes removed"
    print(line)

    if a.fig:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(9, 4.5))
        ax.plot(disp_rec, stress_rec / 1e6, lw=0.6, color="tab:blue")
        ax.set_xlabel("indentor displacement (m)")
        ax.set_ylabel("mean indentor stress (MPa)", color="tab:blue")
        ax2 = ax.twinx()
        ax2.plot([r[1] for r in rows], [r[2] for r in rows], "o-", ms=3, color="tab:red")
        ax2.set_ylabel("stand-off of the rigid sheet (m)", color="tab:red")
        ax2.set_ylim(bottom=0.0)
        ax.set_title("load, and the rigid sheet's distance from the indentor")
        fig.tight_layout()
        fig.savefig(a.fig, dpi=110)
        print(f"wrote {a.fig}", file=sys.stderr)


if __name__ == "__main__":
    main()
