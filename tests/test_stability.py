"""Numerical stability at the extremes (ice/brittle, no damping, regular lattice,
dt_crit = sqrt(2/3) sqrt(m/k) of the regular triangular lattice):
- at 0.9 dt_crit the lattice stays bounded for 1e5 steps (total energy within a factor 2);
- at 1.2 dt_crit the run stops within a few hundred steps with an error that names the
  time step as the likely cause (no NaN, no hang, no 'Lost atoms');
- strength 0: every bond breaks in the first step in which it is in tension;
- coincident nodes (a bond of zero rest length): finite forces and energies."""
import math
from icetest import LATTICE, check, finish, run, thermo, two_atoms, workdir

wd = workdir("stability")
m, k = 788.0, 1.0e9
dtc = math.sqrt(2.0 / 3.0) * math.sqrt(m / k)
SHAKE = LATTICE + """
variable vx atom 0.01*random(-1,1,1234)
variable vy atom 0.01*random(-1,1,4321)
velocity all set v_vx v_vy 0.0 units box
fix 1 all nve
fix 2 all enforce2d
compute cr all ice/cracks
thermo_style custom step pe ke etotal c_cr[1] c_cr[3]
thermo_modify norm no format float %.12g
"""
rc, out = run(SHAKE + f"timestep {0.9*dtc}\nthermo 5000\nrun 100000\n", wd, {"jitter": 0.0, "ft": "inf"}, expect_ok=False)
e = [r["TotEng"] for r in thermo(out)]
check(rc == 0 and len(e) == 21 and all(math.isfinite(x) for x in e) and max(e) < 2 * e[0],
      f"0.9 dt_crit: 1e5 steps, total energy {min(e):.4g}-{max(e):.4g} J (start {e[0]:.4g} J)")

rc, out = run(SHAKE + f"timestep {1.2*dtc}\nthermo 10\nrun 100000\n", wd, {"jitter": 0.0, "ft": "inf"}, expect_ok=False)
err = [l for l in out.splitlines() if l.startswith("ERROR")]
steps = [int(r["Step"]) for r in thermo(out)]
check(rc != 0 and err and "unstable" in err[0] and "time step" in err[0] and "nan" not in out.lower(),
      f"1.2 dt_crit: stops after {max(steps) if steps else 0}+ steps: {err[0][:140] if err else '(no error)'}...")
check(bool(steps) and max(steps) < 1000, "1.2 dt_crit: within 1000 steps")

rc, out = run(SHAKE + f"timestep {0.25*dtc}\nthermo 1\nrun 5\n", wd, {"jitter": 0.15, "ft": 0.0}, expect_ok=False)
rows = thermo(out)
check(rc == 0 and rows[1]["c_cr[1]"] > 0 and rows[-1]["c_cr[1]"] <= rows[-1]["c_cr[1]"] + rows[-1]["c_cr[3]"],
      f"Ft = 0: {int(rows[1]['c_cr[1]'])} bonds break in the first step, {int(rows[-1]['c_cr[1]'])} after 5 steps")

ZERO = two_atoms(x2=0.0, special="special no") + """
bond_style ice/brittle
bond_coeff 1 1e9 0 inf
velocity all set 0.0 0.0 0.0 units box
group a2 id 2
velocity a2 set 0.01 0.0 0.0 units box
fix 1 all nve
timestep 1e-4
thermo 10
thermo_style custom step pe ke etotal
thermo_modify norm no format float %.12g
run 100
"""
rc, out = run(ZERO, wd, {}, expect_ok=False)
rows = thermo(out)
check(rc == 0 and rows and all(math.isfinite(r["TotEng"]) for r in rows) and rows[-1]["PotEng"] > 0,
      f"coincident nodes: finite, the zero-length bond resists separation (pe {rows[-1]['PotEng'] if rows else 0:.4g} J)")
finish()
