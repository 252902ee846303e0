"""bond_style ice/softening: the brittle element with a linear softening branch whose
work of fracture is W.

1. One bond, atom 2 moved at prescribed speeds (out past the strength, back into
   compression, out again past u_f): the force of every step is the law's
   (elastic k u; softening Ft (u_f - u)/(u_f - u_t); secant unloading and reloading
   from the largest stretch; the full spring in compression; 0 once broken), and the
   energy it dissipates by damage (compute ice/energy [2]) is W when it breaks.
2. The limit W = Ft^2/(2k) is ice/brittle with `break spring`: the same run on a
   jittered lattice pulled apart gives the same broken bonds and the same energies.
3. Energy balance on the lattice pulled apart with softening (W = 8 Ft^2/(2k), with a
   dashpot): work = bond + kinetic + dissipated within 2 %, also at 0.9 of the critical
   time step bound.
4. Restart: the damage (largest stretch) survives a restart file: the run continued
   from one equals the continuous run.
5. Stability at the extremes: W below Ft^2/(2k) (snap-back) is an error naming the
   limit; a branch too steep for the time step gives a warning, and its work of
   fracture is still counted.
"""
import math
import os
from icetest import FRACTURE, check, finish, run, thermo, two_atoms, workdir

wd = workdir("softening")
k, ft, r0, dt, v = 1.0e9, 1.0e5, 1.0, 1.0e-4, 0.1
ut = ft / k

# --- 1. one bond, force of every step against the law -------------------------------
W = 4.0 * ft * ft / (2.0 * k)      # u_f = 4 u_t
uf = 2.0 * W / ft
DECK1 = two_atoms() + f"""
atom_modify sort 0 0
comm_modify vel yes
bond_style ice/softening
bond_coeff 1 {k} 0.0 {ft} {W}
group a1 id 1
group a2 id 2
fix hold1 a1 setforce 0.0 0.0 0.0
fix hold2 a2 setforce 0.0 0.0 0.0
fix 1 all nve
compute cr all ice/cracks
compute ed all ice/energy
velocity a2 set {v} 0.0 0.0 units box
timestep {dt}
thermo 1
variable x2 equal x[2]
thermo_style custom step v_x2 f_hold1[1] c_cr[1] c_ed[2] pe
thermo_modify norm no format float %.15g
run 25
velocity a2 set -{v} 0.0 0.0 units box
run 35
velocity a2 set {v} 0.0 0.0 units box
run 60
"""
_, out = run(DECK1, wd)
rows = []
for block in thermo(out):
    rows.append(block)
# thermo() gives every row of every run; keep one row per step (a run's first row
# repeats the previous run's last)
seen, seq = set(), []
for r in rows:
    if r["Step"] in seen:
        continue
    seen.add(r["Step"])
    seq.append(r)


def law(u, um):
    """force and new largest stretch of the softening element (b = 0)"""
    if u > ut and u >= um:
        if u >= uf:
            return 0.0, None
        return ft * (uf - u) / (uf - ut), u
    if um > ut and u > 0.0:
        return ft * (uf - um) / ((uf - ut) * um) * u, um
    return k * u, um


um, broken, worst, nsoft, nsecant, ncomp = 0.0, False, 0.0, 0, 0, 0
for r in seq:
    u = r["v_x2"] - r0
    if broken:
        f = k * u if u < 0 else 0.0
    else:
        f, um_new = law(u, um)
        if um_new is None:
            broken, f = True, 0.0
        else:
            if um_new > ut and u >= um:
                nsoft += 1
            elif um > ut and u > 0:
                nsecant += 1
            if u < 0:
                ncomp += 1
            um = um_new
    # f_hold1[1]: the force on atom 1 before setforce zeroes it: +F pulls it toward atom 2
    worst = max(worst, abs(r["f_hold1[1]"] - f) / ft)
