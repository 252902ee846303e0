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
#include "lammps.h"

int main(int argc, char **argv)
{
  return icelattice_main(argc, argv, [](LAMMPS_NS::LAMMPS *lmp) {
    (*lmp->force->bond_map)["ice/testlaw"] = &icelattice_bond_creator<LAMMPS_NS::BondIceTestlaw>;
  });
}
