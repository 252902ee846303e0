"""No silent nonsense: inputs that used to run to the end with NaN, blow-ups or physics
switched off, or were accepted without a word, now stop with a clear error (or warn
where the run can still be right). One case per finding, on an 80-node lattice or two
atoms; errors are checked by their message, warnings by their text."""
from icetest import LATTICE, check, finish, run, workdir, two_atoms

wd = workdir("silent")
SMALL = {"nx": 10, "ny": 16}
ROWS = """
variable ytop equal $(bound(all,ymax))-0.3
region rtop block INF INF ${ytop} INF INF INF units box
region rbot block INF INF INF $(bound(all,ymin)+0.3) INF INF units box
group top region rtop
group bot region rbot
group mid subtract all top bot
"""
BRITTLE = LATTICE + ROWS   # ice/brittle, Ft from -var ft
TWO = two_atoms() + "bond_style ice/brittle\nbond_coeff 1 1e9 0 1e5\n"


def expect(label, deck, words, v=None, np=1, warn=False):
    rc, out = run(deck, wd, dict(SMALL, **(v or {})), np=np, expect_ok=warn)
    text = " ".join(out.split())
    if warn:
        ok = rc == 0 and all(w in text for w in words)
    else:
        ok = rc != 0 and "ERROR" in out and all(w in text for w in words) and "Segmentation" not in out
    if not ok:
        print(out[-1500:])
    check(ok, f"{label}: {'warning' if warn else 'error'} naming {words}")
    return out


# 1. ice/indenter under run_style respa
expect("indenter with respa", BRITTLE + """run_style respa 2 2
fix ind mid ice/indenter segment 0 2 9 2 kn 1e9 radius 0.5
fix n mid nve
run 3
""", ["ice/indenter", "does not support run_style respa"], {"ft": 1e5})
# 2. a segment whose squared length overflows
expect("segment +-1e160", BRITTLE + "fix ind mid ice/indenter segment -1e160 2 1e160 2 kn 1e9 radius 0.5\nrun 0\n",
       ["ice/indenter", "too long", "overflows"], {"ft": 1e5})
# 3. drive moving a 2-D run out of the plane
expect("drive z in 2-D", BRITTLE + "fix d top ice/drive NULL 0.1 5.0\nfix n mid nve\nfix e all enforce2d\nrun 10\n",
       ["ice/drive", "2-D", "z velocity must be NULL or 0"], {"ft": 1e5})
# 4. a blown-up visco-elastic run (timestep 1951 x the critical one)
expect("ice/viscoelastic blow-up", BRITTLE.replace("bond_style ${style}", "bond_style ice/viscoelastic") + """
fix d top ice/drive 0.0 0.1 NULL
fix hold bot ice/drive 0.0 0.0 NULL
fix n mid nve
fix e all enforce2d
timestep 1.0
run 100
""", ["ice/viscoelastic", "intact bond", "unstable"], {"style": "ice/viscoelastic", "coeffs": "1e9 1.9e7 3 inf"})
# 5. minimize with breakable bonds
expect("minimize with breakable bonds", BRITTLE + """fix hold bot setforce 0 0 0
fix pull top addforce 0 1e5 0
min_style cg
minimize 1e-12 1e-12 200 2000
""", ["ice/brittle", "minimize with breakable bonds", "Ft inf"], {"ft": 1e5})
out = run(BRITTLE + """fix hold bot setforce 0 0 0
fix pull top addforce 0 1e5 0
fix_modify pull energy yes
minimize 1e-12 1e-12 200 2000
""", wd, dict(SMALL, ft="inf"))[1]
check("Minimization stats" in out, "minimize with Ft inf still runs")
# 6. explicit drag beyond its stability limit
expect("buoyancy drag 1e12", BRITTLE + """fix g all gravity 9.81 vector 0 -1 0
fix b all ice/buoyancy rho_w 1025 level 5 rho_ice 910 drag 1e12 0
fix n all nve
timestep 1.78e-4
run 1
""", ["ice/buoyancy", "CL dt / m", "unstable"], {"ft": 1e5})
# 7. a drive velocity whose kinetic energy overflows
expect("drive 1e308", BRITTLE + "fix d top ice/drive NULL 1e308 NULL\nfix n mid nve\nrun 1\n",
       ["ice/drive", "too large", "overflows"], {"ft": 1e5})
