"""bond ice/viscoelastic on a single bond (atom 1 held, atom 2 driven):
- creep: pulled at constant velocity v, the force reaches the steady Glen value
  B v^(1/3) within 0.5%, for v over three decades;
- relaxation: stretched at once by delta0, then held, the force follows
  F(t) = F0 / sqrt(1 + 2 k F0^2 t / B^3) within 0.5% over a decade of decay;
- limits: a weak dashpot carries almost no steady force; a time step 1e4 times the
  viscous time scale stays finite and right;
- restart: the viscous elongation is carried, a restarted creep run is bit-identical.
"""
import math
import os
from icetest import check, finish, run, thermo, two_atoms, workdir

DECK = two_atoms() + """
bond_style ice/viscoelastic
bond_coeff 1 ${k} ${B} 3 inf
group a1 id 1
group a2 id 2
fix hold1 a1 setforce 0.0 0.0 0.0
fix hold2 a2 setforce 0.0 0.0 0.0
fix 1 all nve
timestep ${dt}
variable x2 equal x[2]
thermo_style custom step time v_x2 f_hold1[1]
thermo_modify norm no format float %.15g
run 0
"""
wd = workdir("viscoelastic")

# --- creep ------------------------------------------------------------------
k, B = 1.0e9, 1.9e7
for v in (1e-4, 1e-3, 1e-2, 1e-1):
    fss = B * v ** (1.0 / 3.0)
    tau = fss / (k * v)               # time to build up the steady elastic stretch
    dt = tau / 200.0
    steps = 4000                      # 20 tau
    deck = DECK + f"velocity a2 set {v} 0.0 0.0 units box\nthermo {steps // 20}\nrun {steps}\n"
    _, out = run(deck, wd, {"k": k, "B": B, "dt": dt})
    f_end = thermo(out)[-1]["f_hold1[1]"]
    err = f_end / fss - 1
    check(abs(err) < 0.005, f"creep v = {v:g} m/s: F = {f_end:.6e} N, B v^(1/3) = {fss:.6e} N, error {err:+.2e}")

# --- relaxation --------------------------------------------------------------
delta0 = 2.0e-3
F0 = k * delta0
t_end = 99.0 * B ** 3 / (2.0 * k * F0 ** 2)   # F falls to F0/10
steps = 20000
dt = t_end / steps
deck = DECK + f"set atom 2 x {1.0 + delta0}\nthermo 200\nrun {steps}\n"
_, out = run(deck, wd, {"k": k, "B": B, "dt": dt})
rows = [r for r in thermo(out) if r["Step"] > 0]
worst = 0.0
for r in rows:
    t = r["Step"] * dt
    fexp = F0 / math.sqrt(1.0 + 2.0 * k * F0 ** 2 * t / B ** 3)
    worst = max(worst, abs(r["f_hold1[1]"] / fexp - 1))
ratio = rows[-1]["f_hold1[1]"] / F0
check(ratio < 0.11, f"relaxation: the force decays by a decade (F_end/F0 = {ratio:.4f})")
check(worst < 0.005, f"relaxation: F(t) = F0/sqrt(1 + 2 k F0^2 t/B^3) within {worst:.2e} (< 0.5%) over {len(rows)} samples")

# --- limits -------------------------------------------------------------------
v = 1e-2
deck = DECK + f"velocity a2 set {v} 0.0 0.0 units box\nthermo 100\nrun 1000\n"
_, out = run(deck, wd, {"k": k, "B": 1.0e2, "dt": 1e-3})
f_end = thermo(out)[-1]["f_hold1[1]"]
check(abs(f_end) < 1e-5 * k * v * 1.0, f"weak dashpot (B = 1e2): steady force {f_end:.3e} N (elastic bond would carry {k*v*1.0:.1e} N)")
check(abs(f_end / (1e2 * v ** (1 / 3)) - 1) < 0.005, "weak dashpot: steady force is still B v^(1/3)")
# dt far beyond the viscous time scale tau = B^3/(k F^2) ... take dt = 1e4 tau_creep
fss = B * v ** (1 / 3)
tau = fss / (k * v)
deck = DECK + f"velocity a2 set {v} 0.0 0.0 units box\nthermo 1\nrun 50\n"
_, out = run(deck, wd, {"k": k, "B": B, "dt": 1e4 * tau})
fs = [r["f_hold1[1]"] for r in thermo(out)]
check(all(math.isfinite(f) for f in fs) and abs(fs[-1] / fss - 1) < 1e-6,
      f"dt = 1e4 x the viscous time: finite, steady force {fs[-1]:.6e} N = B v^(1/3) {fss:.6e} N")

# --- restart carries delta_v -----------------------------------------------------
v, dt = 1e-3, 0.05
base = DECK + f"velocity a2 set {v} 0.0 0.0 units box\nthermo 100\n"
_, out_c = run(base + "run 400\n", wd, {"k": k, "B": B, "dt": dt})
_, _ = run(base + "run 200\nwrite_restart ve.restart\n", wd, {"k": k, "B": B, "dt": dt})
_, out_b = run("""read_restart ve.restart
fix hold1 a1 setforce 0.0 0.0 0.0
fix hold2 a2 setforce 0.0 0.0 0.0
fix 1 all nve
thermo 100
thermo_style custom step time f_hold1[1]
thermo_modify norm no format float %.15g
run 200
""", wd, {})
fc, fb = thermo(out_c)[-1]["f_hold1[1]"], thermo(out_b)[-1]["f_hold1[1]"]
check(fc == fb, f"restart: force after 200 + 200 steps {fb:.15g} N equals the continuous run's {fc:.15g} N")
finish()
