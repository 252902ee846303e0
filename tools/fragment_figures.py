#!/usr/bin/python3
"""Fragment counts and floe-size distributions of the example scenes (compute ice/fragments).

Reads what a deck run with -var fragments yes writes for output prefix P:
  P.frag  fix ave/time: TimeStep, time (s), fragments of 2+ nodes, nodes in the largest,
          size-weighted mean nodes per fragment, single nodes, volume of the largest
  P.fsd   fix ave/time mode vector of compute ice/fragments' array: per output, rows of
          bin k: 2^k nodes, fragments in it, their nodes, 2^k V0, fragments by volume, their volume

  --indentation P   examples/indentation/in.indentation (its out: P = indentation.dat)
  --ridge1 P        examples/ridge/in.ridge1 (P = ridge1)
  --ridge2 P        examples/ridge/in.ridge2 (P = ridge2)
  --out FILE        the figure (default fig_fragments.png beside the first input)

The figure: (a) fragments of 2 or more nodes and single nodes against time; (b) the
floe-size distribution at the end of each run, the number of fragments per bin of area
(2^k V0 .. 2^(k+1) V0 of ice volume mass/rho, per metre of thickness or width: an area
in m^2; single nodes included), on log axes; (c) where the ice is: the share of the
ice volume in each bin. A Markdown table of the end state is printed.
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ave_time  # noqa: E402


def last_distribution(path):
    """The last block of a fix ave/time mode vector file: rows as an array."""
    blocks, cur, nrows = [], None, 0
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            w = line.split()
            if cur is None or len(cur) == nrows:
                nrows = int(w[1])
                cur = []
                blocks.append(cur)
                continue
            cur.append([float(x) for x in w[1:]])
    return np.array(blocks[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--indentation")
    ap.add_argument("--ridge1")
    ap.add_argument("--ridge2")
    ap.add_argument("--out")
    a = ap.parse_args()
    scenes = [(n, p) for n, p in (("indentation", a.indentation), ("ridge 1", a.ridge1), ("ridge 2", a.ridge2)) if p]
    if not scenes:
        ap.error("give at least one of --indentation, --ridge1, --ridge2")
    out = a.out or os.path.join(os.path.dirname(os.path.abspath(scenes[0][1])), "fig_fragments.png")
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.6))
    print("| scene | nodes at the end | fragments (2+ nodes) | largest (nodes) | size-weighted mean (nodes) | single nodes |")
    print("| --- | --- | --- | --- | --- | --- |")
    for k, (name, prefix) in enumerate(scenes):
        colour = f"C{k}"
        _, d = ave_time.read(prefix + ".frag")
        t, nfrag, largest, mean, single = d[:, 1], d[:, 2], d[:, 3], d[:, 4], d[:, 5]
        ax[0].plot(t, nfrag, color=colour, label=f"{name}: fragments")
        ax[0].plot(t, single, color=colour, ls="--", label=f"{name}: single nodes")
        dist = last_distribution(prefix + ".fsd")
        edge_v, count_v, vol = dist[:, 3], dist[:, 4], dist[:, 5]
        keep = count_v > 0
        ax[1].loglog(edge_v[keep] * np.sqrt(2.0), count_v[keep], "o-", color=colour, label=name)
        share = vol / vol.sum()
        ax[2].semilogx(edge_v[share > 0] * np.sqrt(2.0), share[share > 0], "s-", color=colour, label=name)
        nodes = dist[:, 2].sum()
        print(f"| {name} | {nodes:.0f} | {nfrag[-1]:.0f} | {largest[-1]:.0f} | {mean[-1]:.1f} | {single[-1]:.0f} |")
    ax[0].set_xlabel("time (s)")
    ax[0].set_ylabel("count")
    ax[0].set_title("(a) fragments of 2+ nodes, single nodes")
    ax[0].legend(fontsize=8)
    ax[1].set_xlabel("fragment area (m$^2$ per m of thickness or width; bin centre)")
    ax[1].set_ylabel("fragments per bin (bins of 2$^k$ node areas)")
    ax[1].set_title("(b) floe-size distribution at the end")
    ax[1].legend(fontsize=8)
    ax[2].set_xlabel("fragment area (m$^2$; bin centre)")
    ax[2].set_ylabel("share of the ice volume")
    ax[2].set_title("(c) where the ice is")
    ax[2].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"\nwrote {out}")


if __name__ == "__main__":
    main()
