/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "compute_ice_stress_atom.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_ice_atom_values.h"
#include "fix_ice_bond_state.h"
#include "ice_args.h"
#include "ice_node_stress.h"
#include "memory.h"
#include "update.h"

#include <cstring>
#include <memory>

using namespace LAMMPS_NS;

static constexpr const char *USAGE = "compute ID group ice/stress/atom [thickness H]";

ComputeIceStressAtom::ComputeIceStressAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), thickness(1.0), offset(0), ncomp(0), nmax(0), stress(nullptr)
{
  if (atom->molecular != 1)
    error->all(FLERR, "Compute ice/stress/atom requires an atom style with bonds (e.g. atom_style bond)");
  const IceLattice::ArgParser args(lmp, "Compute ice/stress/atom");
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "thickness") != 0 || iarg + 1 >= narg)
      error->all(FLERR, "Illegal compute ice/stress/atom command: unknown keyword or missing value at '{}' ('{}')",
                 arg[iarg], USAGE);
    thickness = args.number("thickness", arg[iarg + 1], IceLattice::ArgParser::POSITIVE);
  }
  if (domain->dimension == 3 && thickness != 1.0)
    error->all(FLERR, "Compute ice/stress/atom: thickness is for 2-D sheets (in 3-D the node's volume is used)");
  ncomp = (domain->dimension == 3) ? 6 : 3;
  offset = FixIceAtomValues::keep(lmp, std::make_unique<IceLattice::NodeStress>(domain->dimension));
  peratom_flag = 1;
  size_peratom_cols = ncomp;
}

ComputeIceStressAtom::~ComputeIceStressAtom()
{
  memory->destroy(stress);
}

void ComputeIceStressAtom::init()
{
  FixIceBondState::require(lmp, "Compute ice/stress/atom");
  if (!FixIceAtomValues::find(lmp))
    error->all(FLERR, "Compute ice/stress/atom: fix {} (the per-atom quantities) was deleted", FixIceAtomValues::ID);
}

void ComputeIceStressAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(stress);
    nmax = atom->nmax;
    memory->create(stress, nmax, ncomp, "ice/stress/atom:stress");
    array_atom = stress;
  }
  const FixIceAtomValues *values = FixIceAtomValues::find(lmp);
  const double inv = 1.0 / thickness;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    const double *s = values->step(i, offset);
    for (int k = 0; k < ncomp; k++) stress[i][k] = (mask[i] & groupbit) ? s[k] * inv : 0.0;
  }
}

double ComputeIceStressAtom::memory_usage()
{
  return (double) nmax * ncomp * sizeof(double);
}
