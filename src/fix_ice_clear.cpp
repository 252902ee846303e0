/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   fix ID group ice/clear INDENTER_ID [every N]

   Crushed ice leaves the model at the structure. Every N steps (default 10),
   at the end of the step, a node of the group that has no intact bond left
   and overlaps the structure of fix INDENTER_ID (an ice/indenter) is marked;
   at the start of the next step (a reneighbouring this fix asks for) it is
   deleted. Its bonds (all broken) are deleted from its partners' bond and
   special lists; they keep counting in compute ice/cracks, and the node's
   dissipated energies keep counting in compute ice/energy. The energy the
   node carried at the end of the step it was marked in (kinetic, and the
   springs of its contacts with the structure and with other nodes) is
   recorded. Output, global vector (summed over the ranks, kept in restart
   files): [1] nodes removed, [2] their mass, [3] the energy they carried.
------------------------------------------------------------------------- */

#include "fix_ice_clear.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_ice_bond_state.h"
#include "fix_ice_handover.h"
#include "fix_ice_indenter.h"
#include "force.h"
#include "ice_args.h"
#include "ice_bond_lists.h"
#include "ice_compat.h"
#include "ice_crack.h"
#include "ice_restart.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <algorithm>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr const char *USAGE = "fix ID group ice/clear indenter_ID [every N]";

FixIceClear::FixIceClear(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), indenter_id(nullptr), indenter(nullptr), store(nullptr), flag(nullptr),
    nmax_flag(0), marked(false), pending_energy(0.0)
{
  if (narg < 4) error->all(FLERR, "Illegal fix ice/clear command: expected '{}'", USAGE);
  if (atom->molecular != 1)
    error->all(FLERR, "Fix ice/clear requires an atom style with bonds (e.g. atom_style bond)");
  if (atom->map_style == 0)
    error->all(FLERR, "Fix ice/clear requires an atom map (atom_modify map array or hash)");
  indenter_id = utils::strdup(arg[3]);
  const IceLattice::ArgParser args(lmp, "Fix ice/clear");
  nevery = 10;
  for (int iarg = 4; iarg < narg; iarg += 2) {
    const std::string key(arg[iarg]);
    if (key != "every")
      error->all(FLERR, "Fix ice/clear: unknown keyword '{}' (expected '{}')", key, USAGE);
    if (iarg + 1 >= narg) error->all(FLERR, "Fix ice/clear: keyword every needs a value");
    const double n = args.number("every", arg[iarg + 1], args.POSITIVE);
    if (n != (int) n || n > 1.0e9)
      error->all(FLERR, "Fix ice/clear: every must be a whole number of steps >= 1, got {}", arg[iarg + 1]);
    nevery = (int) n;
  }
  removed[0] = removed[1] = removed[2] = 0.0;
  force_reneighbor = 1;
  next_reneighbor = -1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  restart_global = 1;
  comm_forward = 1;
  comm_reverse = 1;
}

FixIceClear::~FixIceClear()
{
  delete[] indenter_id;
  memory->destroy(flag);
}

int FixIceClear::setmask()
{
  return END_OF_STEP | PRE_EXCHANGE | POST_RUN;
}

void FixIceClear::init()
{
  const int ifix = modify->find_fix(indenter_id);
  if (ifix < 0) error->all(FLERR, "Fix ice/clear: fix {} (the structure) does not exist", indenter_id);
  indenter = dynamic_cast<FixIceIndenter *>(modify->fix[ifix]);
  if (!indenter)
    error->all(FLERR, "Fix ice/clear: fix {} is a {}, not an ice/indenter", indenter_id,
               modify->fix[ifix]->style);
  store = FixIceBondState::require(lmp, "Fix ice/clear");
  // the contact history moves its pairs at the reneighbouring from the neighbour list
  // of the last step: it must do so before nodes are deleted
  const int me = modify->find_fix(id);
  for (int k = me + 1; k < modify->nfix; k++)
    if (strstr(modify->fix[k]->style, "NEIGH_HISTORY") || strcmp(modify->fix[k]->id, "ICE_CONTACT_HISTORY") == 0)
      error->all(FLERR, "Fix ice/clear: define it after pair_style ice/contact (fix {} must come first)",
                 modify->fix[k]->id);
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix ice/clear does not support run_style respa");
  marked = false;
  next_reneighbor = -1;
}

/* intact bonds per atom (local and ghost), summed onto the owners */

void FixIceClear::count_intact_bonds()
{
  const int nall = atom->nlocal + atom->nghost;
  if (atom->nmax > nmax_flag) {
    nmax_flag = atom->nmax;
    memory->destroy(flag);
    memory->create(flag, nmax_flag, "ice/clear:flag");
  }
  for (int i = 0; i < nall; i++) flag[i] = 0.0;
  int **bondlist = neighbor->bondlist;
  const unsigned char *status = store->status_list();
  for (int n = 0; n < neighbor->nbondlist; n++) {
    if (bondlist[n][2] <= 0 || status[n] != FixIceBondState::INTACT) continue;
    flag[bondlist[n][0]] += 1.0;
    flag[bondlist[n][1]] += 1.0;
  }
  IceLattice::reverse_comm_fix(comm, this, 1);
}

/* the springs of the contacts of marked nodes with other nodes (each pair once) */

double FixIceClear::pair_energy_of_marked()
{
  Pair *pair = force->pair;
  if (!pair || !pair->list) return 0.0;
  IceLattice::forward_comm_fix(comm, this, 1);
  NeighList *list = pair->list;
  double **x = atom->x;
  int *type = atom->type;
  double e = 0.0, fforce = 0.0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      int j = jlist[jj];
      const double factor_lj = force->special_lj[(j >> SBBITS) & 3];
      j &= NEIGHMASK;
      if (flag[i] == 0.0 && flag[j] == 0.0) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      if (rsq >= pair->cutsq[type[i]][type[j]]) continue;
      e += pair->single(i, j, type[i], type[j], rsq, 1.0, factor_lj, fforce);
    }
  }
  return e;
}

