/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   A rigid straight segment (2-D, in the xy plane) that pushes the nodes of
   the group away: a node is a disk of radius R; where it overlaps the
   segment by delta = R - d (d: distance from the node to the segment), the
   contact law of ice_contact.h acts along the normal n from the segment to
   the node (spring kn, dashpot C, Coulomb friction mu through a tangential
   spring kt; its history is kept per atom). `move vx vy vz` gives the
   segment a constant velocity. Output: the force of the ice ON the
   structure [1-3], the number of nodes in contact [4], the energy dissipated
   by the contact's dashpot and friction since the fix was defined [5];
   fix_modify energy yes adds the contact springs' energy to pe.
------------------------------------------------------------------------- */

#include "fix_ice_indenter.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "ice_args.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

FixIceIndenter::FixIceIndenter(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), radius(-1.0), shiftstep(0), esum(0.0), ediss(0.0), force_flag(0), history(nullptr),
    nmax_history(0)
{
  const IceLattice::ArgParser args(lmp, "Fix ice/indenter");
  const char *usage = "fix ID group ice/indenter segment x1 y1 x2 y2 kn K [damp C] [mu MU] "
                      "[kt KT] [radius R] [move vx vy vz] [limit_damping]";
  if (narg < 10 || strcmp(arg[3], "segment") != 0 || strcmp(arg[8], "kn") != 0)
    error->all(FLERR, "Illegal fix ice/indenter command: expected '{}'", usage);
  a0[0] = args.number("x1", arg[4]);
  a0[1] = args.number("y1", arg[5]);
  b0[0] = args.number("x2", arg[6]);
  b0[1] = args.number("y2", arg[7]);
  law.kn = args.number("kn", arg[9], args.POSITIVE);
  double kt = -1.0;
  {
    const double ex = b0[0] - a0[0], ey = b0[1] - a0[1];
    if (!std::isfinite(ex * ex + ey * ey))
      error->all(FLERR, "Fix ice/indenter: the segment ({},{})-({},{}) is too long: its squared length "
                        "overflows a double (give a length below about 1e150)",
                 arg[4], arg[5], arg[6], arg[7]);
  }
  if (std::hypot(b0[0] - a0[0], b0[1] - a0[1]) <= 0.0)
    error->all(FLERR, "Fix ice/indenter: the segment ({},{})-({},{}) has zero length", arg[4],
               arg[5], arg[6], arg[7]);
  vmove[0] = vmove[1] = vmove[2] = 0.0;
  int iarg = 10;
  while (iarg < narg) {
    const std::string key(arg[iarg]);
    const int need = (key == "move") ? 3 : (key == "limit_damping") ? 0 : 1;
    if (iarg + need >= narg)
      error->all(FLERR, "Fix ice/indenter: keyword {} needs {} value(s)", key, need);
    if (key == "limit_damping") {
      law.limit_damping = true;
    } else if (key == "damp") {
      law.damp = args.number("damp", arg[iarg + 1], args.NONNEG);
    } else if (key == "mu") {
      law.mu = args.number("mu", arg[iarg + 1], args.NONNEG);
    } else if (key == "kt") {
      kt = args.number("kt", arg[iarg + 1], args.POSITIVE);
    } else if (key == "radius") {
      radius = args.number("radius", arg[iarg + 1], args.POSITIVE);
    } else if (key == "move") {
      for (int d = 0; d < 3; d++) vmove[d] = args.number("move velocity", arg[iarg + 1 + d]);
    } else {
      error->all(FLERR, "Fix ice/indenter: unknown keyword '{}' (expected '{}')", key, usage);
    }
    iarg += 1 + need;
  }
  if (radius < 0.0)
    error->all(FLERR, "Fix ice/indenter: the node radius is not set: add 'radius R' (m), e.g. half the lattice spacing");
  // the tangential spring acts only with friction
  if (kt < 0.0) kt = IceLattice::KT_PER_KN_DEFAULT * law.kn;
  law.kt = (law.mu > 0.0) ? kt : 0.0;

  shift[0] = shift[1] = shift[2] = 0.0;
  shiftstep = update->ntimestep;
  dtlast = update->dt;

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
  restart_global = 1;
  dynamic_group_allow = 1;
  if (law.keeps_history()) {
    restart_peratom = 1;
    create_attribute = 1;
    grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
  }
}

