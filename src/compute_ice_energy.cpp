/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Global vector, energy (J) dissipated since the first run in which this
   compute (or another compute ice/energy) was defined, summed over the atoms
   of the group (each bond's share is kept with its atoms, so it migrates and
   goes into restart files):
     [1] by the dashpots (ice/brittle also counts here the spring energy a broken
         element loses while it opens with its force clipped to 0),
     [2] released by breaking (the element's elastic energy when it broke),
     [3] the sum of both.
   With group all, the energies of nodes that fix ice/clear removed stay in the sums.
   With it, work done on the ice = elastic (ebond) + kinetic (ke) + [3].
   The bond styles tally these only while a compute ice/energy exists: a
   scene without it pays nothing.
------------------------------------------------------------------------- */

#include "compute_ice_energy.h"

#include "atom.h"
#include "error.h"
#include "fix_ice_bond_state.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeIceEnergy::ComputeIceEnergy(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg)
{
  if (narg != 3) error->all(FLERR, "Illegal compute ice/energy command: it takes no arguments");
  if (atom->molecular != 1)
    error->all(FLERR, "Compute ice/energy requires an atom style with bonds (e.g. atom_style bond)");
  vector_flag = 1;
  size_vector = 3;
  extvector = 1;
  vector = new double[3];
}

ComputeIceEnergy::~ComputeIceEnergy()
{
  delete[] vector;
}

void ComputeIceEnergy::init()
{
  FixIceBondState::require(lmp, "Compute ice/energy")->request_energy_tally();
}

void ComputeIceEnergy::compute_vector()
{
  invoked_vector = update->ntimestep;
  double local[3] = {0.0, 0.0, 0.0};
  FixIceBondState *state = FixIceBondState::find(lmp);
  if (state) {
    int *mask = atom->mask;
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      local[0] += state->accumulators(i)[FixIceBondState::E_DAMP];
      local[1] += state->accumulators(i)[FixIceBondState::E_BREAK];
    }
    // and, for group all, of the nodes fix ice/clear took out of the model
    if (igroup == 0) {
      local[0] += state->departed()[FixIceBondState::E_DAMP];
      local[1] += state->departed()[FixIceBondState::E_BREAK];
    }
  }
  local[2] = local[0] + local[1];
  MPI_Allreduce(local, vector, 3, MPI_DOUBLE, MPI_SUM, world);
}
