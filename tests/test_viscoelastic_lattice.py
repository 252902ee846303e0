"""ice/viscoelastic in the uniaxial compression of the lattice (paper section 3.2):
- the plateau (yield) stress scales as strain_rate^(1/3): log-log slope 0.333 +- 0.02
  over strain rates 1e-5 .. 1e-1 1/s (reduced 20 x 16 node lattice, +-0.15 l jitter);
- its magnitude at 1e-3 1/s is reported against the regular-lattice steady-creep value
  1.557 B rate^(1/3) / (l h) (REFERENCE section 2) and the sea-ice data range;
- energy balance: work of the top row on the ice = bond energy + kinetic energy +
  dissipated energy (compute ice/energy) within 1% over each run;
- B -> large reproduces the brittle element's E and nu (same lattice).
Slow rates use mass scaling: dt = (loading time)/N and the node mass scaled so that
dt stays at 1/4 of the critical step; the ratio of loading time to wave transit time
is then the same at every rate (quasi-static, inertia-free comparisons).
"""
import math
import os
from icetest import ROOT, check, finish, read_columns, run, values, workdir

deck = os.path.join(ROOT, "examples", "uniaxial", "in.uniaxial")
ve = os.path.join(ROOT, "potentials", "sea_ice.viscoelastic")
wd = workdir("viscoelastic_lattice")
B, k, m0 = 19.0e6, 1.0e9, 910.0 * math.sqrt(3.0) / 2.0
dtcrit = math.sqrt(2.0 / 3.0) * math.sqrt(m0 / k)
EMAX, NSTEPS = 0.03, 6000
base = {"nx": 20, "ny": 16, "material": ve, "thold": 0, "emax": EMAX}


def run_rate(rate, energy="no", extra=None):
    dt = EMAX / rate / NSTEPS
    scale = max(1.0, (dt / (0.25 * dtcrit)) ** 2)
    dt = min(dt, 0.25 * dtcrit * math.sqrt(scale))
    out_name = f"ve_{rate:g}.dat"
    v = dict(base, rate=rate, dt=dt, massscale=scale, energy=energy, out=out_name)
    v.update(extra or {})
    _, out = run(deck, wd, v)
    return values(out, "ICELATTICE uniaxial: end of loading:"), os.path.join(wd, out_name)


def energy_balance(path):
    rows = read_columns(path + ".energy")    # step t power ebond ke edamp ebreak
    work = 0.0
    worst = 0.0
    for a, b in zip(rows, rows[1:]):
        work += 0.5 * (a[2] + b[2]) * (b[1] - a[1])
        stored = b[3] + (b[4] - rows[0][4]) + b[5] + b[6]
        if work > 0.05 * abs(rows[-1][3]):
            worst = max(worst, abs(stored - work) / work)
    return work, stored, worst


rates = [1e-5, 1e-4, 1e-3, 1e-2, 1e-1]
peak = {}
for rate in rates:
    v, path = run_rate(rate, energy="yes" if rate in (1e-5, 1e-3, 1e-1) else "no")
    peak[rate] = v["stress"]
    msg = f"rate {rate:g} 1/s: stress at strain {EMAX} = {v['stress']/1e6:.4f} MPa, lateral/axial = {-v['lateral']/v['axial']:.4f}"
    print(msg)
    if os.path.exists(path + ".energy"):
        w, s, worst = energy_balance(path)
        check(worst < 0.01, f"rate {rate:g}: energy balance: work {w:.6e} J, bond + kinetic + dissipated {s:.6e} J, worst {worst:.2e} (< 1%)")

xs = [math.log10(r) for r in rates]
ys = [math.log10(peak[r]) for r in rates]
n = len(xs)
mx, my = sum(xs) / n, sum(ys) / n
slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
check(abs(slope - 1.0 / 3.0) <= 0.02, f"log-log slope of plateau stress vs strain rate {slope:.4f} (1/3 +- 0.02)")
ref = 1.557 * B * (1e-3) ** (1.0 / 3.0)
tf = [37 * (1e-3) ** 0.22 * (1 - math.sqrt(nu / 270.0)) for nu in (0.0, 60.0)]
print(f"at 1e-3 1/s: {peak[1e-3]/1e6:.3f} MPa = {peak[1e-3]/ref:.3f} of the regular-lattice steady creep value "
      f"{ref/1e6:.3f} MPa; Timco & Frederking (1990) sea ice: {tf[1]:.2f}-{tf[0]:.2f} MPa (porosity 60-0 ppt)")
check(0.85 < peak[1e-3] / ref < 1.1, f"plateau stress at 1e-3 1/s within 15% of the steady-creep value ({peak[1e-3]/ref:.3f})")

# B -> large: the brittle lattice's E and nu
common = {"nx": 20, "ny": 16, "thold": 0.3, "material": os.path.join(ROOT, "potentials", "sea_ice.brittle")}
_, out = run(deck, wd, dict(common, out="brittle.dat"))
vb = values(out, "ICELATTICE uniaxial:")
vematerial = os.path.join(wd, "stiff.viscoelastic")
with open(ve) as f, open(vematerial, "w") as g:
    g.write(f.read().replace("variable ice_Bh   equal 19.0e6", "variable ice_Bh   equal 1.0e15"))
_, out = run(deck, wd, dict(common, material=vematerial, out="stiff.dat"))
vv = values(out, "ICELATTICE uniaxial:")
check(abs(vv["E"] / vb["E"] - 1) < 0.01 and abs(vv["nu"] - vb["nu"]) < 0.01,
      f"B = 1e15: E = {vv['E']:.5e} Pa, nu = {vv['nu']:.4f}; brittle: E = {vb['E']:.5e} Pa, nu = {vb['nu']:.4f}")
finish()
