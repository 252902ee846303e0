#!/usr/bin/python3
"""Figure of examples/fracture (results.txt and work/*.dat of run.sh):
left, the failure stress of the centre-cracked plates scaled with the lattice
(W = H = 64 l, a = 8 l and 16 l) over LEFM's, against l_ch / l, for both rules of the
material set (ice_rule toughness and strength); middle, the strips' failure stress over
sigma_t against l; right, stress against nominal strain of the plates at l = 1 m.

  /usr/bin/python3 tools/fracture_figures.py [examples/fracture] [examples/fracture/fracture-plate.png]

The figure goes into the example folder (ignored by git); doc/figures/fracture-plate.png is
the committed copy: cp examples/fracture/fracture-plate.png doc/figures/ to refresh it.
"""
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ex = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "examples", "fracture")
out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ex, "fracture-plate.png")

plates, strips = {}, {}
for line in open(os.path.join(ex, "results.txt")):
    name = line.split()[0]
    m = re.match(r"(toughness|strength)_(plate|strip)_l([0-9.]+)(?:_a(\d+))?$", name)
    if not m:
        continue
    l = float(m.group(3))
    lch = float(re.search(r"l_ch = E G_F / sigma_t\^2 = ([0-9.e+-]+) m", line).group(1))
    if m.group(2) == "plate":
        ratio = float(re.search(r"LEFM .*; ratio ([0-9.]+)", line).group(1))
        plates.setdefault((m.group(1), m.group(4)), []).append((lch / l, ratio))
    else:
        ratio = float(re.search(r"sigma_t = [0-9.e+]+ Pa, ratio ([0-9.]+)", line).group(1))
        strips.setdefault(m.group(1), []).append((l, ratio))

fig, ax = plt.subplots(1, 3, figsize=(14, 4))
style = {"toughness": "o-", "strength": "s--"}
for (rule, a), pts in sorted(plates.items()):
    pts.sort()
    ax[0].plot([p[0] for p in pts], [p[1] for p in pts], style[rule], label=f"ice_rule {rule}, a = {a} l")
ax[0].axhspan(0.9, 1.1, color="0.9")
ax[0].axhline(1.0, color="k", lw=0.8)
ax[0].set_xscale("log")
ax[0].set_xlabel("l_ch / l")
ax[0].set_ylabel("failure stress / LEFM")
ax[0].set_title("centre-cracked plate, W = H = 64 l")
for rule, pts in sorted(strips.items()):
    pts.sort()
    ax[1].plot([p[0] for p in pts], [p[1] for p in pts], style[rule], label=f"ice_rule {rule}")
ax[1].axhline(1.0, color="k", lw=0.8)
ax[1].set_xscale("log")
ax[1].set_xlabel("l (m)")
ax[1].set_ylabel("failure stress / sigma_t")
ax[1].set_title("un-notched strip, 32 l x 48 l")
for name in sorted(os.listdir(os.path.join(ex, "work"))):
    m = re.match(r"(toughness|strength)_plate_l1_a(\d+)\.dat$", name)
    if not m:
        continue
    rows = [list(map(float, ln.split())) for ln in open(os.path.join(ex, "work", name)) if ln.strip() and not ln.startswith("#")]
    ax[2].plot([r[1] * 1e3 for r in rows], [r[2] / 1e3 for r in rows], style[m.group(1)][1:] or "-",
               label=f"ice_rule {m.group(1)}, a = {m.group(2)} m")
ax[2].set_xlabel("nominal strain (1e-3)")
ax[2].set_ylabel("stress on the grips (kPa)")
ax[2].set_title("plates at l = 1 m (sea_ice_gf)")
for x in ax:
    x.legend(fontsize=7)
fig.tight_layout()
os.makedirs(os.path.dirname(out), exist_ok=True)
fig.savefig(out, dpi=110)
print("wrote", out)
