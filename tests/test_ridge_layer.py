"""Ridge 1 at full size (examples/ridge/in.ridge1 with its defaults, 804 nodes, 12 s after
the impact; about 5 s on 1 core): the paper's account of the scene (section 5), "the
consolidated layer is broken. The forces drop at that stage":
- the consolidated layer breaks: within 0.5 s at least 3 of its bonds break (a crack
  through its 2 node rows), found as tools/ridge_figures.py finds it;
- the horizontal force drops after it: the lowest force in the second after the failure is
  at most 0.7 x the peak before it;
- that peak is of the paper's order: within a factor 1.5 of its 0.36 MN/m;
- nothing is lost, and the far edge keeps its 0.2 m/s.
"""
import os
import sys

import numpy as np
from icetest import ROOT, check, finish, read_columns, run, workdir

sys.path.insert(0, os.path.join(ROOT, "tools"))
from ridge_figures import layer_failure  # noqa: E402

wd = workdir("ridge_layer")
DECK = os.path.join(ROOT, "examples", "ridge", "in.ridge1")
_, text = run(DECK, wd, {"dumpdt": 0, "out": "full", "pot": os.path.join(ROOT, "potentials"),
                         "here": os.path.join(ROOT, "examples", "ridge")})
forces = read_columns(os.path.join(wd, "full.forces"))
t = [r[0] for r in forces]
fx = [r[1] for r in forces]
lf = layer_failure(os.path.join(wd, "full"), np.array(t), np.array(fx))
check(lf is not None and lf[1] >= 3,
      "the consolidated layer breaks: " + (f"{lf[1]:.1f} of its bonds within 0.5 s from t = {lf[0]:.3f} s"
                                           if lf else "no layer bond broke"))
if lf:
    tf, n, before, low, tlow = lf
    check(low <= 0.7 * before, f"the force drops after it: {before / 1e6:.3f} MN/m before, "
          f"{low / 1e6:.3f} MN/m at {tlow:.2f} s ({low / before - 1:+.0%}; at most -30 %)")
    check(0.36e6 / 1.5 <= before <= 0.36e6 * 1.5,
          f"peak before the failure {before / 1e6:.3f} MN/m: within a factor 1.5 of the paper's 0.36 MN/m")
check("Bond atoms missing" not in text and "Lost atoms" not in text, "no 'Bond atoms missing', no 'Lost atoms'")
dat = read_columns(os.path.join(wd, "full.dat"))
vfar = [r[5] for r in dat]
check(max(abs(v - 0.2) for v in vfar) < 1e-9, f"far edge at vx = 0.2 m/s (from {min(vfar):.10g} to {max(vfar):.10g})")
finish()
