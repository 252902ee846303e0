/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   lmp_ice: LAMMPS with every IceLattice style registered. Same command line
   as lmp (-in, -var, -log, -echo, ...).
------------------------------------------------------------------------- */

#include "icelattice.h"

int main(int argc, char **argv)
{
  return icelattice_main(argc, argv);
}
