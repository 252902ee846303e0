"""3-D scene invariance: a floating slab of fcc nodes (jittered, ice/brittle with finite
strength, gravity, fix ice/buoyancy) hit by a moving cone (fix ice/indenter cone with
friction, so its per-node history matters; no dashpots, which a restart cannot
reproduce bit for bit, see tests/test_restart.py):
1. a run continued from a restart file equals the continuous run (broken bonds, cone
   force to 1e-9, potential and kinetic energy to 1e-9 of their sum);
2. 2 MPI ranks give the same cone force as 1 rank to 1e-6 in the first samples of contact,
   lose no atom or bond, and break the same number of bonds within 5 %.
"""
import re
from icetest import check, finish, run, thermo, workdir

wd = workdir("3d_invariance")
SETUP = """
units si
dimension 3
boundary f f f
atom_style bond
atom_modify map array
comm_modify vel yes cutoff 3.0
lattice fcc 1.0
region slab block 0 12 0 8 -0.25 1.75 units lattice
region box block -4 16 -4 12 -4 6 units lattice
create_box 1 box bond/types 1 extra/bond/per/atom 12 extra/special/per/atom 60
create_atoms 1 region slab
mass 1 227.5
pair_style zero 0.9
pair_coeff * *
create_bonds many all all 1 $(0.9/sqrt(2.0)) $(1.1/sqrt(2.0))
pair_style none
neighbor 0.2 bin
neigh_modify delay 0 every 1 check yes
displace_atoms all random 0.1 0.1 0.1 4871 units box
bond_style ice/brittle
bond_coeff 1 1.0e9 0.0 2.0e5
"""
FIXES = """
fix grav all gravity 9.81 vector 0 0 -1
fix float all ice/buoyancy rho_w 1025 level 1.4 volume 0.25
fix cone all ice/indenter cone 15.0 4.0 -2.0 3.0 4.0 1.0 kn 1.0e9 radius 0.4 mu 0.3 move -1.0 0.0 0.0
fix nve all nve
compute cr all ice/cracks
timestep 1.0e-4
thermo 100
thermo_style custom step atoms bonds c_cr[1] f_cone[1] f_cone[3] f_cone[4] pe ke
thermo_modify norm no format float %.15g lost error
"""
full = SETUP + FIXES + "run 4000\n"
_, o_full = run(full, wd, name="in.full")
rows = thermo(o_full)
last = rows[-1]
print("continuous:", last)
check(last["c_cr[1]"] > 20 and max(r["f_cone[4]"] for r in rows) > 0, f"the cone meets the slab and breaks bonds ({int(last['c_cr[1]'])} broken)")

first = SETUP + FIXES + f"run 2000\nwrite_restart {wd}/r3d.restart\n"
run(first, wd, name="in.first")
second = f"""
units si
dimension 3
atom_modify map array
read_restart {wd}/r3d.restart
comm_modify vel yes cutoff 3.0
neighbor 0.2 bin
neigh_modify delay 0 every 1 check yes
""" + FIXES.replace("thermo 250", "thermo 250") + "run 2000\n"
_, o_sec = run(second, wd, name="in.second")
r2 = thermo(o_sec)[-1]
print("restarted: ", r2)
escale = abs(last["PotEng"]) + abs(last["KinEng"])
same = r2["Step"] == last["Step"] and r2["c_cr[1]"] == last["c_cr[1]"] and all(
    abs(r2[c] - last[c]) <= 1e-9 * max(abs(last[c]), 1.0) for c in ("f_cone[1]", "f_cone[3]")) and all(
    abs(r2[c] - last[c]) <= 1e-9 * escale for c in ("PotEng", "KinEng"))
check(same, "restart in 3-D: broken bonds, cone force (x, z), pe and ke equal the continuous run's")

_, o2 = run(full, wd, np=2, name="in.full2")
rows2 = thermo(o2)
n_at, n_b = rows[0]["Atoms"], rows[0]["Bonds"]
check(all(r["Atoms"] == n_at and r["Bonds"] == n_b for r in rows2), f"2 ranks: no atom or bond lost ({int(n_at)} atoms, {int(n_b)} bonds)")
# the samples from the first contact on, while both runs have broken the same bonds
pre = []
for a, b in zip(rows, rows2):
    if a["c_cr[1]"] != b["c_cr[1]"]:
        break
    if abs(a["f_cone[1]"]) > 0:
        pre.append((a, b))
worst = max((abs(a["f_cone[1]"] - b["f_cone[1]"]) / abs(a["f_cone[1]"]) for a, b in pre[:3]), default=1.0)
print("1 rank :", [(r["Step"], r["c_cr[1]"], r["f_cone[1]"]) for r in rows[:12]])
print("2 ranks:", [(r["Step"], r["c_cr[1]"], r["f_cone[1]"]) for r in rows2[:12]])
check(len(pre) > 0 and worst < 1e-6, f"2 ranks vs 1: cone force in the first samples of contact equal to {worst:.1e} ({min(3, len(pre))} samples)")
b1, b2 = last["c_cr[1]"], rows2[-1]["c_cr[1]"]
check(abs(b2 - b1) <= 0.05 * b1, f"2 ranks vs 1: broken bonds {int(b2)} vs {int(b1)} (within 5 %)")
finish()
