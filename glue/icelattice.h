/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICELATTICE_H
#define ICELATTICE_H

namespace LAMMPS_NS {
class LAMMPS;
}

#define ICELATTICE_VERSION "0.1.0"

// Register every IceLattice style in a LAMMPS instance (its Force and Modify
// style maps). LAMMPS's `clear` rebuilds Force and Modify: call it again after.
void icelattice_register(LAMMPS_NS::LAMMPS *lmp);

// lmp_ice's main(): MPI, a LAMMPS instance with the styles (and those `also` adds, for
// a test build), its input, the end
int icelattice_main(int argc, char **argv, void (*also)(LAMMPS_NS::LAMMPS *) = nullptr);

// The same with C linkage, for ctypes (Python): `lmp` is a LAMMPS handle.
extern "C" void icelattice_register_handle(void *lmp);

#endif
