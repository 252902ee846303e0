/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   lmp_ice_newlaw (test build only): lmp_ice with the throwaway law
   bond_style ice/testlaw registered beside the IceLattice styles, the one
   line a style adds to the style list (glue/icelattice_styles.h).
------------------------------------------------------------------------- */

#include "bond_ice_testlaw.h"
#include "force.h"
#include "icelattice.h"
#include "icelattice_styles.h"
#include "input.h"
#include "lammps.h"

#include <mpi.h>

using namespace LAMMPS_NS;

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  auto lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  icelattice_register(lmp);
  (*lmp->force->bond_map)["ice/testlaw"] = &icelattice_bond_creator<BondIceTestlaw>;
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