FixIceIndenter::~FixIceIndenter()
{
  if (history) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(history);
}

int FixIceIndenter::setmask()
{
  return POST_FORCE | MIN_POST_FORCE;
}

void FixIceIndenter::init()
{
  // the segment has moved with the time step of the runs so far: keep where it is
  // when the time step changes
  if (update->dt != dtlast) {
    const double t = (update->ntimestep - shiftstep) * dtlast;
    for (int d = 0; d < 3; d++) shift[d] += vmove[d] * t;
    shiftstep = update->ntimestep;
    dtlast = update->dt;
  }
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix ice/indenter does not support run_style respa");
  if (group->count(igroup) == 0)
    error->warning(FLERR, "Fix ice/indenter {}: group {} has no atoms", id, group->names[igroup]);
  if (domain->dimension != 2 && comm->me == 0)
    error->warning(FLERR, "Fix ice/indenter {}: a segment acts in the xy plane only (2-D)", id);
}

void FixIceIndenter::setup(int /*vflag*/)
{
  apply(IceLattice::ContactStep::REPEAT);    // the forces of the current step again
}

void FixIceIndenter::min_setup(int /*vflag*/)
{
  apply(IceLattice::ContactStep::STATIC);
}

void FixIceIndenter::min_post_force(int /*vflag*/)
{
  apply(IceLattice::ContactStep::STATIC);
}

void FixIceIndenter::post_force(int /*vflag*/)
{
  apply(IceLattice::ContactStep::ADVANCE);
}

void FixIceIndenter::current_segment(double *a, double *b)
{
  // the segment moves with vmove; shift follows the current step
  const double t = (update->ntimestep - shiftstep) * dtlast;
  for (int d = 0; d < 2; d++) {
    a[d] = a0[d] + shift[d] + vmove[d] * t;
    b[d] = b0[d] + shift[d] + vmove[d] * t;
  }
}

double FixIceIndenter::overlap(const double *xi, const double *a, const double *b, double *n) const
{
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  // closest point of the segment
  double s = ((xi[0] - a[0]) * ex + (xi[1] - a[1]) * ey) / (ex * ex + ey * ey);
  s = (s < 0.0) ? 0.0 : ((s > 1.0) ? 1.0 : s);
  const double dx = xi[0] - (a[0] + s * ex);
  const double dy = xi[1] - (a[1] + s * ey);
  const double d2 = dx * dx + dy * dy;
  if (d2 >= radius * radius) return 0.0;    // no contact (most nodes): no square root
  const double d = sqrt(d2);
  n[2] = 0.0;    // the normal from the segment to the node
  if (d > 0.0) {
    n[0] = dx / d;
    n[1] = dy / d;
  } else {    // on the segment: its left normal
    const double len = sqrt(ex * ex + ey * ey);
    n[0] = -ey / len;
    n[1] = ex / len;
  }
  return radius - d;
}

/* the contact law on every node of the group that overlaps the segment */

void FixIceIndenter::apply(IceLattice::ContactStep step)
{
  double a[2], b[2];
  current_segment(a, b);

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;

  esum = 0.0;
  fsum[0] = fsum[1] = fsum[2] = fsum[3] = 0.0;
  force_flag = 0;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double n[3];
    const double delta = overlap(x[i], a, b, n);
    double *h = history ? history[i] : nullptr;
    const double vr[3] = {v[i][0] - vmove[0], v[i][1] - vmove[1], v[i][2] - vmove[2]};
    if (delta <= 0.0) {
      // out of contact: the last step's dissipation, then no memory
      if (h && h[TOUCHING] != 0.0 && step == IceLattice::ContactStep::ADVANCE) {
        double dd = 0.0, ds = 0.0;
        IceLattice::contact_release(law, h, vr, dt, step, dd, ds);
        ediss += dd + ds;
        for (int k = 0; k < HISTORY_WIDTH; k++) h[k] = 0.0;
      }
      continue;
    }
    const bool touching = h && h[TOUCHING] != 0.0;
    const IceLattice::ContactForce cf = IceLattice::contact_force(law, delta, n, vr, h, touching, dt, step);
    if (h) h[TOUCHING] = 1.0;
    ediss += cf.dissipated_damp + cf.dissipated_slip;

    f[i][0] += cf.f[0];
    f[i][1] += cf.f[1];
    f[i][2] += cf.f[2];
    fsum[0] -= cf.f[0];    // the force of the ice on the structure
    fsum[1] -= cf.f[1];
    fsum[2] -= cf.f[2];
    fsum[3] += 1.0;
    esum += cf.spring_energy;
  }
}

