#!/usr/bin/python3
"""Where the intact sheet is, relative to the indentor, in a long indentation record.

   /usr/bin/python3 tools/standoff.py BONDS_DUMP RECORD [--l 1.0] [--w 6.0] [--min-nodes 20] [--fig FILE]

BONDS_DUMP: the bond dump of examples/indentation/in.indentation with `-var fdump yes`
(rows: atom IDs, Ft, broken; its atom positions in BONDS_DUMP.atoms, the same steps);
RECORD: the deck's output file (time, displacement, mean indentor stress, ...).

At every dumped step: a node is rigid where it keeps at least 4 intact bonds (2 d: the
count a central-force network in d = 2 needs to carry a load, Maxwell's rule; the intact
lattice has 6), and the sheet is every set of at least --min-nodes rigid nodes joined by
intact bonds between rigid nodes (the intact sheet, or its large pieces once it has split). A damaged node with fewer intact bonds belongs to a floppy network
or a loose chunk: it carries load only through contacts once it is packed. The
stand-off is the gap between the indentor's face and the nearest disk (radius l/2) of
the sheet in front of the indentor (nodes whose x lies within the indentor's width);
the buffer is the number of nodes in front of the indentor, between its face and the
sheet, that are not part of the sheet. The face and the
indentor's span come from the deck's geometry at step 0: face at the front row's lowest
y minus l/2, centred on the sheet's x range. Prints a table; with --fig draws the mean
indentor stress and the stand-off against the displacement.
"""
import argparse
import sys

import numpy as np

RIGID = 4    # intact bonds of a rigid node in 2-D (2 d)


def blocks(path):
    """(step, rows) of a LAMMPS dump, one block per dumped step"""
    with open(path) as f:
        text = f.read()
    for part in text.split("ITEM: TIMESTEP\n")[1:]:
        lines = part.split("\n")
        step = int(lines[0])
        n = int(lines[2])
        rows = np.array([line.split() for line in lines[8:8 + n]], dtype=float).reshape(n, -1)
        yield step, rows


def large_clusters(ids, bonds, nmin):
    """mask of ids in the sets of at least nmin nodes joined by the bonds"""
    index = {int(t): k for k, t in enumerate(ids)}
    parent = list(range(len(ids)))

    def find(a):
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for i, j in bonds:
        a, b = index.get(int(i)), index.get(int(j))
        if a is None or b is None:
            continue
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[ra] = rb
    roots = np.array([find(k) for k in range(len(ids))])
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

    rec = np.loadtxt(a.record)
    step_rec, disp_rec, stress_rec = rec[:, 0], rec[:, 2], rec[:, 3]
    atoms = dict(blocks(a.bonds + ".atoms"))
    rows = []
    face = x1 = x2 = None
    for step, b in blocks(a.bonds):
        if step not in atoms:
            continue
        at = atoms[step]
        ids, x, y = at[:, 0], at[:, 1], at[:, 2]
        if face is None:
            if step != 0:
                sys.exit("standoff.py: the dumps must start at step 0 (the deck's geometry)")
            face = y[y < y.min() + 0.25 * a.l].min() - 0.5 * a.l
            xc = 0.5 * (x.min() + x.max())
            x1, x2 = xc - 0.5 * a.w, xc + 0.5 * a.w
        intact = b[b[:, 3] == 0][:, :2] if len(b) else np.zeros((0, 2))
        index = {int(t): k for k, t in enumerate(ids)}
        coord = np.zeros(len(ids), dtype=int)
        for i, j in intact:
            for t in (i, j):
                if int(t) in index:
                    coord[index[int(t)]] += 1
        rigid = coord >= RIGID
        both = [(i, j) for i, j in intact
                if int(i) in index and int(j) in index and rigid[index[int(i)]] and rigid[index[int(j)]]]
        sheet = large_clusters(ids, both, a.min_nodes) & rigid
        span = (x > x1) & (x < x2) & (y > face - a.l)
        front = span & sheet
        gap = (y[front].min() - face - 0.5 * a.l) if front.any() else np.nan
        ysheet = y[front].min() if front.any() else np.inf
        buffer = int((span & ~sheet & (y < ysheet)).sum())
        k = int(np.argmin(np.abs(step_rec - step)))
        rows.append((step, disp_rec[k], gap, buffer, int(sheet.sum()), len(ids)))

    print("| step | displacement (m) | stand-off of the rigid sheet (m) | nodes in the buffer | sheet nodes | nodes |")
    print("| --- | --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| {r[0]} | {r[1]:.3f} | {r[2]:.2f} | {r[3]} | {r[4]} | {r[5]} |")
    after = [r for r in rows if r[1] > 1.0 and np.isfinite(r[2])]
    if after:
        g = np.array([r[2] for r in after])
        print(f"\nafter d = 1 m: stand-off mean {g.mean():.2f} m, min {g.min():.2f} m, max {g.max():.2f} m "
              f"({len(after)} frames); in contact (stand-off < 0.05 l) in {np.mean(g < 0.05 * a.l):.0%} of them")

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
        print(f"wrote {a.fig}")


if __name__ == "__main__":
    main()
