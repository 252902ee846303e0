/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Per-bond state (rest length, broken flag, viscous strain, ...) kept with
   the atoms' bond slots. Follows the idea of LAMMPS's fix bond/history.
------------------------------------------------------------------------- */

#include "fix_ice_bond_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <tuple>

using namespace LAMMPS_NS;
using namespace FixConst;

FixIceBondState::FixIceBondState(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), check_blowup(0), cache_viscous(0), handover(0), handover_factor(HANDOVER_DEFAULT), contact_cutsq(nullptr),
    state(nullptr), nmax_state(0), maxlist(0), off1(nullptr), off2(nullptr), r0c(nullptr), statusc(nullptr), split(nullptr), hotc(nullptr), maxhot(0), hot_dirty(false)
{
  if (narg != 4) error->all(FLERR, "Illegal fix ice/bond/state command: expected 1 argument (nvalues)");
  nvalues = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nvalues < 2) error->all(FLERR, "Fix ice/bond/state: nvalues must be >= 2, got {}", nvalues);
  if (atom->molecular != 1)
    error->all(FLERR, "Fix ice/bond/state requires an atom style with bonds (e.g. atom_style bond)");

  stride = 1 + nvalues;
  nslot = MAX(1, atom->bond_per_atom);
  width = nslot * stride + NENERGY;
  restart_peratom = 1;
  create_attribute = 1;
  // per-atom output: energy dissipated by the atom's bonds (dashpots, breaking)
  peratom_flag = 1;
  size_peratom_cols = NENERGY;
  peratom_freq = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixIceBondState::~FixIceBondState()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
  memory->destroy(off1);
  memory->destroy(off2);
  memory->destroy(r0c);
  memory->destroy(statusc);
  memory->destroy(split);
  memory->destroy(hotc);
}

int FixIceBondState::setmask()
{
  return PRE_EXCHANGE | MIN_PRE_EXCHANGE | POST_NEIGHBOR | MIN_POST_NEIGHBOR;
}

// before atoms migrate: the blocks get the current values, and handed-over bonds go
void FixIceBondState::pre_exchange()
{
  sync();
  remove_handed_over();
}

void FixIceBondState::setup_pre_exchange()
{
  pre_exchange();
}

void FixIceBondState::min_pre_exchange()
{
  pre_exchange();
}

void FixIceBondState::post_run()
{
  sync();
}

/* ----------------------------------------------------------------------
   the contiguous per-bond values back to the atoms' blocks
------------------------------------------------------------------------- */

void FixIceBondState::sync()
{
  if (!hot_dirty) return;
  hot_dirty = false;
  if (!hotc) return;
  const int nbondlist = MIN(neighbor->nbondlist, maxhot);
  double *const sv = state[0];
  for (int n = 0; n < nbondlist; n++) {
    const double *h = hotc + NHOT * n;
    if (off1[n] >= 0)
      for (int k = 0; k < NHOT; k++) sv[off1[n] + DELTA_V + k] = h[k];
    if (off2[n] >= 0)
      for (int k = 0; k < NHOT; k++) sv[off2[n] + DELTA_V + k] = h[k];
  }
}

double FixIceBondState::crack_measure(double r0) const
{
  if (domain->dimension == 3) return r0 * r0 / (2.0 * sqrt(2.0));
  return r0 / sqrt(3.0);
}

/* ----------------------------------------------------------------------
   hand-over to contacts, at a reneighbouring (before atoms migrate): delete
   the bonds marked REMOVED from the bond lists of their local atoms, and,
   on every rank, each such pair from the 1-2 special lists of its local
   atoms, so that the neighbour list built next holds the pair for the pair
   style. 1-3 and 1-4 lists are left as they are: pair ice/contact requires
   special_bonds lj 0 1 1, which weighs them as ordinary pairs.
------------------------------------------------------------------------- */

