"""Uniaxial compression (paper section 3.1): E and nu of the triangular lattice.

Regular lattice: E within 3% of 2k/(sqrt(3) h), nu = 1/3 within 0.02.
Lattice jittered by +-0.15 l: nu within 0.30-0.37, E reported.
"""
import math
import os
from icetest import ROOT, check, finish, run, values, workdir

deck = os.path.join(ROOT, "examples", "uniaxial", "in.uniaxial")
material = os.path.join(ROOT, "potentials", "sea_ice.brittle")
wd = workdir("uniaxial")
Etheory = 2 * 1.0e9 / (math.sqrt(3.0) * 1.0)

_, out = run(deck, wd, {"jitter": 0.0, "material": material, "out": "regular.dat"})
v = values(out, "ICELATTICE uniaxial:")
print(f"regular lattice: E = {v['E']:.6e} Pa (theory {Etheory:.6e}), nu = {v['nu']:.5f}")
check(abs(v["E"] / Etheory - 1) < 0.03, f"regular lattice: E/E_theory = {v['E']/Etheory:.4f} within 3%")
check(abs(v["nu"] - 1 / 3) < 0.02, f"regular lattice: nu = {v['nu']:.4f} within 0.02 of 1/3")
check(v["broken"] == 0, "no bond breaks with Ft = inf")

_, out = run(deck, wd, {"jitter": 0.15, "material": material, "out": "jittered.dat"})
v = values(out, "ICELATTICE uniaxial:")
print(f"jittered lattice (+-0.15 l): E = {v['E']:.6e} Pa ({v['E']/Etheory:.4f} of the regular-lattice theory), nu = {v['nu']:.5f}")
check(0.30 <= v["nu"] <= 0.37, f"jittered lattice: nu = {v['nu']:.4f} within 0.30-0.37")
check(0.5 < v["E"] / Etheory < 1.1, f"jittered lattice: E/E_theory = {v['E']/Etheory:.4f} (reported)")
rows = [r for r in open(os.path.join(wd, "jittered.dat")) if not r.startswith("#")]
check(len(rows) > 100, f"uniaxial output file has {len(rows)} rows")
finish()
