/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Deletes broken bonds handed over to pair ice/contact from the bond lists
   and the 1-2 special lists of their atoms. 1-3 and 1-4 lists stay: pair
   ice/contact requires special_bonds lj 0 1 1, which weighs them as
   ordinary pairs.
------------------------------------------------------------------------- */

#include "fix_ice_handover.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "ice_bond_lists.h"
#include "ice_compat.h"
#include "ice_crack.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixIceHandover::FixIceHandover(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), store(nullptr), factor(FACTOR_DEFAULT), contact_cutsq(nullptr),
    max_requests(1)
{
  if (narg != 3) error->all(FLERR, "Illegal fix ice/handover command: it takes no arguments");
  if (strcmp(id, ID) != 0)
    error->all(FLERR, "Fix ice/handover: its ID must be {} (the IceLattice bond styles create it), got '{}'",
               ID, id);
  if (atom->molecular != 1)
    error->all(FLERR, "Fix ice/handover requires an atom style with bonds (e.g. atom_style bond)");
  max_requests = MAX(1, atom->maxspecial);
  comm_reverse = 2 * max_requests;
}

int FixIceHandover::setmask()
{
  return PRE_EXCHANGE | MIN_PRE_EXCHANGE | POST_RUN;
}

void FixIceHandover::init()
{
  if (!store || !contact_cutsq)
    error->all(FLERR, "Fix ice/handover: not configured by an IceLattice bond style");
  if (MAX(1, atom->maxspecial) != max_requests)
    error->all(FLERR, "Fix ice/handover: the special lists grew after the fix was created");
}

// at a reneighbouring the ghost atoms are still those the bond loop saw; at the
// setup of a run they may not be: marks from a restart file wait for the first
// reneighbouring of the run, and the end of each run clears the marks of that run
void FixIceHandover::pre_exchange()
{
  remove_marked();
}

void FixIceHandover::min_pre_exchange()
{
  remove_marked();
}

void FixIceHandover::post_run()
{
  remove_marked();
}

void FixIceHandover::remove_marked()
{
  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  int *num_bond = atom->num_bond;
  tagint **bond_atom = atom->bond_atom;

  struct Marked {
    int i;
    tagint partner;
    double r0;
  };
  std::vector<Marked> marked;
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < num_bond[i]; m++) {
      const double *v = store->find(i, bond_atom[i][m]);
      if (v && v[FixIceBondState::STATUS] == FixIceBondState::REMOVED)
        marked.push_back({i, bond_atom[i][m], v[FixIceBondState::R0]});
    }

  // the atoms' ends of the marked bonds: here, or through the owner of a ghost partner
  requests.clear();
  ends.clear();
  for (const auto &b : marked) {
    ends.push_back({b.i, b.partner, b.r0});
    const int j = atom->map(b.partner);
    if (j >= 0 && j < nlocal)
      ends.push_back({j, tag[b.i], b.r0});
    else if (j >= nlocal)
      post_request(j, tag[b.i], b.r0);
    else
      error->one(FLERR, "Fix ice/handover: the partner {} of the handed-over bond {}-{} is not on this rank",
                 b.partner, tag[b.i], b.partner);
  }

  // [0] marked bonds, [1] requests for ghost atoms, summed over the ranks
  bigint counts[2] = {(bigint) marked.size(), (bigint) requests.size()}, all[2];
  MPI_Allreduce(counts, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all[0] == 0) return;
  if (all[1] > 0) {
    IceLattice::reverse_comm_fix(comm, this, comm_reverse);
    for (const auto &r : requests) {
      if (r.first >= nlocal) continue;
      const std::vector<double> &box = r.second;
      for (int k = 0; k < max_requests && box[2 * k] != 0.0; k++)
        ends.push_back({r.first, (tagint) box[2 * k], box[2 * k + 1]});
    }
  }
  requests.clear();

  // in the order of the bonds' (lower tag, higher tag) on every rank and for any
  // number of ranks: an atom's remaining bonds keep one order in its list
  std::sort(ends.begin(), ends.end(), [tag](const End &a, const End &b) {
    const tagint a1 = MIN(tag[a.i], a.partner), a2 = MAX(tag[a.i], a.partner);
    const tagint b1 = MIN(tag[b.i], b.partner), b2 = MAX(tag[b.i], b.partner);
    return (a1 != b1) ? a1 < b1 : (a2 != b2) ? a2 < b2 : tag[a.i] < tag[b.i];
  });
  bigint dropped_here = 0;
  for (const auto &e : ends) dropped_here += remove_end(e.i, e.partner, e.r0);
  ends.clear();

  bigint dropped = 0;
  MPI_Allreduce(&dropped_here, &dropped, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  // with newton_bond off each bond sits in the lists of both of its atoms
  atom->nbonds -= force->newton_bond ? dropped : dropped / 2;
}

// a request for the owner of ghost atom i: remove its bond with `partner`
void FixIceHandover::post_request(int i, tagint partner, double r0)
{
  std::vector<double> &box = requests[i];
  if (box.empty()) box.assign(2 * max_requests, 0.0);
  for (int k = 0; k < max_requests; k++)
    if (box[2 * k] == 0.0) {
      box[2 * k] = (double) partner;
      box[2 * k + 1] = r0;
      return;
    }
  error->one(FLERR, "Fix ice/handover: more hand-over requests for atom {} than it has 1-2 neighbours",
             atom->tag[i]);
}

int FixIceHandover::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    const auto it = requests.find(i);
    for (int k = 0; k < 2 * max_requests; k++) buf[m++] = (it == requests.end()) ? 0.0 : it->second[k];
  }
  return m;
}

// to the owner, or to a ghost atom that passes it on in a later swap
void FixIceHandover::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++, m += 2 * max_requests)
    for (int k = 0; k < max_requests && buf[m + 2 * k] != 0.0; k++)
      post_request(list[i], (tagint) buf[m + 2 * k], buf[m + 2 * k + 1]);
}

// local atom i lets go of its bond with `partner`: bond list, per-bond values, and
// 1-2 special list; the crack it leaves is counted once per atom
int FixIceHandover::remove_end(int i, tagint partner, double r0)
{
  const double *v = store->find(i, partner);
  const bool shear = v && store->broken_in_shear(v);
  const int dropped = IceLattice::remove_bond(atom, store, i, partner) ? 1 : 0;
  if (IceLattice::remove_special(atom, i, [partner](tagint t) { return t == partner; }) > 0) {
    double *acc = store->accumulators(i);
    acc[FixIceBondState::N_REMOVED] += 1.0;
    if (shear) acc[FixIceBondState::N_REMOVED_SHEAR] += 1.0;
    acc[FixIceBondState::L_REMOVED] += 0.5 * IceLattice::crack_measure(domain->dimension, r0);
  }
  return dropped;
}