check(nsoft >= 10 and nsecant >= 10 and ncomp >= 5, f"the run visits softening ({nsoft} steps), secant ({nsecant}) and compression ({ncomp})")
check(worst < 1e-9, f"one bond: force of every step = the softening law, worst error {worst:.2e} Ft")
last = seq[-1]
check(broken and last["c_cr[1]"] == 1, "the bond breaks once its stretch passes u_f = 2 W / Ft")
check(abs(last["c_ed[2]"] - W) < 1e-9 * W, f"dissipated by damage when broken: {last['c_ed[2]']:.6f} J = W = {W:.6f} J")

# --- 2. the brittle limit ----------------------------------------------------------
DECK2 = FRACTURE + """
compute ed all ice/energy
thermo_style custom step c_cr[1] c_cr[2] pe ke c_ed[1] c_ed[2]
run ${steps}
"""
ftl, bl = 3.0e5, 2.8e4
common = dict(vpull=0.3, steps=2000, every=250, b=bl, ft=ftl)
_, o_b = run(DECK2.replace("bond_style ${style}", "bond_style ${style} break spring"), wd, common)
_, o_s = run(DECK2, wd, dict(common, style="ice/softening", coeffs=f"1e9 {bl} {ftl} {ftl*ftl/2e9!r}"))
rb, rs = thermo(o_b)[-1], thermo(o_s)[-1]
print(f"brittle (break spring): {int(rb['c_cr[1]'])} broken, pe {rb['PotEng']:.8e}, fracture {rb['c_ed[2]']:.8e} J")
print(f"softening W = Ft^2/2k : {int(rs['c_cr[1]'])} broken, pe {rs['PotEng']:.8e}, fracture {rs['c_ed[2]']:.8e} J")
check(rb["c_cr[1]"] > 50 and rb["c_cr[1]"] == rs["c_cr[1]"], f"W = Ft^2/(2k): the same broken bonds as ice/brittle break spring ({int(rs['c_cr[1]'])})")
same = all(abs(rb[c] - rs[c]) <= 1e-9 * max(abs(rb[c]), 1e-30) for c in ("PotEng", "KinEng", "c_ed[1]", "c_ed[2]"))
check(same, "W = Ft^2/(2k): bond energy, kinetic energy, dashpot and fracture energies equal ice/brittle's to 1e-9")

# --- 3. energy balance with softening -------------------------------------------
BAL = FRACTURE + """
compute eb all pe bond
compute ek all ke
compute ed all ice/energy
variable power equal -f_ftop[2]*${vpull}
timestep ${dt}
thermo 1
thermo_style custom step c_cr[1] c_eb c_ek c_ed[1] c_ed[2] v_power
thermo_modify norm no format float %.15g
run ${steps}
"""
# the lattice's critical time step bound: 2/sqrt(2 * 6 k / m), m = 788 kg
dtcrit = 2.0 / math.sqrt(2.0 * 6.0 * 1.0e9 / 788.0)
for label, dtb, steps in (("dt 1e-4", 1.0e-4, 3000), ("dt 0.9 dt_crit", 0.9 * dtcrit, int(3000 * 1e-4 / (0.9 * dtcrit)))):
    Wb = 8.0 * ftl * ftl / 2e9
    _, out = run(BAL, wd, dict(vpull=0.3, steps=steps, b=2.8e4, style="ice/softening", coeffs=f"1e9 2.8e4 {ftl} {Wb!r}", dt=dtb))
    r1 = thermo(out)
    work, worst, n = 0.0, 0.0, 0
    e0 = r1[0]["c_ek"] + r1[0]["c_eb"]
    for a, b in zip(r1, r1[1:]):
        work += 0.5 * (a["v_power"] + b["v_power"]) * dtb
        stored = b["c_eb"] + b["c_ek"] + b["c_ed[1]"] + b["c_ed[2]"] - e0
        if work > 0 and b["Step"] > 100:
            worst = max(worst, abs(stored - work) / work)
            n += 1
    last = r1[-1]
    print(f"softening, {label}: {int(last['c_cr[1]'])} broken; work {work:.6e} J; bond {last['c_eb']:.4e} + kinetic "
          f"{last['c_ek']-r1[0]['c_ek']:.4e} + dashpot {last['c_ed[1]']:.4e} + damage {last['c_ed[2]']:.4e} J")
    check(last["c_cr[1]"] > 20, f"softening, {label}: bonds break ({int(last['c_cr[1]'])})")
    check(n > 100 and worst < 0.02, f"softening, {label}: work = bond + kinetic + dissipated within {worst:.2e} (< 2%) over {n} steps")

