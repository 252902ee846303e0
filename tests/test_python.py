"""The Python registration: icelattice.register() makes the styles usable in a running
lammps.lammps() (Debian's python3-lammps); a bond's energy and force from it match
the force law, read back through LAMMPS's Python API."""
import os
import sys
from icetest import ROOT, check, finish, two_atoms, workdir

sys.path.insert(0, os.path.join(ROOT, "python"))
os.environ.setdefault("ICELATTICE_PLUGIN", os.path.join(os.path.dirname(os.environ.get(
    "ICE_LMP", os.path.join(ROOT, "build", "lmp_ice"))), "icelatticeplugin.so"))
from lammps import lammps  # noqa: E402
import icelattice  # noqa: E402

os.chdir(workdir("python"))
lmp = lammps(cmdargs=["-log", "none", "-screen", "none"])
icelattice.register(lmp)
k, r0, r = 1.0e9, 1.0, 1.0001
lmp.commands_string(two_atoms(x2=r0) + f"""
bond_style ice/brittle
bond_coeff 1 {k} 0.0 inf
compute cr all ice/cracks
thermo_style custom step pe c_cr[3]
run 0
set atom 2 x {r}
run 0
""")
pe = lmp.get_thermo("pe")
expect = 0.5 * k * (r - r0) ** 2
check(abs(pe - expect) <= 1e-6 * expect, f"bond energy from Python {pe:.9g} J = k dr^2/2 = {expect:.9g} J")
f = lmp.numpy.extract_atom("f")
check(abs(f[0][0] - k * (r - r0)) <= 1e-6 * k * (r - r0), f"force on atom 1 {f[0][0]:.9g} N = k dr = {k*(r-r0):.9g} N")
vec = lmp.numpy.extract_compute("cr", 0, 1)
check(vec is not None and list(vec[:3]) == [0.0, 0.0, 1.0], f"compute ice/cracks read from Python: {list(vec[:3])} (0 broken, 1 intact)")
lmp.close()

# the Python example: runs the uniaxial compression, reads it with numpy, plots it
import subprocess  # noqa: E402
ex = os.path.join(ROOT, "examples", "uniaxial", "uniaxial.py")
png = os.path.join(ROOT, "examples", "uniaxial", "uniaxial_python.png")
if os.path.exists(png):
    os.remove(png)
p = subprocess.run(["/usr/bin/python3", ex], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(p.stdout.strip())
line = [l for l in p.stdout.splitlines() if l.startswith("E = ")]
check(p.returncode == 0 and os.path.getsize(png) > 10000 if os.path.exists(png) else False,
      "examples/uniaxial/uniaxial.py runs and writes uniaxial_python.png")
if line:
    E = float(line[0].split()[2])
    check(abs(E / 1.1547e9 - 1) < 0.05, f"the Python example measures E = {E:.4e} Pa (within 5% of 2k/(sqrt(3) h))")
finish()
