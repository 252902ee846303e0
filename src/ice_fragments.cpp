/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Fragment IDs from the intact bonds (ice_fragments.h).
------------------------------------------------------------------------- */

#include "ice_fragments.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "fix_ice_bond_state.h"
#include "force.h"
#include "ice_compat.h"
#include "memory.h"
#include "neighbor.h"

#include <cmath>
#include <utility>

using namespace LAMMPS_NS;

namespace IceLattice {

FragmentLabels::FragmentLabels(LAMMPS *lmp, Compute *c) :
    Pointers(lmp), owner(c), mode(IDS), nmax(0), id(nullptr), deg(nullptr), parent(nullptr), weight(nullptr), best(nullptr),
    nrounds(0), changed(false)
{
}

FragmentLabels::~FragmentLabels()
{
  memory->destroy(id);
  memory->destroy(deg);
  memory->destroy(parent);
  memory->destroy(weight);
  memory->destroy(best);
}

void FragmentLabels::grow()
{
  if (atom->nmax <= nmax) return;
  memory->destroy(id);
  memory->destroy(deg);
  memory->destroy(parent);
  memory->destroy(weight);
  memory->destroy(best);
  nmax = atom->nmax;
  memory->create(id, nmax, "ice/fragments:id");
  memory->create(deg, nmax, "ice/fragments:degree");
  memory->create(parent, nmax, "ice/fragments:parent");
  memory->create(weight, nmax, "ice/fragments:weight");
  memory->create(best, nmax, "ice/fragments:best");
}

int FragmentLabels::root(int i)
{
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];    // path halving
    i = parent[i];
  }
  return i;
}

void FragmentLabels::unite(int i, int j)
{
  int ri = root(i), rj = root(j);
  if (ri == rj) return;
  if (weight[ri] > weight[rj]) std::swap(ri, rj);
  parent[ri] = rj;
  weight[rj] += weight[ri];
}

void FragmentLabels::label(int groupbit, bool dynamic)
{
  grow();
  if (dynamic) {
    mode = MASK;
    forward_comm(comm, owner);
  }
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  const int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;
  const bool newton_bond = force->newton_bond != 0;
  FixIceBondState *store = FixIceBondState::find(lmp);

  for (int i = 0; i < nall; i++) {
    parent[i] = i;
    weight[i] = 1;
    deg[i] = 0;
    id[i] = (mask[i] & groupbit) ? (double) tag[i] : 0.0;
  }
  if (store) {
    // the step's bond list and the store's status of each entry (the bond list is that
    // of the last neighbour-list build, and computes run after it): each bond of a local
    // atom once on this rank (newton_bond off: a bond with a ghost partner once on each
    // of the two ranks); the partner local or a ghost: an intact bond is never longer
    // than the ghost-atom cutoff, the bond styles check
    const int nbondlist = neighbor->nbondlist;
    int **bondlist = neighbor->bondlist;
    const unsigned char *status = store->status_list();
    for (int n = 0; n < nbondlist; n++) {
      const int i = bondlist[n][0], j = bondlist[n][1];
      if (bondlist[n][2] <= 0 || status[n] >= FixIceBondState::BROKEN) continue;
      if (!(mask[i] & groupbit) || !(mask[j] & groupbit)) continue;
      unite(i, j);
      deg[i]++;
      deg[j]++;    // newton_bond off and j a ghost: its owner counts it, the reverse sum skips it
    }
  } else {
    // another bond style: every bond of the local atoms' lists is intact
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      for (int m = 0; m < num_bond[i]; m++) {
        if (bond_type[i][m] <= 0) continue;
        const int j = atom->map(bond_atom[i][m]);
        if (j < 0 || !(mask[j] & groupbit)) continue;
        unite(i, j);
        // newton_bond off: each atom lists its own bonds; on: one of them lists it
        deg[i]++;
        if (newton_bond) deg[j]++;
      }
    }
  }
  if (newton_bond) {
    mode = DEGREE;
    reverse_comm(comm, owner);
  }

  for (int i = 0; i < nall; i++) parent[i] = root(i);    // flat: root(i) is parent[i] from here on
  nrounds = 0;
  while (true) {
    nrounds++;
    mode = IDS;
    forward_comm(comm, owner);    // the ghosts take their owners' IDs
    changed = false;
    for (int i = 0; i < nall; i++) best[i] = HUGE_VAL;
    for (int i = 0; i < nall; i++)
      if (mask[i] & groupbit) {
        const int r = parent[i];
        if (id[i] < best[r]) best[r] = id[i];
      }
    for (int i = 0; i < nall; i++)
      if (mask[i] & groupbit) {
        const double b = best[parent[i]];
        if (b < id[i]) {
          id[i] = b;
          if (i < nlocal) changed = true;
        }
      }
    // one rank without ghost atoms (no periodic images): every set has its ID now
    if (comm->nprocs == 1 && atom->nghost == 0) break;
    mode = IDS;
    reverse_comm(comm, owner);    // the owners take the smallest of their ghosts' IDs
    int mine = changed ? 1 : 0, any = 0;
    MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
    if (!any) break;
  }
}

int FragmentLabels::pack_forward_comm(int n, int *list, double *buf)
{
  if (mode == MASK) {
    for (int k = 0; k < n; k++) buf[k] = ubuf(atom->mask[list[k]]).d;
  } else {
    for (int k = 0; k < n; k++) buf[k] = id[list[k]];
  }
  return n;
}

void FragmentLabels::unpack_forward_comm(int n, int first, double *buf)
{
  if (mode == MASK) {
    for (int k = 0; k < n; k++) atom->mask[first + k] = (int) ubuf(buf[k]).i;
  } else {
    for (int k = 0; k < n; k++) id[first + k] = buf[k];
  }
}

int FragmentLabels::pack_reverse_comm(int n, int first, double *buf)
{
  if (mode == DEGREE) {
    for (int k = 0; k < n; k++) buf[k] = deg[first + k];
  } else {
    for (int k = 0; k < n; k++) buf[k] = id[first + k];
  }
  return n;
}

void FragmentLabels::unpack_reverse_comm(int n, int *list, double *buf)
{
  const int nlocal = atom->nlocal;
  if (mode == DEGREE) {
    for (int k = 0; k < n; k++) deg[list[k]] += (int) buf[k];
  } else {
    for (int k = 0; k < n; k++) {
      const int i = list[k];
      if (buf[k] < id[i]) {
        id[i] = buf[k];
        if (i < nlocal) changed = true;
      }
    }
  }
}

double FragmentLabels::memory_usage() const
{
  return (double) nmax * (2 * sizeof(double) + 3 * sizeof(int));
}

}    // namespace IceLattice
