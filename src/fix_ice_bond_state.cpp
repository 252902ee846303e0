/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Per-bond store (rest length, status, viscous elongation, ...) kept with the
   atoms' bond slots, after the idea of LAMMPS's fix bond/history.
------------------------------------------------------------------------- */

#include "fix_ice_bond_state.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "ice_restart.h"
#include "modify.h"
#include "memory.h"
#include "neighbor.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixIceBondState::FixIceBondState(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), blocks(nullptr), nmax_rows(0), maxlist(0), first_block(nullptr),
    second_block(nullptr), partner_is_ghost_copy(nullptr), r0_by_entry(nullptr),
    status_by_entry(nullptr), extra_by_entry(nullptr), ft_factor_by_entry(nullptr),
    k_factor_by_entry(nullptr), extra_dirty(false), made_before_restart_atoms(false),
    tally_requested(false)
{
  if (narg != 4)
    error->all(FLERR, "Illegal fix ice/bond/state command: expected 'fix {} all ice/bond/state nvalues'", ID);
  if (strcmp(id, ID) != 0)
    error->all(FLERR,
               "Fix ice/bond/state: its ID must be {} (the IceLattice bond styles create and use "
               "only that one), got '{}'",
               ID, id);
  nvalues = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nvalues < OWN)
    error->all(FLERR, "Fix ice/bond/state: nvalues must be >= {}, got {}", (int) OWN, nvalues);
  if (atom->molecular != 1)
    error->all(FLERR, "Fix ice/bond/state requires an atom style with bonds (e.g. atom_style bond)");

  nstyle = nvalues;
  factors = false;
  nextra = nstyle - OWN;
  stride = 1 + nvalues;
  nslot = MAX(1, atom->bond_per_atom);
  width = nslot * stride + NACCUM;
  restart_peratom = 1;
  restart_global = 1;
  create_attribute = 1;
  for (double &d : departed_sums) d = 0.0;
  // per-atom output: the accumulators
  peratom_flag = 1;
  size_peratom_cols = NACCUM;
  peratom_freq = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixIceBondState::~FixIceBondState()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(blocks);
  free_lists();
}

FixIceBondState *FixIceBondState::find(LAMMPS *lmp)
{
  const int ifix = lmp->modify->find_fix(ID);
  if (ifix < 0) return nullptr;
  auto *store = static_cast<FixIceBondState *>(lmp->modify->fix[ifix]);
  // the ID is reserved for the store (checked when it is made, and in its constructor)
  if (strcmp(store->style, "ice/bond/state") != 0) return nullptr;
  return (store->owner.bond && store->owner.bond == lmp->force->bond) ? store : nullptr;
}

FixIceBondState *FixIceBondState::require(LAMMPS *lmp, const char *who)
{
  FixIceBondState *store = find(lmp);
  if (!store) {
    // the IceLattice bond styles this LAMMPS knows
    std::string names;
    for (const auto &b : *lmp->force->bond_map)
      if (utils::strmatch(b.first, "^ice/")) names += (names.empty() ? "" : ", ") + b.first;
    lmp->error->all(FLERR, "{} requires an IceLattice bond style ({}), got bond_style {}", who, names,
                    lmp->force->bond_style ? lmp->force->bond_style : "none");
  }
  return store;
}

void FixIceBondState::free_lists()
{
  memory->destroy(first_block);
  memory->destroy(second_block);
  memory->destroy(r0_by_entry);
  memory->destroy(status_by_entry);
  memory->destroy(partner_is_ghost_copy);
  memory->destroy(extra_by_entry);
  memory->destroy(ft_factor_by_entry);
  memory->destroy(k_factor_by_entry);
}

int FixIceBondState::setmask()
{
  return PRE_EXCHANGE | MIN_PRE_EXCHANGE | POST_NEIGHBOR | MIN_POST_NEIGHBOR;
}

// the number of bond slots per atom is known once the box exists: a store created
// before (bond_style before read_data) takes it now, keeping what it holds
void FixIceBondState::init()
{
  const int want = MAX(1, atom->bond_per_atom);
  if (want != nslot) relayout(want, nvalues);
}

void FixIceBondState::relayout(int want, int want_values)
{
  sync();
  const int oldnslot = nslot, oldwidth = width, oldstride = stride;
  std::vector<double> old((size_t) nmax_rows * oldwidth);
  for (int i = 0; i < nmax_rows; i++) std::copy(blocks[i], blocks[i] + oldwidth, old.begin() + (size_t) i * oldwidth);
  for (int i = 0; i < atom->nlocal; i++)
    for (int s = want; s < oldnslot; s++)
      if (old[(size_t) i * oldwidth + s * oldstride] != 0.0)
        error->one(FLERR, "Fix ice/bond/state: bonds per atom fell below the bonds an atom holds");
  nslot = want;
  nvalues = want_values;
  stride = 1 + nvalues;
  width = nslot * stride + NACCUM;
  const int nrows = nmax_rows;
  memory->destroy(blocks);
  nmax_rows = 0;
  grow_arrays(MAX(nrows, atom->nmax));
  for (int i = 0; i < nrows; i++) {
    const double *o = old.data() + (size_t) i * oldwidth;
    for (int s = 0; s < MIN(nslot, oldnslot); s++)
      std::copy(o + s * oldstride, o + s * oldstride + MIN(stride, oldstride), blocks[i] + s * stride);
    std::copy(o + oldnslot * oldstride, o + oldwidth, blocks[i] + nslot * stride);
  }
  maxlist = 0;    // the lists are made again at the next neighbour-list build
}

