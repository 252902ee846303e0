/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Global vector: [1] broken bonds, [2] crack length (2-D, m) or crack area
   (3-D, m^2), [3] intact bonds; over bonds with both atoms in the group.
   A broken bond of rest length r0 cuts one face of the lattice's dual
   (Voronoi) cells: length r0/sqrt(3) in the 2-D triangular lattice, area
   r0^2/(2 sqrt(2)) in the 3-D fcc lattice.

------------------------------------------------------------------------- */

#include "compute_ice_cracks.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_ice_bond_state.h"
#include "force.h"
#include "ice_crack.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

ComputeIceCracks::ComputeIceCracks(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg)
{
  if (narg != 3) error->all(FLERR, "Illegal compute ice/cracks command: it takes no arguments");
  if (atom->molecular != 1)
    error->all(FLERR, "Compute ice/cracks requires an atom style with bonds (e.g. atom_style bond)");
  vector_flag = 1;
  size_vector = 5;
  extvector = 0;
  vector = new double[5];
}

ComputeIceCracks::~ComputeIceCracks()
{
  delete[] vector;
}

void ComputeIceCracks::compute_vector()
{
  invoked_vector = update->ntimestep;

  // nullptr where another bond style replaced an IceLattice one: it knows no broken bonds
  FixIceBondState *state = FixIceBondState::find(lmp);

  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  tagint *tag = atom->tag;
  int *mask = atom->mask;
  int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;

  // [0] broken, [1] crack measure, [2] intact, [3] unused here, [4] broken in shear or crushing
  double local[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int m = 0; m < num_bond[i]; m++) {
      if (bond_type[i][m] <= 0) continue;
      const tagint jtag = bond_atom[i][m];
      // with newton_bond off both atoms list the bond: count it once, at the lower tag
      if (!newton_bond && tag[i] > jtag) continue;
      // a partner beyond the ghost cutoff (a broken bond whose atoms drifted
      // apart) is not here to ask: the bond counts with its local atom's group
      const int j = atom->map(jtag);
      if (j >= 0 && !(mask[j] & groupbit)) continue;
      const double *s = state ? state->find(i, jtag) : nullptr;
      if (s && s[FixIceBondState::STATUS] >= FixIceBondState::BROKEN) {
        local[0] += 1.0;
        local[1] += IceLattice::crack_measure(domain->dimension, s[FixIceBondState::R0]);
        if (state->broken_in_shear(s)) local[4] += 1.0;
      } else {
        local[2] += 1.0;
      }
    }
  }
  // bonds removed at the hand-over to contacts: half of each with each of its atoms
  if (state) {
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double *acc = state->accumulators(i);
      local[0] += 0.5 * acc[FixIceBondState::N_REMOVED];
      local[1] += acc[FixIceBondState::L_REMOVED];
      local[4] += 0.5 * acc[FixIceBondState::N_REMOVED_SHEAR];
    }
    // and, for group all, those of the nodes fix ice/clear took out of the model
    if (igroup == 0) {
      local[0] += 0.5 * state->departed()[FixIceBondState::N_REMOVED];
      local[1] += state->departed()[FixIceBondState::L_REMOVED];
      local[4] += 0.5 * state->departed()[FixIceBondState::N_REMOVED_SHEAR];
    }
  }
  MPI_Allreduce(local, vector, 5, MPI_DOUBLE, MPI_SUM, world);
  vector[3] = vector[0] - vector[4];    // broken in tension
}

