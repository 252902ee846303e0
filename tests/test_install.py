"""cmake --install into a temporary prefix: lmp_ice, the plugin, the Python module, the
material sets under share/icelattice/potentials and the documentation under
share/doc/icelattice; the installed lmp_ice finds the installed material sets through
the variable ICELATTICE_POTENTIALS that it defines (a deck includes
${ICELATTICE_POTENTIALS}/sea_ice.brittle and runs: k = 1e9 N/m at l = h = 1 m, the
lattice breaks), and -var ICELATTICE_POTENTIALS overrides it."""
import os
import shutil
import subprocess
import tempfile
from icetest import LMP, ROOT, check, finish, thermo, values

build = os.path.dirname(os.path.abspath(LMP))
prefix = tempfile.mkdtemp(prefix="icelattice-install-")
p = subprocess.run(["cmake", "--install", build, "--prefix", prefix], stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, text=True)
check(p.returncode == 0, f"cmake --install {build} --prefix {prefix}: rc {p.returncode}")
if p.returncode != 0:
    print(p.stdout[-3000:])

sets = sorted(f for f in os.listdir(os.path.join(ROOT, "potentials")))
want = ["bin/lmp_ice", "lib/icelattice/icelatticeplugin.so", "lib/python3/dist-packages/icelattice.py",
        "lib/python3/dist-packages/icelatticeplugin.so", "share/doc/icelattice/README.md",
        "share/doc/icelattice/compute_ice_fragments.rst", "share/doc/icelattice/broken_bonds.md"]
want += [f"share/icelattice/potentials/{f}" for f in sets]
missing = [w for w in want if not os.path.isfile(os.path.join(prefix, w))]
check(not missing, f"installed: {len(want) - len(missing)} of {len(want)} files (the {len(sets)} material files "
                   f"included){'; missing ' + ', '.join(missing) if missing else ''}")

DECK = """
print "POT ${ICELATTICE_POTENTIALS}"
variable l equal 1.0
variable h equal 1.0
include ${ICELATTICE_POTENTIALS}/sea_ice.brittle
print "MAT k = $(v_ice_k:%.10g) mass = $(v_ice_mass:%.10g) Ft = $(v_ice_Ft:%.10g)"
units si
dimension 2
boundary s s p
atom_style bond
atom_modify map array
comm_modify vel yes
variable ay equal sqrt(3.0)
lattice custom 1.0 a1 1.0 0.0 0.0 a2 0.0 ${ay} 0.0 a3 0.0 0.0 1.0 basis 0.0 0.0 0.0 basis 0.5 0.5 0.0
region ice block -0.25 9.75 -0.25 3.75 -0.5 0.5 units lattice
create_box 1 ice bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 10
create_atoms 1 region ice
mass 1 ${ice_mass}
pair_style zero 1.2
pair_coeff * *
create_bonds many all all 1 0.9 1.1
pair_style none
comm_modify cutoff 3.0
bond_style ${ice_bond_style}
bond_coeff 1 ${ice_bond_coeff} ${ice_Ft}
region rtop block INF INF $(bound(all,ymax)-0.3) INF INF INF units box
group top region rtop
fix 1 all nve
fix 2 all enforce2d
velocity top set 0.0 1.0 0.0 units box
fix 3 top setforce 0.0 0.0 0.0
compute cr all ice/cracks
compute ff all ice/fragments
timestep 1.0e-4
thermo 1000
thermo_style custom step c_cr[1] c_ff[1]
run 3000
"""
wd = tempfile.mkdtemp(prefix="icelattice-install-run-")
deck = os.path.join(wd, "in.installed")
with open(deck, "w") as f:
    f.write(DECK)
lmp = os.path.join(prefix, "bin", "lmp_ice")
env = dict(os.environ)
env.pop("ICELATTICE_PLUGIN", None)
r = subprocess.run([lmp, "-in", deck, "-log", "none", "-echo", "none"], cwd=wd, stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, text=True, env=env)
pot = [l.split(None, 1)[1] for l in r.stdout.splitlines() if l.startswith("POT ")]
mat = values(r.stdout, "MAT")
rows = thermo(r.stdout)
installed_dir = os.path.join(prefix, "share", "icelattice", "potentials")
check(r.returncode == 0 and pot and os.path.realpath(pot[0]) == os.path.realpath(installed_dir),
      f"installed lmp_ice: ICELATTICE_POTENTIALS = {pot[0] if pot else '(none)'} (the installed sets), rc {r.returncode}")
check(abs(mat.get("k", 0) - 1e9) < 1e-3 and abs(mat.get("Ft", 0) - 4e5) < 1e-6,
      f"the deck includes the installed sea_ice.brittle: k = {mat.get('k', 0):.6g} N/m, Ft = {mat.get('Ft', 0):.6g} N, "
      f"node mass {mat.get('mass', 0):.6g} kg")
check(rows and rows[-1]["c_cr[1]"] > 0 and rows[-1]["c_ff[1]"] == 2,
      f"and runs: {rows[-1]['c_cr[1]']:.0f} broken bonds, {rows[-1]['c_ff[1]']:.0f} fragments" if rows else "and runs")
if r.returncode != 0:
    print(r.stdout[-3000:])
r2 = subprocess.run([lmp, "-in", deck, "-log", "none", "-echo", "none", "-var", "ICELATTICE_POTENTIALS",
                     os.path.join(ROOT, "potentials")], cwd=wd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                    text=True, env=env)
pot2 = [l.split(None, 1)[1] for l in r2.stdout.splitlines() if l.startswith("POT ")]
check(r2.returncode == 0 and pot2 and pot2[0] == os.path.join(ROOT, "potentials"),
      f"-var ICELATTICE_POTENTIALS overrides it: {pot2[0] if pot2 else '(none)'}")
shutil.rmtree(prefix, ignore_errors=True)
shutil.rmtree(wd, ignore_errors=True)
finish()
