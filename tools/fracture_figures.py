#!/usr/bin/python3
"""Figure of examples/fracture: stress against nominal strain of the centre-cracked
plates and strips (work/*.dat of run.sh), with LEFM's failure stress of each plate and
sigma_t as lines.

  /usr/bin/python3 tools/fracture_figures.py [examples/fracture] [doc/figures/fracture-plate.png]
"""
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ex = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "examples", "fracture")
out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "doc", "figures", "fracture-plate.png")
KIC, SIGT, W = 0.25e6, 0.4e6, 16.0

fig, ax = plt.subplots(1, 2, figsize=(10, 4))
for name in sorted(os.listdir(os.path.join(ex, "work"))):
    if not name.endswith(".dat"):
        continue
    rows = [list(map(float, ln.split())) for ln in open(os.path.join(ex, "work", name)) if ln.strip() and not ln.startswith("#")]
    e = [r[1] for r in rows]
    s = [r[2] / 1e3 for r in rows]
    m = re.match(r"(plate|strip)_l([0-9.]+)(?:_a([0-9.]+))?\.dat", name)
    if not m:
        continue
    if m.group(1) == "plate":
        a = float(m.group(3))
        ax[0].plot([x * 1e3 for x in e], s, label=f"l = {m.group(2)} m, a = {a:g} m")
    else:
        ax[1].plot([x * 1e3 for x in e], s, label=f"l = {m.group(2)} m")
for a, ls in ((2.0, "--"), (4.0, ":")):
    ax[0].axhline(KIC / math.sqrt(math.pi * a) * math.sqrt(math.cos(math.pi * a / W)) / 1e3, color="k", ls=ls, lw=0.8,
                  label=f"LEFM, a = {a:g} m")
ax[1].axhline(SIGT / 1e3, color="k", ls="--", lw=0.8, label="sigma_t")
ax[0].set_title("centre-cracked plate W = H = 16 m (sea_ice_gf)")
ax[1].set_title("un-notched strip 8 m x 12 m (sea_ice_gf)")
for x in ax:
    x.set_xlabel("nominal strain (1e-3)")
    x.set_ylabel("stress on the grips (kPa)")
    x.legend(fontsize=7)
fig.tight_layout()
os.makedirs(os.path.dirname(out), exist_ok=True)
fig.savefig(out, dpi=110)
print("wrote", out)
