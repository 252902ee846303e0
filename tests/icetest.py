"""Small helpers for the IceLattice tests: run lmp_ice on a deck, parse what it prints.

The tests are plain Python scripts (Debian's /usr/bin/python3) that exit non-zero
on failure; ctest runs them with ICE_LMP set to build/lmp_ice.
"""
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
LMP = os.environ.get("ICE_LMP", os.path.join(ROOT, "build", "lmp_ice"))
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]

failures = []


def check(cond, what):
    """Record one assertion; print it either way."""
    print(("ok     " if cond else "FAILED ") + what, flush=True)
    if not cond:
        failures.append(what)


def finish():
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all checks passed")
    sys.exit(0)


def workdir(name):
    # one folder per test process: concurrent runs (two builds, two LAMMPS versions) never share files
    d = os.path.join(tempfile.gettempdir(), "icelattice-tests", f"{name}-{os.getpid()}")
    os.makedirs(d, exist_ok=True)
    return d


def run(deck, cwd, variables=None, np=1, timeout=600, expect_ok=True, name="in.test"):
    """Run lmp_ice on deck text (or an existing file if deck is a path). Returns (rc, output)."""
    if os.path.isfile(deck):
        infile = os.path.abspath(deck)
    else:
        infile = os.path.join(cwd, name)
        with open(infile, "w") as f:
            f.write(deck)
    cmd = [LMP, "-in", infile, "-log", "none", "-echo", "none"]
    for k, v in (variables or {}).items():
        cmd += ["-var", str(k), str(v)]
    if np > 1:
        cmd = MPIRUN + ["-np", str(np)] + cmd
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       timeout=timeout, text=True)
    if expect_ok and p.returncode != 0:
        print(p.stdout[-4000:])
        raise SystemExit(f"lmp_ice failed (rc {p.returncode}): {' '.join(cmd)}")
    return p.returncode, p.stdout


def values(output, key):
    """All 'KEY name = value' pairs printed by the deck as 'KEY a = 1 b = 2'."""
    out = {}
    for line in output.splitlines():
        if line.startswith(key):
            for m in re.finditer(r"(\w+) = ([-+0-9.eEinfa]+)", line):
                try:
                    out[m.group(1)] = float(m.group(2))
                except ValueError:
                    pass
    return out


def thermo(output, first="Step"):
    """Rows of every thermo block (list of dicts, floats)."""
    rows, cols = [], None
    for line in output.splitlines():
        w = line.split()
        if w and w[0] == first:
            cols = w
            continue
        if cols and len(w) == len(cols):
            try:
                rows.append(dict(zip(cols, map(float, w))))
                continue
            except ValueError:
                pass
        if cols and (not w or not re.match(r"^[-+0-9.]", w[0])):
            cols = None
    return rows


def read_columns(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(x) for x in line.split()])
    return rows


# A small lattice shared by several tests: nx x ny nodes of spacing 1 m, bonded,
# optionally jittered; variables: nx ny jitter newton k b ft seed, style and coeffs
# (ice/brittle takes "k b ft"; other styles their coefficients from coeffs)
LATTICE = """
variable nx index 20
variable ny index 16
variable jitter index 0.15
variable newton index on
variable k index 1.0e9
variable b index 0.0
variable ft index inf
variable seed index 4871
variable style index ice/brittle
variable coeffs index none
units si
dimension 2
boundary s s p
atom_style bond
atom_modify map array
comm_modify vel yes
newton on ${newton}
variable ay equal sqrt(3.0)
lattice custom 1.0 a1 1.0 0.0 0.0 a2 0.0 ${ay} 0.0 a3 0.0 0.0 1.0 basis 0.0 0.0 0.0 basis 0.5 0.5 0.0
region ice block -0.25 $(v_nx-0.25) -0.25 $(v_ny/2-0.25) -0.5 0.5 units lattice
create_box 1 ice bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 10
create_atoms 1 region ice
mass 1 788.0
special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0
pair_style zero 1.2
pair_coeff * *
create_bonds many all all 1 0.9 1.1
pair_style none
comm_modify cutoff 3.0
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
displace_atoms all random ${jitter} ${jitter} 0.0 ${seed} units box
bond_style ${style}
if "${style} == ice/brittle" then "bond_coeff 1 ${k} ${b} ${ft}" else "bond_coeff 1 ${coeffs}"
"""

# A fracturing run on LATTICE: bottom row fixed, top row pulled up at vpull (m/s);
# prints the crack compute every `every` steps. Variables as LATTICE plus vpull, steps.
FRACTURE = LATTICE + """
variable vpull index 1.0
variable steps index 3000
variable every index 100
variable ytop equal $(bound(all,ymax))-0.3
region rtop block INF INF ${ytop} INF INF INF units box
region rbot block INF INF INF $(bound(all,ymin)+0.3) INF INF units box
group top region rtop
group bot region rbot
fix 1 all nve
fix 2 all enforce2d
fix ftop top setforce 0.0 0.0 0.0
fix fbot bot setforce 0.0 0.0 0.0
velocity top set 0.0 ${vpull} 0.0 units box
compute cr all ice/cracks
timestep 1.0e-4
thermo ${every}
thermo_style custom step atoms bonds c_cr[1] c_cr[2] c_cr[3] pe ke f_ftop[2]
thermo_modify norm no format float %.15g lost error
"""


def two_atoms(x2=1.0, mass=788.0, special=""):
    """A deck that makes two atoms (at x = 0 and x = x2) joined by one bond of type 1."""
    return f"""
units si
dimension 2
boundary s s p
atom_style bond
atom_modify map array
region box block -5 5 -5 5 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 1
create_atoms 1 single 0.0 0.0 0.0 units box
create_atoms 1 single {x2} 0.0 0.0 units box
mass 1 {mass}
create_bonds single/bond 1 1 2 {special}
"""


def resumed(restart, steps, setforce="0.0 0.0 0.0", thermo_style="step atoms bonds c_cr[1] c_cr[2] c_cr[3] pe ke", every=50):
    """The second half of a restarted run of a LATTICE deck with held top and bottom rows
    (FRACTURE's, or setforce NULL 0.0 0.0 for rows free in x): read_restart, the settings a
    restart file does not keep, the fixes, compute cr, thermo, run."""
    return f"""
read_restart {restart}
comm_modify vel yes cutoff 3.0
neighbor 0.3 bin
neigh_modify delay 0 every 1 check yes
fix 1 all nve
fix 2 all enforce2d
fix ftop top setforce {setforce}
fix fbot bot setforce {setforce}
compute cr all ice/cracks
thermo {every}
thermo_style custom {thermo_style}
thermo_modify norm no format float %.15g lost error
run {steps}
"""
