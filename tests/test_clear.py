"""`clear` in the middle of a deck: the IceLattice styles stay usable in lmp_ice
(ice/brittle before it, ice/viscoelastic and compute ice/cracks after it), and the
bond energies on both sides are the force law's. In a LAMMPS that loads the plugin
(suite configured with ICELATTICE_TEST_LMP), `clear` unloads plugin styles there too:
the deck repeats `plugin load` after it, as doc/README.md says users must."""
import os
from icetest import check, finish, run, two_atoms, workdir

RELOAD = f"plugin load {os.environ['ICE_TEST_PLUGIN']}\n" if os.environ.get("ICE_TEST_PLUGIN") else ""

SETUP = two_atoms(mass=1.0)
deck = SETUP + """
bond_style ice/brittle
bond_coeff 1 1e9 0 inf
run 0
set atom 2 x 1.001
run 0
print "BEFORE pe = $(pe)"
clear
""" + RELOAD + SETUP + """
bond_style ice/viscoelastic
bond_coeff 1 1e9 1.9e7 3 inf
compute c all ice/cracks
thermo_style custom step pe c_c[3]
run 0
set atom 2 x 1.002
run 0
print "AFTER pe = $(pe) intact = $(c_c[3])"
"""
rc, out = run(deck, workdir("clear"), expect_ok=False)
before = [l for l in out.splitlines() if l.startswith("BEFORE")]
after = [l for l in out.splitlines() if l.startswith("AFTER")]
check(rc == 0 and before and after, f"the deck runs through clear (rc {rc})")
if before and after:
    pe1 = float(before[0].split("=")[1])
    pe2 = float(after[0].split("=")[1].split()[0])
    check(abs(pe1 - 500.0) < 1e-6, f"before clear: ice/brittle energy {pe1:.9g} J = k dr^2/2 = 500 J")
    check(abs(pe2 - 2000.0) < 1e-6, f"after clear: ice/viscoelastic energy {pe2:.9g} J = k dr^2/2 = 2000 J (first step, dt = 0)")
finish()
