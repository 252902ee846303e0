#!/usr/bin/python3
"""The uniaxial compression run from Python (Debian's python3-lammps): registers the
IceLattice styles, runs in.uniaxial, reads the results with numpy, plots them.

    /usr/bin/python3 uniaxial.py            # writes uniaxial_python.dat and uniaxial_python.png
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "python"))
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from lammps import lammps  # noqa: E402

import icelattice  # noqa: E402

os.chdir(HERE)
lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-var", "out", "uniaxial_python.dat"])
icelattice.register(lmp)
lmp.file("in.uniaxial")
E = lmp.extract_variable("Emeas")
nu = lmp.extract_variable("numeas")
lmp.close()
print(f"E = {E:.4e} Pa, nu = {nu:.4f}")

d = np.loadtxt("uniaxial_python.dat", comments="#")
t, stress, eax, elat = d[:, 1], d[:, 2], d[:, 3], d[:, 4]
fig, ax = plt.subplots(1, 2, figsize=(10, 4))
ax[0].plot(-eax, stress / 1e6)
ax[0].set_xlabel("axial strain (compression)")
ax[0].set_ylabel("stress (MPa)")
ax[0].set_title(f"E = {E/1e9:.3f} GPa")
ax[1].plot(-eax, elat)
ax[1].set_xlabel("axial strain (compression)")
ax[1].set_ylabel("lateral strain")
ax[1].set_title(f"nu = {nu:.3f}")
fig.tight_layout()
fig.savefig("uniaxial_python.png", dpi=100)
print("wrote uniaxial_python.dat and uniaxial_python.png")
