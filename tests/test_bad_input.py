"""Bad input stops with a LAMMPS ERROR that names the command and the argument, a
non-zero exit status, and no crash (no signal, no MPI abort from a segfault)."""
from icetest import check, finish, run, workdir

BASE = """
units si
dimension 2
boundary f f p
atom_style {style}
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box {bondtypes}
create_atoms 1 single 0.0 0.0 0.0 units box
create_atoms 1 single 1.0 0.0 0.0 units box
mass 1 1.0
"""
BOND = BASE.format(style="bond", bondtypes="bond/types 1 extra/bond/per/atom 1") + "create_bonds single/bond 1 1 2\n"
cases = [
    ("too few arguments", BOND + "bond_style ice/brittle\nbond_coeff 1 1e9 0\n", ["bond_coeff", "ice/brittle", "k b Ft"]),
    ("too many arguments", BOND + "bond_style ice/brittle\nbond_coeff 1 1e9 0 1e5 7\n", ["bond_coeff", "ice/brittle"]),
    ("negative k", BOND + "bond_style ice/brittle\nbond_coeff 1 -1e9 0 1e5\n", ["Bond_coeff ice/brittle", "k must be >= 0"]),
    ("negative b", BOND + "bond_style ice/brittle\nbond_coeff 1 1e9 -3 1e5\n", ["Bond_coeff ice/brittle", "b must be >= 0"]),
    ("negative Ft", BOND + "bond_style ice/brittle\nbond_coeff 1 1e9 0 -1e5\n", ["Bond_coeff ice/brittle", "Ft must be >= 0"]),
    ("k not a number", BOND + "bond_style ice/brittle\nbond_coeff 1 stiff 0 1e5\n", ["Bond_coeff ice/brittle", "k must be a number", "stiff"]),
    ("Ft not a number", BOND + "bond_style ice/brittle\nbond_coeff 1 1e9 0 strong\n", ["Bond_coeff ice/brittle", "Ft must be a number", "strong"]),
    ("k = nan", BOND + "bond_style ice/brittle\nbond_coeff 1 nan 0 1e5\n", ["Bond_coeff ice/brittle", "k must be a number"]),
    ("k = inf", BOND + "bond_style ice/brittle\nbond_coeff 1 inf 0 1e5\n", ["Bond_coeff ice/brittle", "k must be a number"]),
    ("bond type that does not exist", BOND + "bond_style ice/brittle\nbond_coeff 3 1e9 0 1e5\n", ["Bond_coeff ice/brittle", "bond type 3 does not exist"]),
    ("bond type 0", BOND + "bond_style ice/brittle\nbond_coeff 0 1e9 0 1e5\n", ["Bond_coeff ice/brittle", "bond type 0 does not exist"]),
    ("dashpot without ghost velocities", BOND + "bond_style ice/brittle\nbond_coeff 1 1e9 1e3 1e5\nrun 1\n", ["ice/brittle", "comm_modify vel yes"]),
    ("no coefficients", BOND + "bond_style ice/brittle\nrun 1\n", ["Bond coeffs"]),
    ("atom style without bonds", BASE.format(style="atomic", bondtypes="") + "bond_style ice/brittle\n", ["Bond_style", "no bonds"]),
    ("compute ice/cracks with an argument", BOND + "bond_style ice/brittle\nbond_coeff 1 1e9 0 1e5\ncompute c all ice/cracks 5\n", ["compute ice/cracks", "no arguments"]),
    ("compute ice/cracks without bonds", BASE.format(style="atomic", bondtypes="") + "compute c all ice/cracks\n", ["ice/cracks", "bonds"]),
]
VE = BOND + "bond_style ice/viscoelastic\n"
cases += [
    ("viscoelastic: too few arguments", VE + "bond_coeff 1 1e9 1.9e7 3\n", ["bond_coeff", "ice/viscoelastic", "k B n Ft"]),
    ("viscoelastic: n = 0", VE + "bond_coeff 1 1e9 1.9e7 0 inf\n", ["Bond_coeff ice/viscoelastic", "n must be > 0"]),
    ("viscoelastic: n < 0", VE + "bond_coeff 1 1e9 1.9e7 -3 inf\n", ["Bond_coeff ice/viscoelastic", "n must be > 0"]),
    ("viscoelastic: B = 0", VE + "bond_coeff 1 1e9 0 3 inf\n", ["Bond_coeff ice/viscoelastic", "B must be > 0"]),
    ("viscoelastic: B < 0", VE + "bond_coeff 1 1e9 -1.9e7 3 inf\n", ["Bond_coeff ice/viscoelastic", "B must be > 0"]),
    ("viscoelastic: k = 0", VE + "bond_coeff 1 0 1.9e7 3 inf\n", ["Bond_coeff ice/viscoelastic", "k must be > 0"]),
    ("viscoelastic: negative Ft", VE + "bond_coeff 1 1e9 1.9e7 3 -5\n", ["Bond_coeff ice/viscoelastic", "Ft must be >= 0"]),
    ("viscoelastic: type that does not exist", VE + "bond_coeff 2 1e9 1.9e7 3 inf\n", ["Bond_coeff ice/viscoelastic", "bond type 2 does not exist"]),
]
IND = BOND + "bond_style ice/brittle\nbond_coeff 1 1e9 0 1e5\n"
cases += [
    ("indenter: zero-length segment", IND + "fix w all ice/indenter segment 1 1 1 1 kn 1e9 radius 0.5\n", ["ice/indenter", "zero length"]),
    ("indenter: negative stiffness", IND + "fix w all ice/indenter segment 0 0 1 0 kn -1e9 radius 0.5\n", ["ice/indenter", "kn (normal spring, N/m) must be > 0"]),
    ("indenter: zero stiffness", IND + "fix w all ice/indenter segment 0 0 1 0 kn 0 radius 0.5\n", ["ice/indenter", "kn (normal spring, N/m) must be > 0, got 0"]),
    ("indenter: no radius", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9\n", ["ice/indenter", "radius"]),
    ("indenter: kn not a number", IND + "fix w all ice/indenter segment 0 0 1 0 kn stiff radius 0.5\n", ["ice/indenter", "kn (normal spring, N/m) must be a number", "stiff"]),
    ("indenter: missing kn", IND + "fix w all ice/indenter segment 0 0 1 0 radius 0.5\n", ["ice/indenter", "needs its normal spring 'kn K'", "segment x1 y1 x2 y2", "kn K"]),
    ("indenter: negative damp", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9 damp -1 radius 0.5\n", ["ice/indenter", "damp (normal dashpot, N s/m) must be >= 0, got -1"]),
    ("indenter: negative mu", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9 mu -0.1 radius 0.5\n", ["ice/indenter", "mu (friction coefficient) must be >= 0, got -0.1"]),
    ("indenter: negative kt", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9 mu 0.3 kt -1 radius 0.5\n", ["ice/indenter", "kt (tangential spring, N/m) must be >= 0, got -1"]),
    ("indenter: zero radius", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9 radius 0\n", ["ice/indenter", "radius must be > 0, got 0"]),
    ("indenter: kt without a value", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9 radius 0.5 kt\n", ["ice/indenter", "keyword kt needs 1 value(s)"]),
    ("indenter: move with too few values", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9 radius 0.5 move 0 1\n", ["ice/indenter", "keyword move needs 3 value(s)"]),
    ("indenter: too few numbers for the shape", IND + "fix w all ice/indenter segment 0 0 1\n", ["ice/indenter", "expected", "segment x1 y1 x2 y2"]),
    ("indenter: unknown keyword", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9 radius 0.5 sticky 1\n", ["ice/indenter", "unknown keyword 'sticky'"]),
    ("drive: atoms also integrated by fix nve", IND + "fix n all nve\nfix d all ice/drive 0.0 -0.1 NULL\nrun 1\n", ["ice/drive", "also integrated by fix n"]),
    ("drive: all components free", IND + "fix d all ice/drive NULL NULL NULL\n", ["ice/drive", "NULL"]),
    ("drive: velocity not a number", IND + "fix d all ice/drive fast 0 NULL\n", ["ice/drive", "must be a number or NULL"]),
    ("drive: negative ramp", IND + "fix d all ice/drive 0 0.1 NULL ramp -1\n", ["ice/drive", "ramp time must be a number >= 0"]),
    ("bond style as a hybrid sub-style",
     BASE.format(style="bond", bondtypes="bond/types 2 extra/bond/per/atom 1") + "create_bonds single/bond 1 1 2\n"
     + "bond_style hybrid ice/brittle harmonic\nbond_coeff 1 ice/brittle 1e9 0 1e5\nbond_coeff 2 harmonic 1.0 1.0\nrun 0\n",
     ["ice/brittle", "cannot be a sub-style of bond_style hybrid"]),
    ("handover below 1", BOND + "bond_style ice/brittle handover 0.5\n", ["ice/brittle", "handover", ">= 1"]),
    ("unknown bond_style keyword", BOND + "bond_style ice/brittle heal yes\n", ["ice/brittle", "unknown keyword 'heal'"]),
    ("broken type below 2", BOND + "bond_style ice/brittle broken type 1\n", ["ice/brittle", "broken type N needs a whole number N >= 2", "'1'"]),
    ("broken type not a number", BOND + "bond_style ice/brittle broken type two\n", ["ice/brittle", "broken type N needs a whole number", "'two'"]),
    ("broken without type", BOND + "bond_style ice/brittle broken 2\n", ["ice/brittle", "broken type N"]),
    ("broken type: the box has too few bond types", BOND + "bond_style ice/brittle broken type 2\nbond_coeff 1 1e9 0 1e5\nrun 0\n",
     ["ice/brittle broken type 2", "needs exactly 2 bond types, it has 1"]),
    ("broken type: bond_coeff for the broken type", BASE.format(style="bond", bondtypes="bond/types 2 extra/bond/per/atom 1")
     + "create_bonds single/bond 1 1 2\nbond_style ice/brittle broken type 2\nbond_coeff 2 1e9 0 1e5\n",
     ["Bond_coeff ice/brittle", "bond type 2 is the broken type of type 1", "bond_coeff 1"]),
    ("break: neither total nor spring", BOND + "bond_style ice/brittle break force\n", ["ice/brittle", "break must be total or spring", "force"]),
    ("break is a keyword of ice/brittle only", BOND + "bond_style ice/viscoelastic break spring\n", ["ice/viscoelastic", "unknown keyword 'break'"]),
    ("ice/brittle, then ice/viscoelastic in one input", BOND + "bond_style ice/brittle\nbond_coeff 1 1e9 0 1e5\nrun 0\n"
     + "bond_style ice/viscoelastic\nbond_coeff 1 1e9 1e7 3 1e5\nrun 0\n",
     ["ice/viscoelastic needs 6 values per bond", "created with 2", "not supported"]),
    ("tol is a keyword of ice/viscoelastic only", BOND + "bond_style ice/brittle tol 1e-9\n", ["ice/brittle", "unknown keyword 'tol'", "allowed: break total|spring, handover F"]),
    ("viscoelastic tol out of range", BOND + "bond_style ice/viscoelastic tol 0.1\n", ["ice/viscoelastic", "tol must be between 1e-15 and 1e-3", "0.1"]),
    ("viscoelastic tol without a value", BOND + "bond_style ice/viscoelastic handover 2 tol\n", ["ice/viscoelastic", "keyword tol needs a value", "tol T, handover F"]),
    ("clear: no structure", IND + "fix c all ice/clear\n", ["ice/clear", "indenter_ID"]),
    ("clear: structure that does not exist", IND + "fix c all ice/clear wall\nrun 0\n", ["ice/clear", "fix wall", "does not exist"]),
    ("clear: structure not an indenter", IND + "fix wall all nve\nfix c all ice/clear wall\nrun 0\n", ["ice/clear", "fix wall is a nve", "not an ice/indenter"]),
    ("clear: every 0", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9 radius 0.5\nfix c all ice/clear w every 0\n", ["ice/clear", "every must be > 0"]),
    ("clear: every 2.5", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9 radius 0.5\nfix c all ice/clear w every 2.5\n", ["ice/clear", "whole number", "2.5"]),
    ("clear: unknown keyword", IND + "fix w all ice/indenter segment 0 0 1 0 kn 1e9 radius 0.5\nfix c all ice/clear w bonds 1\n", ["ice/clear", "unknown keyword 'bonds'"]),
    ("clear: bond style not IceLattice", BOND + "bond_style harmonic\nbond_coeff 1 1 1\nfix w all ice/indenter segment 0 0 1 0 kn 1e9 radius 0.5\nfix c all ice/clear w\nrun 0\n", ["ice/clear", "requires an IceLattice bond style"]),
    ("water: no draft", IND + "fix h all ice/water rho_w 1025 width 1\n", ["ice/water", "rho_w, draft and width are required"]),
    ("water: negative cd", IND + "fix h all ice/water rho_w 1025 draft 0.9 width 1 cd -1\n", ["ice/water", "cd must be >= 0"]),
    ("water: unknown keyword", IND + "fix h all ice/water rho_w 1025 draft 0.9 width 1 cm 1\n", ["ice/water", "unknown keyword 'cm'"]),
    ("field: Weibull modulus 0", IND + "fix f all ice/field property ft dist weibull 0 corr 0 seed 1\n", ["ice/field", "Weibull modulus M must be > 0"]),
    ("field: negative Weibull modulus", IND + "fix f all ice/field property ft dist weibull -2 corr 0 seed 1\n", ["ice/field", "Weibull modulus M must be > 0"]),
    ("field: lognormal CoV 0", IND + "fix f all ice/field property ft dist lognormal 0 corr 0 seed 1\n", ["ice/field", "lognormal COV must be > 0"]),
    ("field: negative normal CoV", IND + "fix f all ice/field property ft dist normal -0.1 corr 0 seed 1\n", ["ice/field", "normal COV must be >= 0"]),
    ("field: negative correlation length", IND + "fix f all ice/field property ft dist lognormal 0.3 corr -1 seed 1\n", ["ice/field", "corr (correlation length) must be >= 0"]),
    ("field: unknown property", IND + "fix f all ice/field property b dist lognormal 0.3 corr 0 seed 1\n", ["ice/field", "property must be ft or k", "'b'"]),
    ("field: unknown distribution", IND + "fix f all ice/field property ft dist gamma 0.3 corr 0 seed 1\n", ["ice/field", "dist must be weibull, lognormal or normal", "'gamma'"]),
    ("field: unknown kernel", IND + "fix f all ice/field property ft dist lognormal 0.3 corr 2 seed 1 kernel cosine\n", ["ice/field", "kernel must be gaussian or exponential"]),
    ("field: seed 0", IND + "fix f all ice/field property ft dist lognormal 0.3 corr 0 seed 0\n", ["ice/field", "seed must be > 0"]),
    ("field: seed 1.5", IND + "fix f all ice/field property ft dist lognormal 0.3 corr 0 seed 1.5\n", ["ice/field", "seed must be a whole number"]),
    ("field: no seed", IND + "fix f all ice/field property ft dist lognormal 0.3 corr 0\n", ["ice/field", "property, dist, corr and seed are required"]),
    ("field: grid coarser than corr/4", IND + "fix f all ice/field property ft dist lognormal 0.3 corr 2 seed 1 grid 1\n", ["ice/field", "coarser than corr/4"]),
    ("field: grid finer than memory allows", IND + "fix f all ice/field property ft dist lognormal 0.3 corr 1000 seed 1 grid 1e-3\nrun 0\n", ["ice/field", "more than half of this machine"]),
    ("field: group without bonds", IND + "group one id 1\nfix f one ice/field property ft dist lognormal 0.3 corr 0 seed 1\nrun 0\n", ["ice/field", "group one has no bonds"]),
    ("field: after the first run", IND + "run 0\nfix f all ice/field property ft dist lognormal 0.3 corr 0 seed 1\n", ["ice/field", "before the first run"]),
    ("field: atom style without bonds", BASE.format(style="atomic", bondtypes="") + "fix f all ice/field property ft dist lognormal 0.3 corr 0 seed 1\n", ["ice/field", "atom style with bonds"]),
    ("field: k with ice/viscoelastic", BOND + "bond_style ice/viscoelastic\nbond_coeff 1 1e9 1e7 3 1e5\nfix f all ice/field property k dist lognormal 0.3 corr 0 seed 1\nrun 0\n", ["ice/field", "bond style ice/viscoelastic takes no per-bond factor of k"]),
    ("field: two fixes for ft", IND + "fix f all ice/field property ft dist lognormal 0.3 corr 0 seed 1\nfix g all ice/field property ft dist lognormal 0.3 corr 0 seed 2\nrun 0\n", ["ice/field", "both set property ft"]),
    ("bond/local: unknown value", IND + "compute b all ice/bond/local batom1 energy\n", ["ice/bond/local", "unknown value 'energy'"]),
    ("bond/local: no values", IND + "compute b all ice/bond/local\n", ["ice/bond/local", "expected values"]),
    ("water: value missing", IND + "fix h all ice/water rho_w 1025 draft\n", ["ice/water", "keyword draft needs a value"]),
]
warnings = [
    ("indenter: group with no atoms", IND + "group none empty\nfix w none ice/indenter segment 0 0 1 0 kn 1e9 radius 0.5\nrun 0\n", ["WARNING", "ice/indenter", "has no atoms"]),
    ("time step above the critical bound", BOND + "bond_style ice/brittle\nbond_coeff 1 1e9 0 1e5\ntimestep 1e-4\nrun 0\n",
     ["WARNING", "ice/brittle", "exceeds the critical time step"]),
    ("drive: group with no atoms", IND + "group none empty\nfix d none ice/drive 0 0.1 NULL\nrun 0\n", ["WARNING", "ice/drive", "has no atoms"]),
]
wd = workdir("bad_input")
for label, deck, words in warnings:
    rc, out = run(deck, wd, expect_ok=False, timeout=60)
    w = [l for l in out.splitlines() if l.startswith("WARNING") and ("no atoms" in l or "critical" in l)]
    msg = w[0] if w else "(no WARNING)"
    check(rc == 0 and w and all(x.lower() in msg.lower() for x in words), f"{label}: rc {rc}, {msg}")
for label, deck, words in cases:
    rc, out = run(deck, wd, expect_ok=False, timeout=60)
    err = [l for l in out.splitlines() if l.startswith("ERROR")]
    msg = err[0] if err else "(no ERROR line)"
    crashed = rc < 0 or "Segmentation" in out or "signal" in out.lower()
    named = all(w.lower() in msg.lower() for w in words)
    check(rc != 0 and not crashed and err and named, f"{label}: rc {rc}, {msg}")
finish()