void FixIceBondState::remove_handed_over()
{
  if (!handover) return;
  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  int *num_bond = atom->num_bond;
  tagint **bond_atom = atom->bond_atom;
  int **bond_type = atom->bond_type;

  // (lower tag, higher tag, r0) of each bond marked here; with newton_bond off both
  // ranks that hold a bond mark it, but rounding may make one do so a step earlier:
  // every rank deletes by the gathered list, whatever its own copy says
  std::vector<double> mine;
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < num_bond[i]; m++) {
      const tagint jtag = bond_atom[i][m];
      const double *v = find(i, jtag);
      if (!v || v[STATUS] != REMOVED) continue;
      mine.push_back((double) MIN(tag[i], jtag));
      mine.push_back((double) MAX(tag[i], jtag));
      mine.push_back(v[R0]);
    }

  int nmine = (int) mine.size();
  int nall = 0;
  MPI_Allreduce(&nmine, &nall, 1, MPI_INT, MPI_SUM, world);
  if (nall == 0) return;

  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(nall);
  MPI_Allgatherv(mine.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);

  // with newton_bond off both atoms held the bond: count each pair once
  std::vector<std::tuple<tagint, tagint, double>> pairs;
  for (int q = 0; q < nall; q += 3)
    pairs.emplace_back((tagint) all[q], (tagint) all[q + 1], all[q + 2]);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end(),
                          [](const auto &a, const auto &b) {
                            return std::get<0>(a) == std::get<0>(b) && std::get<1>(a) == std::get<1>(b);
                          }),
              pairs.end());

  // the bond i-jtag leaves the bond list of local atom i (if i holds it), with its
  // state block; the last bond takes its slot
  auto drop_bond = [&](int i, tagint jtag) {
    for (int m = 0; m < num_bond[i]; m++)
      if (bond_atom[i][m] == jtag) {
        double *v = find(i, jtag);
        if (v)
          for (int k = 0; k < stride; k++) v[k - 1] = 0.0;
        const int last = num_bond[i] - 1;
        bond_atom[i][m] = bond_atom[i][last];
        bond_type[i][m] = bond_type[i][last];
        num_bond[i]--;
        return;
      }
  };
  auto drop_special = [this](int i, tagint jtag) {
    tagint *sp = atom->special[i];
    int *ns = atom->nspecial[i];
    for (int k = 0; k < ns[0]; k++)
      if (sp[k] == jtag) {
        for (int q = k; q < ns[2] - 1; q++) sp[q] = sp[q + 1];
        ns[0]--;
        ns[1]--;
        ns[2]--;
        return;
      }
  };
  for (const auto &p : pairs) {
    const tagint a = std::get<0>(p), b = std::get<1>(p);
    const double half_crack = 0.5 * crack_measure(std::get<2>(p));
    for (const auto &end : {std::make_pair(a, b), std::make_pair(b, a)}) {
      const int i = atom->map(end.first);
      if (i < 0 || i >= nlocal) continue;
      drop_bond(i, end.second);
      drop_special(i, end.second);
      state[i][nslot * stride + N_REMOVED] += 1.0;
      state[i][nslot * stride + L_REMOVED] += half_crack;
    }
  }
  atom->nbonds -= (bigint) pairs.size();
}

void FixIceBondState::init()
{
  if (MAX(1, atom->bond_per_atom) != nslot)
    error->all(FLERR, "Fix ice/bond/state: bonds per atom changed after the fix was created");
}

void FixIceBondState::setup_post_neighbor()
{
  map_bondlist();
}

void FixIceBondState::post_neighbor()
{
  map_bondlist();
}

void FixIceBondState::min_setup(int /*vflag*/)
{
  map_bondlist();
}

void FixIceBondState::min_post_neighbor()
{
  map_bondlist();
}

/* ----------------------------------------------------------------------
   offset of the value block of bond slot m of local atom i, whose partner
   has tag jtag; moves or creates the block so that it sits in slot m
------------------------------------------------------------------------- */

int FixIceBondState::attach(int i, int m, tagint jtag)
{
  double *s = state[i];
  double *block = s + m * stride;
  const auto want = (double) jtag;
  if (block[0] != want) {
    // the bond's state may sit in another slot (bonds were removed or reordered)
    int found = -1;
    for (int mm = 0; mm < nslot; mm++)
      if (s[mm * stride] == want) {
        found = mm;
        break;
      }
    if (found >= 0) {
      double *other = s + found * stride;
      for (int k = 0; k < stride; k++) std::swap(block[k], other[k]);
    } else {
      // a new bond (its rest length is taken when a bond style first sees it); the
      // block that sat in slot m may belong to a bond now in a later slot: it moves to
      // a free block, and is overwritten only when there is none (then it is stale)
      if (block[0] != 0.0)
        for (int mm = 0; mm < nslot; mm++)
          if (mm != m && s[mm * stride] == 0.0) {
            double *other = s + mm * stride;
            for (int k = 0; k < stride; k++) std::swap(block[k], other[k]);
            break;
          }
      block[0] = want;
      for (int k = 1; k < stride; k++) block[k] = 0.0;
    }
  }
  return i * width + m * stride + 1;
}