# unfix of the per-bond state between runs
expect("unfix ICE_BOND_STATE", BRITTLE + "fix n all nve\nrun 1\nunfix ICE_BOND_STATE\nrun 1\n",
       ["ice/brittle", "per-bond state", "was deleted", "do not unfix"], {"ft": 1e5})
# ice/brittle after an ice/viscoelastic run
expect("ice/brittle after ice/viscoelastic", BRITTLE.replace("bond_style ${style}", "bond_style ice/viscoelastic") +
       "fix n all nve\nrun 1\nbond_style ice/brittle\nbond_coeff 1 1e9 0 1e5\nrun 1\n",
       ["ice/brittle", "ice/viscoelastic to ice/brittle", "not supported"],
       {"style": "ice/viscoelastic", "coeffs": "1e9 1.9e7 3 1e5"})
# compute ice/cracks after another bond style replaced ice/brittle
out = run(BRITTLE + """fix d top ice/drive 0.0 1.0 NULL
fix hold bot ice/drive 0.0 0.0 NULL
fix n mid nve
fix e all enforce2d
compute cr all ice/cracks
thermo_style custom step c_cr[1] c_cr[3]
timestep 1e-4
run 400
bond_style harmonic
bond_coeff 1 5e8 1.0
run 0
""", wd, dict(SMALL, ft=1e5))[1]
rows = [l.split() for l in out.splitlines() if len(l.split()) == 3 and l.split()[0].isdigit()]
broken_before, broken_after = float(rows[-2][1]), float(rows[-1][1])
print(f"cracks: {broken_before:.0f} broken under ice/brittle, {broken_after:.0f} after bond_style harmonic")
check(broken_before > 0 and broken_after == 0, "compute ice/cracks counts no broken bonds under bond_style harmonic")
# a huge k: the critical time step bound does not overflow to 0
out = run(two_atoms() + "bond_style ice/brittle\nbond_coeff 1 1e308 0 inf\nfix n all nve\nrun 0\n", wd)[1]
line = [l for l in out.splitlines() if "critical time step" in l and "=" in l][0]
bound = float(line.split("=")[1].split(";")[0])
check(bound > 0.0, f"k = 1e308: the critical time step bound is {bound:.3g}, not 0")
# Ft = 1e400 is not read as inf
expect("Ft = 1e400", two_atoms() + "bond_style ice/brittle\nbond_coeff 1 1e9 2.8e4 1e400\n", ["ice/brittle", "Ft"])
# a store under another ID
expect("fix foo all ice/bond/state 2", TWO + "fix foo all ice/bond/state 2\n", ["ice/bond/state", "ICE_BOND_STATE"])
# pair_modify shift with ice/contact
expect("pair_modify shift", TWO.replace("create_bonds", "special_bonds lj 0.0 1.0 1.0\ncreate_bonds") +
       "comm_modify vel yes\npair_style ice/contact\npair_coeff 1 1 kn 1e9 mu 0.3 d 1.0\npair_modify shift yes\nrun 0\n",
       ["ice/contact", "pair_modify shift does not apply"])
# a contact too stiff for the time step
out = expect("contact kn 1e300", two_atoms(x2=1.5, special="").replace("boundary s s p", "boundary f f p")
             .replace("create_bonds single/bond 1 1 2", "") + """comm_modify vel yes
special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0
pair_style ice/contact
pair_coeff 1 1 kn 1e300 d 1.0
bond_style zero
bond_coeff 1 1.0
fix n all nve
timestep 1.78e-4
run 0
""", ["ice/contact", "critical time step", "unstable"], warn=True)
# issue 31, item 4: structures and contacts, as the bond styles check bonds
IND80 = {"nx": 10, "ny": 8, "ft": 1e5}    # 80 nodes, l = 1 m
# a node radius in the wrong units (it ran to KE 3e22 J with f_ind[2] = -2e16 N at step 0)
expect("indenter radius 1e6 on a lattice of l = 1 m", BRITTLE + """fix ind mid ice/indenter segment 0 2 9 2 kn 1e9 radius 1e6
fix n mid nve
fix 2 all enforce2d
timestep 1e-4
run 100
""", ["Fix ice/indenter ind: the node radius R = 1e+06 is", "times the lattice spacing l = 1.00", "typically l/2"], IND80)
expect("indenter radius larger than the spacing", BRITTLE + """fix ind mid ice/indenter segment 0 -3 9 -3 kn 1e9 radius 2
fix n mid nve
run 0
""", ["Fix ice/indenter ind: the node radius R = 2 is larger than the lattice spacing", "disks of bonded neighbours overlap"],
       IND80, warn=True)
