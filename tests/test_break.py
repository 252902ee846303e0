"""One bond pulled at constant velocity breaks in the first step in which its force
exceeds Ft; afterwards it carries no tension, but it carries compression again when
pushed back below r0 (F = min(0, k (r - r0) + b dr/dt)). With `bond_style ice/brittle
break spring` the breaking test compares the spring's force alone, k (r - r0), with Ft
(the force itself still has the dashpot).

Atom 1 is held at rest (its bond force is read from fix setforce), atom 2 moves at
+v, then at -v. Its position at step n is exact (x2 = x20 +- n v dt), so the force of
every step is known: F_n = k (r_n - r0) + b dr/dt.
"""
import math
from icetest import check, finish, run, thermo, workdir

DECK = """
units si
dimension 2
boundary f f p
atom_style bond
atom_modify map array
comm_modify vel yes
newton on ${newton}
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 1
create_atoms 1 single 0.0 0.0 0.0 units box
create_atoms 1 single ${r0} 0.0 0.0 units box
mass 1 788.0
create_bonds single/bond 1 1 2
bond_style ice/brittle
bond_coeff 1 ${k} ${b} ${ft}
group a1 id 1
group a2 id 2
fix hold1 a1 setforce 0.0 0.0 0.0
fix hold2 a2 setforce 0.0 0.0 0.0
fix 1 all nve
compute cr all ice/cracks
velocity a2 set ${v} 0.0 0.0 units box
timestep ${dt}
thermo 1
variable x2 equal x[2]
variable v2 equal vx[2]
thermo_style custom step v_x2 v_v2 f_hold1[1] c_cr[1] c_cr[3] pe
thermo_modify norm no format float %.15g
run ${n1}
velocity a2 set -${v} 0.0 0.0 units box
run ${n2}
"""
wd = workdir("break")
cases = [dict(k=1.0e9, b=0.0, ft=1.05e5, v=0.1, dt=1.0e-4, r0=1.0),
         dict(k=1.0e9, b=2.8e4, ft=1.0e5, v=0.1, dt=1.0e-4, r0=1.0),
         dict(k=3.0e7, b=1.0e3, ft=2.5e4, v=0.37, dt=2.0e-4, r0=0.83)]
runs = [(c, newton, "total") for c in cases for newton in ("on", "off")]
# break spring, with Ft half a step's spring increment off a tie with k n v dt
runs += [(dict(c, ft=c["ft"] + 0.5 * c["k"] * c["v"] * c["dt"]), "on", "spring") for c in cases if c["b"] > 0.0]
for c, newton, breakon in runs:
        k, b, ft, v, dt, r0 = (c[x] for x in ("k", "b", "ft", "v", "dt", "r0"))
        bt = b if breakon == "total" else 0.0    # the dashpot's share in the breaking test
        # first step n with k n v dt + bt v > Ft
        nbreak = math.floor((ft - bt * v) / (k * v * dt)) + 1
        n1 = nbreak + 20
        n2 = 2 * n1 + 20
        deck = DECK if breakon == "total" else DECK.replace("bond_style ice/brittle", "bond_style ice/brittle break spring")
        _, out = run(deck, wd, dict(c, newton=newton, n1=n1, n2=n2))
        rows = thermo(out)
        label = f"k={k:g} b={b:g} Ft={ft:g} v={v:g} newton {newton} break {breakon}"
        ok_before = ok_after = ok_comp = ok_total = True
        first_broken = first_over = None
        for r in rows:
            dr = r["v_x2"] - r0
            fexp = k * dr + b * r["v_v2"]    # atom 1 is at rest: dr/dt = vx of atom 2
            f = r["f_hold1[1]"]              # bond force on atom 1, tension > 0
            broken = r["c_cr[1]"] > 0.5
            if fexp - (b - bt) * r["v_v2"] > ft and first_over is None:
                first_over = int(r["Step"])
            ok_total &= r["c_cr[1]"] + r["c_cr[3]"] == 1
            if broken and first_broken is None:
                first_broken = int(r["Step"])
            if not broken:
                ok_before &= abs(f - fexp) <= 1e-9 * abs(fexp) + 1e-6
            elif dr >= 0:
                ok_after &= f == 0.0 and r["PotEng"] == 0.0
            else:
                ok_comp &= abs(f - min(0.0, fexp)) <= 1e-9 * abs(fexp) + 1e-6
                ok_comp &= abs(r["PotEng"] - 0.5 * k * dr * dr) <= 1e-9 * r["PotEng"] + 1e-12
        comp_rows = [r for r in rows if r["v_x2"] < r0 - 1e-9]
        check(first_broken == nbreak == first_over,
              f"{label}: breaks at step {first_broken}; first step with F > Ft: {nbreak} (analytic), {first_over} (from the printed positions)")
        check(ok_before, f"{label}: intact force = k (r - r0) + b dr/dt")
        check(ok_total, f"{label}: broken + intact = 1 in every step")
        check(ok_after, f"{label}: no tension (and no energy) after breaking")
        check(len(comp_rows) > 5 and ok_comp, f"{label}: compression F = min(0, k dr + b dr/dt), energy k dr^2/2 after breaking ({len(comp_rows)} steps with r < r0)")
finish()