bool FixIceIndenter::touches(int i, double &spring_energy)
{
  double a[2], b[2], n[3];
  current_segment(a, b);
  spring_energy = 0.0;
  const double delta = overlap(atom->x[i], a, b, n);
  if (delta <= 0.0) return false;
  // the law on a copy of the history: nothing moves on
  double h[HISTORY_WIDTH] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (history)
    for (int k = 0; k < HISTORY_WIDTH; k++) h[k] = history[i][k];
  const double *v = atom->v[i];
  const double vr[3] = {v[0] - vmove[0], v[1] - vmove[1], v[2] - vmove[2]};
  const IceLattice::ContactForce cf = IceLattice::contact_force(
      law, delta, n, vr, history ? h : nullptr, h[TOUCHING] != 0.0, update->dt, IceLattice::ContactStep::REPEAT);
  spring_energy = cf.spring_energy;
  return true;
}

double FixIceIndenter::compute_scalar()
{
  double e;
  MPI_Allreduce(&esum, &e, 1, MPI_DOUBLE, MPI_SUM, world);
  return e;
}

double FixIceIndenter::compute_vector(int n)
{
  if (force_flag == 0) {
    const double mine[5] = {fsum[0], fsum[1], fsum[2], fsum[3], ediss};
    MPI_Allreduce(mine, fall, 5, MPI_DOUBLE, MPI_SUM, world);
    force_flag = 1;
  }
  return fall[n];
}

void FixIceIndenter::write_restart(FILE *fp)
{
  // where the segment is now, so that a restart keeps it there
  const double t = (update->ntimestep - shiftstep) * dtlast;
  double list[4];
  for (int d = 0; d < 3; d++) list[d] = shift[d] + vmove[d] * t;
  MPI_Allreduce(&ediss, &list[3], 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    int size = 4 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 4, fp);
  }
}

void FixIceIndenter::restart(char *buf)
{
  auto list = (double *) buf;
  for (int d = 0; d < 3; d++) shift[d] = list[d];
  ediss = (comm->me == 0) ? list[3] : 0.0;    // the ranks' shares add up to the total
  shiftstep = update->ntimestep;
}

double FixIceIndenter::memory_usage()
{
  return history ? (double) HISTORY_WIDTH * atom->nmax * sizeof(double) : 0.0;
}

void FixIceIndenter::grow_arrays(int nmax)
{
  memory->grow(history, nmax, HISTORY_WIDTH, "ice/indenter:history");
  for (int i = nmax_history; i < nmax; i++) set_arrays(i);
  nmax_history = nmax;
}

void FixIceIndenter::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < HISTORY_WIDTH; k++) history[j][k] = history[i][k];
}

void FixIceIndenter::set_arrays(int i)
{
  if (history)
    for (int k = 0; k < HISTORY_WIDTH; k++) history[i][k] = 0.0;
}

int FixIceIndenter::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < HISTORY_WIDTH; k++) buf[k] = history[i][k];
  return HISTORY_WIDTH;
}

int FixIceIndenter::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < HISTORY_WIDTH; k++) history[nlocal][k] = buf[k];
  return HISTORY_WIDTH;
}

int FixIceIndenter::pack_restart(int i, double *buf)
{
  buf[0] = HISTORY_WIDTH + 1;
  for (int k = 0; k < HISTORY_WIDTH; k++) buf[k + 1] = history[i][k];
  return HISTORY_WIDTH + 1;
}

void FixIceIndenter::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int n = MIN(HISTORY_WIDTH, static_cast<int>(extra[nlocal][m]) - 1);
  for (int k = 0; k < HISTORY_WIDTH; k++) history[nlocal][k] = (k < n) ? extra[nlocal][m + 1 + k] : 0.0;
}

int FixIceIndenter::size_restart(int /*nlocal*/)
{
  return HISTORY_WIDTH + 1;
}

int FixIceIndenter::maxsize_restart()
{
  return HISTORY_WIDTH + 1;
}
