/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "fix_ice_atom_values.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "ice_compat.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

FixIceAtomValues::FixIceAtomValues(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), width(0), rows(nullptr), nmax_rows(0), laststep(-1), pending_width(0)
{
  if (narg != 3 || strcmp(id, ID) != 0)
    error->all(FLERR, "Fix ice/atom/values is internal: the IceLattice styles make it as 'fix {} all "
                      "ice/atom/values'", ID);
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixIceAtomValues::~FixIceAtomValues()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(rows);
}

FixIceAtomValues *FixIceAtomValues::find(LAMMPS *lmp)
{
  const int ifix = lmp->modify->find_fix(ID);
  return (ifix >= 0) ? static_cast<FixIceAtomValues *>(lmp->modify->fix[ifix]) : nullptr;
}

int FixIceAtomValues::keep(LAMMPS *lmp, std::unique_ptr<IceLattice::AtomQuantity> q)
{
  const int ifix = lmp->modify->find_fix(ID);
  if (ifix >= 0 && strcmp(lmp->modify->fix[ifix]->style, "ice/atom/values") != 0)
    lmp->error->all(FLERR, "Fix ID {} is reserved for the IceLattice per-atom quantities", ID);
  FixIceAtomValues *fix = find(lmp);
  if (!fix) fix = static_cast<FixIceAtomValues *>(lmp->modify->add_fix(fmt::format("{} all ice/atom/values", ID)));
  for (std::size_t k = 0; k < fix->quantities.size(); k++)
    if (strcmp(fix->quantities[k]->name(), q->name()) == 0) return fix->offsets[k];
  const int offset = fix->width;
  const int ncol = q->columns(lmp->domain->dimension);
  fix->quantities.push_back(std::move(q));
  fix->offsets.push_back(offset);
  fix->relayout(offset + ncol);
  return offset;
}

// rows of 2 x newwidth, keeping what the old ones hold
void FixIceAtomValues::relayout(int newwidth)
{
  const int old = width;
  const int n = nmax_rows;
  std::vector<double> keep((std::size_t) n * 2 * old);
  for (int i = 0; i < n; i++) std::copy(rows[i], rows[i] + 2 * old, keep.begin() + (std::size_t) i * 2 * old);
  memory->destroy(rows);
  width = newwidth;
  comm_forward = comm_reverse = width;
  nmax_rows = 0;
  grow_arrays(std::max(n, atom->nmax));
  for (int i = 0; i < n; i++) {
    const double *o = keep.data() + (std::size_t) i * 2 * old;
    std::copy(o, o + old, rows[i]);
    std::copy(o + old, o + 2 * old, rows[i] + width);
  }
  // the rows of a restart file, once the quantities are those it was written with
  if (pending_width > 0 && pending_width == width) {
    const int nrows = (int) (pending.size() / (2 * width));
    for (int i = 0; i < nrows && i < atom->nlocal; i++)
      std::copy(pending.begin() + (std::size_t) i * 2 * width, pending.begin() + (std::size_t) (i + 1) * 2 * width, rows[i]);
    pending.clear();
    pending_width = 0;
  }
}

// rows of a restart file that no quantity asked for again are dropped at the first run
void FixIceAtomValues::init()
{
  if (pending_width > 0 && comm->me == 0)
    error->warning(FLERR, "Fix {}: the per-atom quantities of the restart file ({} columns) are not the ones "
                          "asked for now ({} columns): they start from 0", ID, pending_width, width);
  pending.clear();
  pending_width = 0;
}

void FixIceAtomValues::begin_loop()
{
  // a new step reads what the last one made; the setup of a run repeats the last
  // step from the same input (as IceBondBase::step_dt)
  const bool newstep = !update->setupflag && update->ntimestep != laststep;
  laststep = update->ntimestep;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  if (nall > nmax_rows) grow_arrays(atom->nmax);
  if (newstep)
    for (int i = 0; i < nlocal; i++) std::copy(rows[i], rows[i] + width, rows[i] + width);
  for (int i = 0; i < nall; i++) std::fill(rows[i], rows[i] + width, 0.0);
  IceLattice::forward_comm_fix(comm, this, width);
}

void FixIceAtomValues::end_loop()
{
  if (force->newton_bond) IceLattice::reverse_comm_fix(comm, this, width);
  const int nlocal = atom->nlocal;
  for (std::size_t k = 0; k < quantities.size(); k++)
    for (int i = 0; i < nlocal; i++) quantities[k]->finish(i, rows[i] + offsets[k]);
}

void FixIceAtomValues::grow_arrays(int nmax)
{
  if (nmax <= nmax_rows && rows) return;
  memory->grow(rows, std::max(nmax, 1), std::max(2 * width, 1), "ice/atom/values:rows");
  for (int i = nmax_rows; i < nmax; i++) std::fill(rows[i], rows[i] + 2 * width, 0.0);
  nmax_rows = std::max(nmax, nmax_rows);
}

void FixIceAtomValues::copy_arrays(int i, int j, int /*delflag*/)
{
  std::copy(rows[i], rows[i] + 2 * width, rows[j]);
}

int FixIceAtomValues::pack_exchange(int i, double *buf)
{
  std::copy(rows[i], rows[i] + 2 * width, buf);
  return 2 * width;
}

int FixIceAtomValues::unpack_exchange(int nlocal, double *buf)
{
  std::copy(buf, buf + 2 * width, rows[nlocal]);
  return 2 * width;
}

// ghosts get the input of the force laws
int FixIceAtomValues::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < width; c++) buf[m++] = rows[list[k]][width + c];
  return m;
}

void FixIceAtomValues::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < width; c++) rows[i][width + c] = buf[m++];
}

// owners get the ghosts' parts of this step
int FixIceAtomValues::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < width; c++) buf[m++] = rows[i][c];
  return m;
}

void FixIceAtomValues::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < width; c++) rows[list[k]][c] += buf[m++];
}

// record: [0] its length, [1] the width, then the row (2 x width)
int FixIceAtomValues::pack_restart(int i, double *buf)
{
  buf[0] = 2 + 2 * width;
  buf[1] = width;
  std::copy(rows[i], rows[i] + 2 * width, buf + 2);
  return 2 + 2 * width;
}

void FixIceAtomValues::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const double *rec = &extra[nlocal][m];
  const int w = static_cast<int>(rec[1]);
  if (w == width && width > 0) {
    std::copy(rec + 2, rec + 2 + 2 * w, rows[nlocal]);
    return;
  }
  // read before the quantities are asked for again: kept until they are
  pending_width = w;
  if (pending.size() < (std::size_t) (nlocal + 1) * 2 * w) pending.resize((std::size_t) (nlocal + 1) * 2 * w, 0.0);
  std::copy(rec + 2, rec + 2 + 2 * w, pending.begin() + (std::size_t) nlocal * 2 * w);
}

double FixIceAtomValues::memory_usage()
{
  return (double) nmax_rows * 2 * width * sizeof(double);
}