# --- 4. restart ------------------------------------------------------------------
RST = FRACTURE + """
compute ed all ice/energy
thermo_style custom step c_cr[1] pe ke c_ed[2]
thermo_modify norm no format float %.15g
run 600
write_restart ${wd}/soft.restart
run 600
"""
READ = """
units si
dimension 2
atom_modify map array
read_restart ${wd}/soft.restart
comm_modify vel yes cutoff 3.0
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
fix 1 all nve
fix 2 all enforce2d
region rtop block INF INF $(bound(all,ymax)-0.3) INF INF INF units box
region rbot block INF INF INF $(bound(all,ymin)+0.3) INF INF units box
group top region rtop
group bot region rbot
fix ftop top setforce 0.0 0.0 0.0
fix fbot bot setforce 0.0 0.0 0.0
compute cr all ice/cracks
compute ed all ice/energy
timestep 1.0e-4
thermo 600
thermo_style custom step c_cr[1] pe ke c_ed[2]
thermo_modify norm no format float %.15g
run 600
"""
Wr = 8.0 * ftl * ftl / 2e9
_, o1 = run(RST, wd, dict(vpull=0.3, every=600, style="ice/softening", coeffs=f"1e9 0 {ftl} {Wr!r}", wd=wd))
_, o2 = run(READ, wd, dict(wd=wd), name="in.read")
a, b = thermo(o1)[-1], thermo(o2)[-1]
print(f"continuous: {a}\nrestarted:  {b}")
check(a["Step"] == b["Step"] and a["c_cr[1]"] == b["c_cr[1]"] and abs(a["PotEng"] - b["PotEng"]) <= 1e-9 * abs(a["PotEng"])
      and abs(a["c_ed[2]"] - b["c_ed[2]"]) <= 1e-9 * abs(a["c_ed[2]"]),
      "restart: broken bonds, bond energy and damage energy equal the continuous run's")

# --- 5. extremes -----------------------------------------------------------------
bad = two_atoms() + f"bond_style ice/softening\nbond_coeff 1 {k} 0 {ft} {0.9*ft*ft/(2*k)!r}\n"
rc, out = run(bad, wd, expect_ok=False, name="in.bad")
check(rc != 0 and "below Ft^2/(2k)" in out and "snap back" in out, "W < Ft^2/(2k): error naming the snap-back limit")
Ws = 1.01 * ft * ft / (2 * k)
steep = DECK1.replace(f"bond_coeff 1 {k} 0.0 {ft} {W}", f"bond_coeff 1 {k} 0.0 {ft} {Ws!r}").replace(f"velocity a2 set {v}", "velocity a2 set 1.0")
assert f"{Ws!r}" in steep
_, out = run(steep, wd, name="in.steep")
check("within one step" in out and "Reduce the timestep" in out, "a softening branch shorter than one step's stretch: a warning")
fin = [r for r in thermo(out)][-1]
# it jumps from u <= u_t to u >= u_f in one step of 1.0 * dt = 1e-4 m: it releases its spring, between W and k (u_t + 1e-4)^2 / 2
top = 0.5 * k * (ut + 1.0 * dt) ** 2
check(Ws * (1 - 1e-9) <= fin["c_ed[2]"] <= top, f"... and its work of fracture is counted: {fin['c_ed[2]']:.4g} J, between W = {Ws:.4g} J and k (u_t + v dt)^2/2 = {top:.4g} J")
finish()
