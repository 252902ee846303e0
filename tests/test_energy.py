"""Energy conservation without damping: b = 0, Ft = inf, dt = 0.25 dt_crit.

dt_crit = sqrt(2/3) sqrt(m/k) (REFERENCE: omega_max^2 = 6 k/m of the regular lattice).
Drift of the total energy over 20,000 steps must be below 1e-3 of the total energy.
Velocity-Verlet's energy fluctuates (by ~(omega dt)^2) about a conserved shadow energy:
the drift is the mean over the last 10% of the samples minus the mean over the first
10% (samples every 10 steps); the fluctuation (max - min) is reported too.
"""
import math
from icetest import LATTICE, check, finish, run, thermo, workdir

m, k = 788.0, 1.0e9
dtcrit = math.sqrt(2.0 / 3.0) * math.sqrt(m / k)
dt = 0.25 * dtcrit
deck = LATTICE + f"""
variable vx atom 0.05*random(-1,1,1234)
variable vy atom 0.05*random(-1,1,4321)
velocity all set v_vx v_vy 0.0 units box
velocity all zero linear
fix 1 all nve
fix 2 all enforce2d
timestep {dt}
thermo 10
thermo_style custom step pe ke etotal
thermo_modify norm no format float %.15g
run 20000
"""
wd = workdir("energy")
for newton in ("on", "off"):
    _, out = run(deck, wd, {"b": 0.0, "ft": "inf", "newton": newton})
    rows = thermo(out)
    e = [r["TotEng"] for r in rows]
    n = max(1, len(e) // 10)
    e0 = e[0]
    drift = (sum(e[-n:]) / n - sum(e[:n]) / n) / e0
    fluct = (max(e) - min(e)) / e0
    print(f"newton_bond {newton}: dt = {dt:.4e} s = 0.25 dt_crit, {len(e)} samples, "
          f"E0 = {e0:.6e} J, drift {drift:.3e}, max-min {fluct:.3e}")
    check(len(rows) == 2001, f"newton_bond {newton}: 2001 thermo rows")
    check(abs(drift) < 1e-3, f"newton_bond {newton}: energy drift {drift:.2e} < 1e-3 over 20,000 steps")
    check(min(r["PotEng"] for r in rows[1:]) > 0, f"newton_bond {newton}: bonds are strained (pe > 0)")
finish()
