/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   A bond's partner that is missing: an atom that left the box, or the
   ghost cutoff (ice_lost_atoms.h)
------------------------------------------------------------------------- */

#include "ice_lost_atoms.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "output.h"
#include "thermo.h"
#include "update.h"

#include <vector>

using namespace LAMMPS_NS;

namespace IceLattice {

void MissingPartner::report(LAMMPS *lmp, const char *style)
{
  MPI_Comm world = lmp->world;
  int mine = atom ? lmp->comm->me : -1;
  int first = -1;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MAX, world);
  if (first < 0) return;

  // the bond noted by one rank, and whether its partner is owned by any rank
  tagint pair[2] = {atom, partner};
  int is_broken = broken ? 1 : 0;
  MPI_Bcast(pair, 2, MPI_LMP_TAGINT, first, world);
  MPI_Bcast(&is_broken, 1, MPI_INT, first, world);
  const int j = lmp->atom->map(pair[1]);
  int here = (j >= 0 && j < lmp->atom->nlocal) ? 1 : 0, exists = 0;
  MPI_Allreduce(&here, &exists, 1, MPI_INT, MPI_MAX, world);
  bigint nlocal = lmp->atom->nlocal, nall = 0;
  MPI_Allreduce(&nlocal, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  atom = partner = 0;
  broken = false;

  if (!exists) {
    const int lost = lmp->output->thermo ? lmp->output->thermo->lostflag : Thermo::ERROR;
    const std::string what = fmt::format(
        "Bond style {}: atom {} of {} bond {}-{} is no longer in the box at step {}: it left through a "
        "non-periodic (f) boundary ({} of {} atoms are left; LAMMPS reports lost atoms only at the next "
        "thermo output). Use boundary s or m, a wall (fix wall/reflect) or a larger box, or "
        "thermo_modify lost ignore to let atoms go",
        style, pair[1], is_broken ? "broken" : "intact", pair[0], pair[1], lmp->update->ntimestep, nall,
        lmp->atom->natoms);
    if (lost == Thermo::ERROR) lmp->error->all(FLERR, what);
    if (lost == Thermo::WARN && !warned && lmp->comm->me == 0) lmp->error->warning(FLERR, what);
    warned = true;
    return;
  }
  lmp->error->all(FLERR,
                  "Bond style {}: the atoms of {} bond {}-{} are farther apart than the ghost-atom cutoff at "
                  "step {}; increase it with comm_modify cutoff (with pair ice/contact above handover x r0 + "
                  "skin), or the time step is too large and the lattice blew up",
                  style, is_broken ? "broken" : "intact", pair[0], pair[1], lmp->update->ntimestep);
}

}    // namespace IceLattice