/* ----------------------------------------------------------------------
   map each bond-list entry to the value block(s) of its local atoms
------------------------------------------------------------------------- */

void FixIceBondState::map_bondlist()
{
  // the previous map's values are current in the blocks already (pre_exchange);
  // after a build without one (setup_minimal) they are written back now
  sync();
  const int nbondlist = neighbor->nbondlist;
  int **bondlist = neighbor->bondlist;
  if (nbondlist > maxlist) {
    maxlist = nbondlist;
    memory->destroy(off1);
    memory->destroy(off2);
    memory->destroy(r0c);
    memory->destroy(statusc);
    memory->destroy(split);
    memory->create(split, maxlist, "ice/bond/state:split");
    memory->create(off1, maxlist, "ice/bond/state:off1");
    memory->create(off2, maxlist, "ice/bond/state:off2");
    memory->create(r0c, maxlist, "ice/bond/state:r0");
    memory->create(statusc, maxlist, "ice/bond/state:status");
  }

  tagint *tag = atom->tag;
  int *num_bond = atom->num_bond;
  tagint **bond_atom = atom->bond_atom;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  double **x = atom->x;

  // an intact bond whose partner is beyond the ghost cutoff would be dropped from
  // the bond list silently (the bond styles set lost/bond ignore for broken ones)
  int **bond_type = atom->bond_type;
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < num_bond[i]; m++) {
      if (bond_type[i][m] <= 0 || atom->map(bond_atom[i][m]) >= 0) continue;
      const double *v = find(i, bond_atom[i][m]);
      if (!v || v[STATUS] < BROKEN || handover)
        error->one(FLERR,
                   "Fix ice/bond/state: the atoms of {} bond {}-{} are farther apart than the "
                   "ghost-atom cutoff; increase it with comm_modify cutoff (with pair ice/contact "
                   "above handover x r0 + skin), or the time step is too large and the lattice blew up",
                   (v && v[STATUS] >= BROKEN) ? "broken" : "intact", tag[i], bond_atom[i][m]);
    }

  if (cache_viscous && nbondlist > maxhot) {
    maxhot = nbondlist;
    memory->destroy(hotc);
    memory->create(hotc, (bigint) NHOT * maxhot, "ice/bond/state:hot");
  }
  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0];
    const int i2 = bondlist[n][1];
    off1[n] = off2[n] = -1;
    split[n] = (!newton_bond && i2 >= nlocal) ? 1 : 0;
    for (int m = 0; m < num_bond[i1]; m++)
      if (bond_atom[i1][m] == tag[i2]) {
        off1[n] = attach(i1, m, tag[i2]);
        break;
      }
    if (!newton_bond && i2 < nlocal)
      for (int m = 0; m < num_bond[i2]; m++)
        if (bond_atom[i2][m] == tag[i1]) {
          off2[n] = attach(i2, m, tag[i1]);
          break;
        }
    if (off1[n] < 0) {
      // cannot happen with LAMMPS's bond lists; guard against silent corruption
      error->one(FLERR, "Fix ice/bond/state: bond {}-{} is not in the bond list of atom {}",
                 tag[i1], tag[i2], tag[i1]);
    }
    // a bond seen for the first time is at rest: its rest length is its length now
    if (state[0][off1[n] + STATUS] == UNSET) {
      const double delx = x[i1][0] - x[i2][0];
      const double dely = x[i1][1] - x[i2][1];
      const double delz = x[i1][2] - x[i2][2];
      r0c[n] = 0.0;    // set() updates the lists too
      set(n, R0, sqrt(delx * delx + dely * dely + delz * delz));
      set(n, STATUS, INTACT);
    }
    r0c[n] = state[0][off1[n] + R0];
    statusc[n] = (unsigned char) state[0][off1[n] + STATUS];
    if (cache_viscous)
      for (int k = 0; k < NHOT; k++) hotc[NHOT * n + k] = state[0][off1[n] + DELTA_V + k];

    // a run that goes unstable: stop with the likely cause, not with NaN or lost atoms
    if (check_blowup && statusc[n] == INTACT) {
      const double delx = x[i1][0] - x[i2][0];
      const double dely = x[i1][1] - x[i2][1];
      const double delz = x[i1][2] - x[i2][2];
      const double r = sqrt(delx * delx + dely * dely + delz * delz);
      const double elastic = fabs(r - r0c[n]);
      if (!(elastic <= BLOWUP * r0c[n] + BLOWUP_ABS))
        error->one(FLERR,
                   "Fix ice/bond/state: intact bond {}-{} is {} m long, stretched by "
                   "{:.3g} times its rest length, at step {}: the run has gone unstable. The likely cause is a time step "
                   "above the critical one (see the bond style's 'critical time step' line at "
                   "setup): reduce the timestep, or raise the node masses or lower the stiffness",
                   tag[i1], tag[i2], r, elastic / MAX(r0c[n], 1e-300), update->ntimestep);
    }
  }
}