void FixIceBondState::enable_factors()
{
  if (factors) return;
  factors = true;
  relayout(nslot, nstyle + 2);
}

// before atoms migrate: the blocks get the current values
void FixIceBondState::pre_exchange()
{
  sync();
}

void FixIceBondState::setup_pre_exchange()
{
  sync();
}

void FixIceBondState::min_pre_exchange()
{
  sync();
}

void FixIceBondState::post_run()
{
  sync();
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

void FixIceBondState::sync()
{
  if (!extra_dirty) return;
  extra_dirty = false;
  if (!extra_by_entry) return;
  const int nbondlist = MIN(neighbor->nbondlist, maxlist);
  double *const sv = blocks[0];
  for (int n = 0; n < nbondlist; n++) {
    const double *e = extra_by_entry + nextra * n;
    if (first_block[n] >= 0) std::copy(e, e + nextra, sv + first_block[n] + OWN);
    if (second_block[n] >= 0) std::copy(e, e + nextra, sv + second_block[n] + OWN);
  }
}

/* ----------------------------------------------------------------------
   offset of the value block of bond slot m of local atom i, whose partner
   has tag jtag; moves or creates the block so that it sits in slot m
------------------------------------------------------------------------- */

int FixIceBondState::attach(int i, int m, tagint jtag)
{
  double *row = blocks[i];
  double *block = row + m * stride;
  const auto want = (double) jtag;
  if (block[0] != want) {
    // the bond's values may sit in another slot (bonds were removed or reordered)
    int found = -1;
    for (int mm = 0; mm < nslot; mm++)
      if (row[mm * stride] == want) {
        found = mm;
        break;
      }
    if (found >= 0) {
      std::swap_ranges(block, block + stride, row + found * stride);
    } else {
      // a new bond: the block in slot m may belong to a bond now in a later slot; it
      // moves to a free block, and is overwritten only when there is none (then it is stale)
      if (block[0] != 0.0)
        for (int mm = 0; mm < nslot; mm++)
          if (mm != m && row[mm * stride] == 0.0) {
            std::swap_ranges(block, block + stride, row + mm * stride);
            break;
          }
      block[0] = want;
      std::fill(block + 1, block + stride, 0.0);
    }
  }
  return i * width + m * stride + 1;
}

/* ----------------------------------------------------------------------
   map each bond-list entry to the value block(s) of its local atoms, and
   copy the values into the lists in bond-list order
------------------------------------------------------------------------- */

void FixIceBondState::map_bondlist()
{
  // after a build without pre_exchange (setup_minimal) the lists go back now
  sync();
  const int nbondlist = neighbor->nbondlist;
  int **bondlist = neighbor->bondlist;
  if (nbondlist > maxlist) {
    maxlist = nbondlist;
    free_lists();
    memory->create(first_block, maxlist, "ice/bond/state:first_block");
    memory->create(second_block, maxlist, "ice/bond/state:second_block");
    memory->create(r0_by_entry, maxlist, "ice/bond/state:r0");
    memory->create(status_by_entry, maxlist, "ice/bond/state:status");
    memory->create(partner_is_ghost_copy, maxlist, "ice/bond/state:partner_is_ghost_copy");
    if (nextra > 0) memory->create(extra_by_entry, (bigint) nextra * maxlist, "ice/bond/state:extra");
    if (factors) {
      memory->create(ft_factor_by_entry, maxlist, "ice/bond/state:ft_factor");
      memory->create(k_factor_by_entry, maxlist, "ice/bond/state:k_factor");
    }
  }

  tagint *tag = atom->tag;
  int *num_bond = atom->num_bond;
  tagint **bond_atom = atom->bond_atom;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  double **x = atom->x;

  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0];
    const int i2 = bondlist[n][1];
    first_block[n] = second_block[n] = -1;
    partner_is_ghost_copy[n] = (!newton_bond && i2 >= nlocal) ? 1 : 0;
    for (int m = 0; m < num_bond[i1]; m++)
      if (bond_atom[i1][m] == tag[i2]) {
        first_block[n] = attach(i1, m, tag[i2]);
        break;
      }
    if (!newton_bond && i2 < nlocal)
      for (int m = 0; m < num_bond[i2]; m++)
        if (bond_atom[i2][m] == tag[i1]) {
          second_block[n] = attach(i2, m, tag[i1]);
          break;
        }
    if (first_block[n] < 0)    // cannot happen with LAMMPS's bond lists
      error->one(FLERR, "Fix ice/bond/state: bond {}-{} is not in the bond list of atom {}",
                 tag[i1], tag[i2], tag[i1]);
    const double *values = blocks[0] + first_block[n];
    // a bond seen for the first time is at rest: its rest length is its length now
    if (values[STATUS] == UNSET) {
      const double delx = x[i1][0] - x[i2][0];
      const double dely = x[i1][1] - x[i2][1];
      const double delz = x[i1][2] - x[i2][2];
      r0_by_entry[n] = 0.0;
      set(n, R0, sqrt(delx * delx + dely * dely + delz * delz));
      set(n, STATUS, INTACT);
    }
    r0_by_entry[n] = values[R0];
    status_by_entry[n] = (unsigned char) values[STATUS];
    if (nextra > 0) std::copy(values + OWN, values + nstyle, extra_by_entry + nextra * n);
    if (factors) {
      ft_factor_by_entry[n] = factor(values, FACTOR_FT);
      k_factor_by_entry[n] = factor(values, FACTOR_K);
    }
  }
}

