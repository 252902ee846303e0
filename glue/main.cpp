/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   lmp_ice: LAMMPS with every IceLattice style registered. Same command line
   as lmp (-in, -var, -log, -echo, ...).
------------------------------------------------------------------------- */

#include "icelattice.h"

#include "input.h"
#include "lammps.h"

#include <mpi.h>

using namespace LAMMPS_NS;

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  auto lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  icelattice_register(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
