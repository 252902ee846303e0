/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Per-atom vector: the number of broken bonds each atom of the group takes
   part in (0 elsewhere); for dump image, to colour the nodes along cracks.
------------------------------------------------------------------------- */

#include "compute_ice_cracks_atom.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_ice_bond_state.h"
#include "force.h"
#include "ice_compat.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeIceCracksAtom::ComputeIceCracksAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), nbroken(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal compute ice/cracks/atom command: it takes no arguments");
  if (atom->molecular != 1)
    error->all(FLERR, "Compute ice/cracks/atom requires an atom style with bonds (e.g. atom_style bond)");
  peratom_flag = 1;
  size_peratom_cols = 0;
  comm_reverse = 1;
}

ComputeIceCracksAtom::~ComputeIceCracksAtom()
{
  memory->destroy(nbroken);
}

void ComputeIceCracksAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(nbroken);
    nmax = atom->nmax;
    memory->create(nbroken, nmax, "ice/cracks:nbroken");
    vector_atom = nbroken;
  }
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) nbroken[i] = 0.0;

  FixIceBondState *state = FixIceBondState::find(lmp);
  const int newton_bond = force->newton_bond;
  int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;
  if (state) {
    for (int i = 0; i < atom->nlocal; i++)
      for (int m = 0; m < num_bond[i]; m++) {
        if (bond_type[i][m] <= 0) continue;
        const double *s = state->find(i, bond_atom[i][m]);
        if (!s || s[FixIceBondState::STATUS] < FixIceBondState::BROKEN) continue;
        nbroken[i] += 1.0;
        // newton_bond on: the partner does not list the bond; count it there too
        if (newton_bond) {
          const int j = atom->map(bond_atom[i][m]);
          if (j >= 0) nbroken[j] += 1.0;
        }
      }
  }
  if (newton_bond) IceLattice::reverse_comm(comm, this);
  // and the bonds removed at the hand-over to contacts
  if (state)
    for (int i = 0; i < atom->nlocal; i++) nbroken[i] += state->accumulators(i)[FixIceBondState::N_REMOVED];
  for (int i = 0; i < atom->nlocal; i++)
    if (!(atom->mask[i] & groupbit)) nbroken[i] = 0.0;
}

int ComputeIceCracksAtom::pack_reverse_comm(int n, int first, double *buf)
{
  for (int i = 0; i < n; i++) buf[i] = nbroken[first + i];
  return n;
}

void ComputeIceCracksAtom::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int i = 0; i < n; i++) nbroken[list[i]] += buf[i];
}

double ComputeIceCracksAtom::memory_usage()
{
  return (double) nmax * sizeof(double);
}