double *FixIceBondState::find(int i, tagint jtag)
{
  sync();
  if (i < 0 || i >= atom->nlocal) return nullptr;
  for (int m = 0; m < nslot; m++)
    if (state[i][m * stride] == (double) jtag) return state[i] + m * stride + 1;
  return nullptr;
}

double FixIceBondState::memory_usage()
{
  return (double) atom->nmax * width * sizeof(double) + maxlist * (2.0 * sizeof(int) + sizeof(double) + 2.0) +
         (double) maxhot * NHOT * sizeof(double);
}

void FixIceBondState::grow_arrays(int nmax)
{
  memory->grow(state, nmax, width, "ice/bond/state:state");
  energy_rows.resize(nmax);
  for (int i = 0; i < nmax; i++) energy_rows[i] = state[i] + nslot * stride;
  array_atom = energy_rows.data();
  for (int i = nmax_state; i < nmax; i++) set_arrays(i);
  nmax_state = nmax;
}

void FixIceBondState::set_arrays(int i)
{
  for (int k = 0; k < width; k++) state[i][k] = 0.0;
}

void FixIceBondState::copy_arrays(int i, int j, int /*delflag*/)
{
  sync();
  memcpy(state[j], state[i], width * sizeof(double));
}

int FixIceBondState::pack_exchange(int i, double *buf)
{
  sync();
  for (int k = 0; k < width; k++) buf[k] = state[i][k];
  return width;
}

int FixIceBondState::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < width; k++) state[nlocal][k] = buf[k];
  return width;
}

int FixIceBondState::pack_restart(int i, double *buf)
{
  sync();
  // [0] length of this record, [1] stride, [2] slots, then the row
  buf[0] = width + 3;
  buf[1] = stride;
  buf[2] = nslot;
  for (int k = 0; k < width; k++) buf[k + 3] = state[i][k];
  return width + 3;
}

void FixIceBondState::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int oldstride = MAX(1, static_cast<int>(extra[nlocal][m + 1]));
  const int oldnslot = static_cast<int>(extra[nlocal][m + 2]);
  const double *buf = &extra[nlocal][m + 3];
  for (int k = 0; k < width; k++) state[nlocal][k] = 0.0;
  // slot by slot, so that a restart written with another nvalues still reads
  for (int s = 0; s < MIN(nslot, oldnslot); s++)
    for (int k = 0; k < MIN(stride, oldstride); k++)
      state[nlocal][s * stride + k] = buf[s * oldstride + k];
  const int oldnacc = static_cast<int>(extra[nlocal][m]) - 3 - oldnslot * oldstride;
  for (int k = 0; k < MIN(NENERGY, oldnacc); k++)
    state[nlocal][nslot * stride + k] = buf[oldnslot * oldstride + k];
}

int FixIceBondState::size_restart(int /*nlocal*/)
{
  return width + 3;
}

int FixIceBondState::maxsize_restart()
{
  return width + 3;
}