# the structure placed inside the ice: its springs' energy becomes kinetic energy
expect("indenter inside the ice", BRITTLE + """fix ind mid ice/indenter segment 0 2 9 2 kn 1e9 radius 0.5
fix n mid nve
run 0
""", ["Fix ice/indenter ind:", "node(s) overlap the structure by more than R/2", "inside the ice"], IND80, warn=True)
# a time step above the contact's critical one: each impact multiplies the node's energy
out = expect("indenter contact unstable for the time step", two_atoms(x2=1.0) + """bond_style ice/brittle
bond_coeff 1 1e9 0 1e5
fix ind all ice/indenter segment 1.52 -3 1.52 3 kn 1e13 radius 0.5
fix n all nve
velocity all set 0.1 0.0 0.0 units box
timestep 1.0e-4
thermo 1000
thermo_style custom step ke
run 10000
""", ["Fix ice/indenter ind: timestep 0.0001 against the contact's critical time step", "unstable"], warn=True)
kes = [float(l.split()[1]) for l in out.splitlines() if len(l.split()) == 2 and l.split()[0].isdigit()]
print(f"  (kinetic energy {kes[0]:.3g} J at step 0, {max(kes):.3g} J at most: the warning's case)")
# a node hitting the structure at a speed no ice lattice reaches
expect("indenter contact at 8e5 m/s", two_atoms(x2=1.0) + """bond_style ice/brittle
bond_coeff 1 1e9 0 1e5
fix ind all ice/indenter segment 1.6 -3 1.6 3 kn 1e9 radius 0.5
fix n all nve
velocity all set 0.0 0.0 0.0 units box
group two id 2
velocity two set 8.0e5 0.0 0.0 units box
timestep 1.0e-8
run 100
""", ["Fix ice/indenter ind: node 2 touches the structure at", "the run has gone unstable", "kinetic energy grows"])

# issue 31, item 5: an atom that leaves through an f boundary is named as such, not as the
# ghost cutoff (three bonded atoms drift out of the box at 10 m/s)
LOST = """
units si
dimension 2
boundary f f p
atom_style bond
atom_modify map array
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 2
create_atoms 1 single 3.4 0.0 0.0 units box
create_atoms 1 single 3.9 0.0 0.0 units box
create_atoms 1 single 4.4 0.0 0.0 units box
mass 1 1.0
create_bonds single/bond 1 1 2
create_bonds single/bond 1 2 3
bond_style ice/brittle
bond_coeff 1 1e9 0 1e5
velocity all set 10.0 0.0 0.0 units box
fix 1 all nve
fix 2 all enforce2d
timestep 1e-6
thermo 100000
"""
expect("an atom lost through an f boundary", LOST + "run 200000\n",
       ["Bond style ice/brittle: atom 3 of intact bond 2-3 is no longer in the box", "non-periodic (f) boundary",
        "2 of 3 atoms are left"])
out = expect("an atom lost, thermo_modify lost warn", LOST + "thermo_modify lost warn\nrun 200000\n",
             ["atom 3 of intact bond 2-3 is no longer in the box", "Lost atoms: original 3 current 2"], warn=True)
# and the ghost cutoff where that is the cause: an intact bond longer than the cutoff, on 2 ranks
expect("an intact bond beyond the ghost cutoff, 2 ranks", """
units si
dimension 2
boundary f f p
atom_style bond
atom_modify map array
processors 2 1 1
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 2
create_atoms 1 single -2.2 0.0 0.0 units box
create_atoms 1 single -1.2 0.0 0.0 units box
create_atoms 1 single 1.2 0.0 0.0 units box
create_atoms 1 single 2.2 0.0 0.0 units box
mass 1 1.0
create_bonds single/bond 1 1 2
create_bonds single/bond 1 2 3
create_bonds single/bond 1 3 4
comm_modify cutoff 1.0
bond_style ice/brittle
bond_coeff 1 1e9 0 inf
fix 1 all nve
run 10
""", ["Bond style ice/brittle: the atoms of intact bond", "farther apart than the ghost-atom cutoff"], np=2)
finish()
