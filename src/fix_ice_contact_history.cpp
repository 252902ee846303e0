/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "fix_ice_contact_history.h"

#include "comm.h"
#include "ice_restart.h"
#include "pair.h"
#include "update.h"

using namespace LAMMPS_NS;

FixIceContactHistory::FixIceContactHistory(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg), has_restored(false)
{
  restored[0] = restored[1] = 0.0;
}

void FixIceContactHistory::write_restart(FILE *fp)
{
  if (update->whichflag != 0) pre_exchange();
  double mine[2] = {0.0, 0.0};
  if (pair && pair->pvector) mine[0] = pair->pvector[0], mine[1] = pair->pvector[1];
  IceLattice::write_rank_sums(fp, world, comm->me, mine, 2);
}

void FixIceContactHistory::restart(char *buf)
{
  auto list = (double *) buf;
  restored[0] = list[0];
  restored[1] = list[1];
  has_restored = true;
}