double *FixIceBondState::find(int i, tagint jtag)
{
  sync();
  if (i < 0 || i >= atom->nlocal) return nullptr;
  for (int m = 0; m < nslot; m++)
    if (blocks[i][m * stride] == (double) jtag) return blocks[i] + m * stride + 1;
  return nullptr;
}

void FixIceBondState::erase(int i, tagint jtag)
{
  double *v = find(i, jtag);
  if (v) std::fill(v - 1, v - 1 + stride, 0.0);
}

double FixIceBondState::memory_usage()
{
  return (double) atom->nmax * width * sizeof(double) +
      maxlist * (2.0 * sizeof(int) + sizeof(double) + 2.0 + nextra * sizeof(double));
}

void FixIceBondState::grow_arrays(int nmax)
{
  memory->grow(blocks, nmax, width, "ice/bond/state:blocks");
  accum_rows.resize(nmax);
  for (int i = 0; i < nmax; i++) accum_rows[i] = blocks[i] + nslot * stride;
  array_atom = accum_rows.data();
  for (int i = nmax_rows; i < nmax; i++) set_arrays(i);
  nmax_rows = nmax;
}

void FixIceBondState::set_arrays(int i)
{
  std::fill(blocks[i], blocks[i] + width, 0.0);
}

void FixIceBondState::copy_arrays(int i, int j, int /*delflag*/)
{
  sync();
  memcpy(blocks[j], blocks[i], width * sizeof(double));
}

int FixIceBondState::pack_exchange(int i, double *buf)
{
  sync();
  std::copy(blocks[i], blocks[i] + width, buf);
  return width;
}

int FixIceBondState::unpack_exchange(int nlocal, double *buf)
{
  std::copy(buf, buf + width, blocks[nlocal]);
  return width;
}

// record: [0] its length, [1] stride, [2] slots, [3] values of the bond style per
// bond, [4] 1 with the two factors after them, then the row
static constexpr int RESTART_HEADER = 5;

int FixIceBondState::pack_restart(int i, double *buf)
{
  sync();
  buf[0] = width + RESTART_HEADER;
  buf[1] = stride;
  buf[2] = nslot;
  buf[3] = nstyle;
  buf[4] = factors ? 1.0 : 0.0;
  std::copy(blocks[i], blocks[i] + width, buf + RESTART_HEADER);
  return width + RESTART_HEADER;
}

void FixIceBondState::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const double *rec = &extra[nlocal][m];
  const int oldstride = static_cast<int>(rec[1]);
  const int oldnslot = static_cast<int>(rec[2]);
  const int oldnstyle = static_cast<int>(rec[3]);
  const bool oldfactors = rec[4] != 0.0;
  if (oldfactors && !factors) enable_factors();
  const double *buf = rec + RESTART_HEADER;
  std::fill(blocks[nlocal], blocks[nlocal] + width, 0.0);
  // slot by slot, so that a restart written with other values per bond still reads:
  // the partner tag and the style's values, then the factors
  for (int s = 0; s < MIN(nslot, oldnslot); s++) {
    double *to = blocks[nlocal] + s * stride;
    const double *from = buf + s * oldstride;
    for (int k = 0; k < 1 + MIN(nstyle, oldnstyle); k++) to[k] = from[k];
    if (oldfactors)
      for (int k = 0; k < 2; k++) to[1 + nstyle + k] = from[1 + oldnstyle + k];
  }
  const int oldnaccum = static_cast<int>(rec[0]) - RESTART_HEADER - oldnslot * oldstride;
  for (int k = 0; k < MIN(NACCUM, oldnaccum); k++) blocks[nlocal][nslot * stride + k] = buf[oldnslot * oldstride + k];
}

int FixIceBondState::size_restart(int /*nlocal*/)
{
  return width + RESTART_HEADER;
}

int FixIceBondState::maxsize_restart()
{
  return width + RESTART_HEADER;
}

/* the accumulators of the atoms that left the model (summed over the ranks) */

void FixIceBondState::write_restart(FILE *fp)
{
  IceLattice::write_rank_sums(fp, world, comm->me, departed_sums, NACCUM);
}

void FixIceBondState::restart(char *buf)
{
  IceLattice::read_rank_sums(buf, comm->me, departed_sums, NACCUM);
}
