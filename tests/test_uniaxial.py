"""Uniaxial compression (paper section 3.1): E and nu of the triangular lattice.

Regular lattice: E within 3% of 2k/(sqrt(3) h), nu = 1/3 within 0.02.
Lattice jittered by +-0.15 l: nu within 0.30-0.37, E reported.
The deck's options, on a small block (20 m x 17.3 m, l = 1 m):
- orient 90 (lattice turned by 90 degrees) runs and gives E within 5% of orient 0;
- load tension with the material's element (fracture yes, sea_ice_gf.brittle) gives a
  positive peak stress (tensile), with broken bonds;
- confine P: the lateral stress from the side reaction is -P within 2% (pure
  confinement, and with the axial loading);
- dt 0 (the default) picks a time step below the bond style's 'critical time step'
  (l = 0.5 m, two material sets), 1.78e-4 s exactly at l = 1 m for sea_ice.brittle.
"""
import math
import os
import re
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

# --- the options, on a small block --------------------------------------------
PEAK = re.compile(r"^ICELATTICE uniaxial: peak stress = (\S+) Pa \(\w+, at \|axial strain\| \S+; (\d+) bonds broken at the end\)", re.M)
LAT = re.compile(r"^ICELATTICE uniaxial: confinement P = \S+ Pa: side reaction lateral stress sigma_lat = (\S+) Pa", re.M)
CRIT = re.compile(r"critical time step \(.*?\) = (\S+); timestep (\S+) = (\S+) of it")
small = {"material": material, "lx": 20, "ly": 17.3, "emax": 0.005, "thold": 0.3}

E = {}
for orient in (0, 90):
    _, out = run(deck, wd, dict(small, orient=orient, out=f"orient{orient}.dat"))
    v = values(out, "ICELATTICE uniaxial:")
    E[orient] = v["E"]
    print(f"orient {orient}: E = {v['E']:.6e} Pa ({v['E']/Etheory:.4f} of theory), nu = {v['nu']:.4f}")
check(abs(E[90] / E[0] - 1) < 0.05, f"orient 90: E = {E[90]:.5e} Pa within 5% of orient 0 ({E[0]:.5e} Pa): ratio {E[90]/E[0]:.4f}")

gf = os.path.join(ROOT, "potentials", "sea_ice_gf.brittle")
_, out = run(deck, wd, dict(small, material=gf, fracture="yes", load="tension", rate=1e-3, emax=0.0015,
                            thold=0, stopdrop=0.5, out="tension.dat"))
m = PEAK.search(out)
v = values(out, "ICELATTICE uniaxial: end of loading:")
nbroken = int(m.group(2)) if m else 0
peak = float(m.group(1)) if m else float("nan")
print(f"tension, sea_ice_gf.brittle, fracture yes: peak stress = {peak:.4e} Pa = {peak/0.4e6:.3f} sigma_t")
check(m is not None and peak > 0, f"load tension: peak stress {peak:.4e} Pa > 0")
check(v.get("axial", 0) > 0, f"load tension: axial strain at the end {v.get('axial', 0):.3e} > 0")
check(nbroken > 0, f"load tension: {int(nbroken)} broken bonds at the end")
check(0.1 < peak / 0.4e6 < 1.5, f"load tension: peak / sigma_t = {peak/0.4e6:.3f} within 0.1-1.5")

P = 2.0e5
for label, extra in (("pure confinement", {"rate": 1e-9, "emax": 1e-12, "thold": 0.6}),
                     ("confinement and axial loading", {"orient": 90})):
    _, out = run(deck, wd, dict(small, confine=P, out="confine.dat", **extra))
    m = LAT.search(out)
    slat = float(m.group(1)) if m else float("nan")
    check(m is not None and abs(slat / -P - 1) < 0.02, f"{label}: confine {P:g} Pa: lateral stress from the side reaction {slat:.5e} Pa = {slat/-P:.4f} x (-P), within 2%")

for mat, l in (("sea_ice.brittle", 1.0), ("sea_ice_gf.brittle", 0.5), ("keel_rubble.brittle", 0.5)):
    _, out = run(deck, wd, dict(small, material=os.path.join(ROOT, "potentials", mat), l=l, emax=1e-4, thold=0.01,
                                out="dt.dat"))
    m = CRIT.search(out)
    crit, dt, frac = (float(m.group(i)) for i in (1, 2, 3)) if m else (float("nan"),) * 3
    check(m is not None and dt < crit, f"dt 0, {mat}, l = {l} m: time step {dt:.4g} s below the critical {crit:.4g} s ({frac:.3f} of it)")
    if mat == "sea_ice.brittle":
        check("time step 0.000178 s" in out, "dt 0, sea_ice.brittle, l = 1 m: the paper's 1.78e-4 s")
finish()