void FixIceClear::end_of_step()
{
  if (update->ntimestep % nevery) return;
  count_intact_bonds();
  double **v = atom->v;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  int *type = atom->type;
  int nmarked = 0;
  double e = 0.0;
  for (int i = 0; i < nlocal; i++) {
    double espring = 0.0;
    const bool leaves = (mask[i] & groupbit) && flag[i] == 0.0 && indenter->touches(i, espring);
    flag[i] = leaves ? 1.0 : 0.0;
    if (!leaves) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    e += espring + 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    nmarked++;
  }
  int any = 0;
  MPI_Allreduce(&nmarked, &any, 1, MPI_INT, MPI_SUM, world);
  if (any == 0) return;
  e += pair_energy_of_marked();
  pending_energy = e;
  marked = true;
  next_reneighbor = update->ntimestep + 1;
}

void FixIceClear::pre_exchange()
{
  if (!marked || update->ntimestep != next_reneighbor) return;
  marked = false;
  // bonds handed over to contacts go first (they look up their partners as ghosts)
  const int ih = modify->find_fix(FixIceHandover::ID);
  if (ih >= 0) static_cast<FixIceHandover *>(modify->fix[ih])->remove_marked();
  store->sync();

  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  // the tags of the nodes that leave, on every rank (a broken bond's partner may be
  // anywhere)
  std::vector<tagint> mine;
  for (int i = 0; i < nlocal; i++)
    if (flag[i] == 1.0) mine.push_back(tag[i]);
  int nmine = (int) mine.size();
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<tagint> leaving(displs.back() + counts.back());
  MPI_Allgatherv(mine.data(), nmine, MPI_LMP_TAGINT, leaving.data(), counts.data(), displs.data(),
                 MPI_LMP_TAGINT, world);
  std::sort(leaving.begin(), leaving.end());
  auto leaves = [&leaving](tagint t) { return std::binary_search(leaving.begin(), leaving.end(), t); };

  // every bond end that goes counts as a broken bond removed: the whole bond where it
  // is listed once (newton_bond on), half of it where both atoms list it
  const double share = force->newton_bond ? 1.0 : 0.5;
  const int dim = domain->dimension;
  int *num_bond = atom->num_bond;
  tagint **bond_atom = atom->bond_atom;
  for (int i = 0; i < nlocal; i++) {
    const bool gone = flag[i] == 1.0;
    double *acc = store->accumulators(i);
    for (int m = 0; m < num_bond[i]; m++) {
      if (!gone && !leaves(bond_atom[i][m])) continue;
      const double *val = store->find(i, bond_atom[i][m]);
      const double r0 = val ? val[FixIceBondState::R0] : 0.0;
      acc[FixIceBondState::N_REMOVED] += 2.0 * share;
      if (val && store->broken_in_shear(val)) acc[FixIceBondState::N_REMOVED_SHEAR] += 2.0 * share;
      acc[FixIceBondState::L_REMOVED] += share * IceLattice::crack_measure(dim, r0);
      if (gone) continue;    // the node's own lists go with it
      IceLattice::remove_bond(atom, store, i, bond_atom[i][m]);
      m--;
    }
    if (gone) {
      store->depart(i);
      continue;
    }
    // the special lists: the partners that leave are no longer 1-2, 1-3 or 1-4 neighbours
    IceLattice::remove_special(atom, i, leaves);
  }

  // the nodes leave (from the end, so that the atom copied into a slot is one kept)
  AtomVec *avec = atom->avec;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  int n = nlocal;
  for (int i = nlocal - 1; i >= 0; i--) {
    if (flag[i] != 1.0) continue;
    removed[0] += 1.0;
    removed[1] += rmass ? rmass[i] : mass[atom->type[i]];
    avec->copy(n - 1, i, 1);
    n--;
  }
  atom->nlocal = n;
  removed[2] += pending_energy;
  pending_energy = 0.0;

  bigint here[2] = {(bigint) n, 0}, all[2];
  for (int i = 0; i < n; i++) here[1] += num_bond[i];
  MPI_Allreduce(here, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  atom->natoms = all[0];
  atom->nbonds = force->newton_bond ? all[1] : all[1] / 2;
  // the ghosts of the atoms that left must not be found through the map
  atom->nghost = 0;
  atom->map_init();
  atom->map_set();
}

void FixIceClear::post_run()
{
  // marks do not carry over into the next run (its setup may reorder the atoms)
  marked = false;
  pending_energy = 0.0;
  next_reneighbor = -1;
}

double FixIceClear::compute_vector(int n)
{
  double all[3];
  MPI_Allreduce(removed, all, 3, MPI_DOUBLE, MPI_SUM, world);
  return all[n];
}

void FixIceClear::write_restart(FILE *fp)
{
  IceLattice::write_rank_sums(fp, world, comm->me, removed, 3);
}

void FixIceClear::restart(char *buf)
{
  IceLattice::read_rank_sums(buf, comm->me, removed, 3);
}

int FixIceClear::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  for (int k = 0; k < n; k++) buf[k] = flag[list[k]];
  return n;
}

void FixIceClear::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) flag[first + k] = buf[k];
}

int FixIceClear::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = flag[first + k];
  return n;
}

void FixIceClear::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) flag[list[k]] += buf[k];
}

double FixIceClear::memory_usage()
{
  return (double) nmax_flag * sizeof(double);
}
