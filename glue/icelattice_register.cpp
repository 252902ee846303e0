/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Registration of the styles, for lmp_ice and for Python.
------------------------------------------------------------------------- */

#include "icelattice.h"
#include "icelattice_styles.h"

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <mpi.h>

using namespace LAMMPS_NS;

void icelattice_register(LAMMPS *lmp)
{
#define ICE_BOND(name, Class, info) (*lmp->force->bond_map)[name] = &icelattice_bond_creator<Class>;
#define ICE_PAIR(name, Class, info) (*lmp->force->pair_map)[name] = &icelattice_pair_creator<Class>;
#define ICE_FIX(name, Class, info) (*lmp->modify->fix_map)[name] = &icelattice_fix_creator<Class>;
#define ICE_COMPUTE(name, Class, info) \
  (*lmp->modify->compute_map)[name] = &icelattice_compute_creator<Class>;
  ICELATTICE_STYLES
#undef ICE_BOND
#undef ICE_PAIR
#undef ICE_FIX
#undef ICE_COMPUTE
}

extern "C" void icelattice_register_handle(void *lmp)
{
  icelattice_register(static_cast<LAMMPS *>(lmp));
}

int icelattice_main(int argc, char **argv, void (*also)(LAMMPS *))
{
  MPI_Init(&argc, &argv);
  auto lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  icelattice_register(lmp);
  if (also) also(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
