/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   A rigid straight segment (2-D, in the xy plane) that pushes the nodes of
   the group away: a node is a disk of radius R; where it overlaps the
   segment by delta = R - d (d: distance from the node to the segment), the
   segment pushes it along the normal n with F_n = K delta - C v_n (never
   pulling), and Coulomb friction acts through a tangential spring kt:
   F_t = -kt xi, |F_t| <= mu F_n (xi: the tangential displacement since
   contact, reset when contact ends; it slips when the bound is reached).
   `move vx vy vz` gives the segment a constant velocity. Output: the force
   of the ice ON the structure [1-3], the number of nodes in contact [4];
   fix_modify energy yes adds the penalty energy K delta^2/2 to pe.
------------------------------------------------------------------------- */

#include "fix_ice_indenter.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

static double read_number(LAMMPS *lmp, const char *what, const char *arg)
{
  char *end = nullptr;
  const double v = strtod(arg, &end);
  if (!end || *end != '\0' || !std::isfinite(v))
    lmp->error->all(FLERR, "Fix ice/indenter: {} must be a number, got '{}'", what, arg);
  return v;
}

FixIceIndenter::FixIceIndenter(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), damp(0.0), mu(0.0), kt(-1.0), radius(-1.0), shiftstep(0), esum(0.0),
    force_flag(0), xi(nullptr), nmax_xi(0)
{
  const char *usage = "fix ID group ice/indenter segment x1 y1 x2 y2 kn K [damp C] [mu MU] "
                      "[kt KT] [radius R] [move vx vy vz]";
  if (narg < 10 || strcmp(arg[3], "segment") != 0 || strcmp(arg[8], "kn") != 0)
    error->all(FLERR, "Illegal fix ice/indenter command: expected '{}'", usage);
  a0[0] = read_number(lmp, "x1", arg[4]);
  a0[1] = read_number(lmp, "y1", arg[5]);
  b0[0] = read_number(lmp, "x2", arg[6]);
  b0[1] = read_number(lmp, "y2", arg[7]);
  kn = read_number(lmp, "kn", arg[9]);
  if (kn <= 0.0) error->all(FLERR, "Fix ice/indenter: kn must be > 0, got {}", arg[9]);
  if (std::hypot(b0[0] - a0[0], b0[1] - a0[1]) <= 0.0)
    error->all(FLERR, "Fix ice/indenter: the segment ({},{})-({},{}) has zero length", arg[4],
               arg[5], arg[6], arg[7]);
  vmove[0] = vmove[1] = vmove[2] = 0.0;
  int iarg = 10;
  while (iarg < narg) {
    const std::string key(arg[iarg]);
    const int need = (key == "move") ? 3 : 1;
    if (iarg + need >= narg)
      error->all(FLERR, "Fix ice/indenter: keyword {} needs {} value(s)", key, need);
    if (key == "damp") {
      damp = read_number(lmp, "damp", arg[iarg + 1]);
      if (damp < 0.0) error->all(FLERR, "Fix ice/indenter: damp must be >= 0, got {}", arg[iarg + 1]);
    } else if (key == "mu") {
      mu = read_number(lmp, "mu", arg[iarg + 1]);
      if (mu < 0.0) error->all(FLERR, "Fix ice/indenter: mu must be >= 0, got {}", arg[iarg + 1]);
    } else if (key == "kt") {
      kt = read_number(lmp, "kt", arg[iarg + 1]);
      if (kt <= 0.0) error->all(FLERR, "Fix ice/indenter: kt must be > 0, got {}", arg[iarg + 1]);
    } else if (key == "radius") {
      radius = read_number(lmp, "radius", arg[iarg + 1]);
      if (radius <= 0.0)
        error->all(FLERR, "Fix ice/indenter: radius must be > 0, got {}", arg[iarg + 1]);
    } else if (key == "move") {
      for (int d = 0; d < 3; d++) vmove[d] = read_number(lmp, "move velocity", arg[iarg + 1 + d]);
    } else {
      error->all(FLERR, "Fix ice/indenter: unknown keyword '{}' (expected '{}')", key, usage);
    }
    iarg += 1 + need;
  }
  if (radius < 0.0)
    error->all(FLERR, "Fix ice/indenter: the node radius is not set: add 'radius R' (m), e.g. half the lattice spacing");
  if (kt < 0.0) kt = 0.5 * kn;
  shift[0] = shift[1] = shift[2] = 0.0;
  shiftstep = update->ntimestep;
  dtlast = update->dt;

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
  restart_global = 1;
  dynamic_group_allow = 1;
  if (mu > 0.0) {
    restart_peratom = 1;
    create_attribute = 1;
    grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
  }
}

FixIceIndenter::~FixIceIndenter()
{
  if (mu > 0.0) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(xi);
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
  if (group->count(igroup) == 0)
    error->warning(FLERR, "Fix ice/indenter {}: group {} has no atoms", id, group->names[igroup]);
  if (domain->dimension != 2 && comm->me == 0)
    error->warning(FLERR, "Fix ice/indenter {}: a segment acts in the xy plane only (2-D)", id);
}

void FixIceIndenter::setup(int /*vflag*/)
{
  apply(false);    // the forces of the current step again: friction does not slide on
}

void FixIceIndenter::min_setup(int /*vflag*/)
{
  apply(false);
}

void FixIceIndenter::min_post_force(int /*vflag*/)
{
  apply(true);
}

void FixIceIndenter::post_force(int /*vflag*/)
{
  apply(true);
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

/* advance: a new step (the friction spring slides by v_t dt); else the
   forces of the current step again (setup of a following run) */

void FixIceIndenter::apply(bool advance)
{
  double a[2], b[2];
  current_segment(a, b);
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double len2 = ex * ex + ey * ey;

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
    // closest point of the segment
    double s = ((x[i][0] - a[0]) * ex + (x[i][1] - a[1]) * ey) / len2;
    s = (s < 0.0) ? 0.0 : ((s > 1.0) ? 1.0 : s);
    const double dx = x[i][0] - (a[0] + s * ex);
    const double dy = x[i][1] - (a[1] + s * ey);
    const double d = sqrt(dx * dx + dy * dy);
    if (d >= radius) {
      if (xi && advance) xi[i][0] = xi[i][1] = xi[i][2] = 0.0;    // out of contact: no memory
      continue;
    }
    double nx, ny;    // normal from the segment to the node
    if (d > 0.0) {
      nx = dx / d;
      ny = dy / d;
    } else {    // on the segment: its left normal
      const double len = sqrt(len2);
      nx = -ey / len;
      ny = ex / len;
    }
    const double delta = radius - d;
    const double vrx = v[i][0] - vmove[0], vry = v[i][1] - vmove[1];
    const double vn = vrx * nx + vry * ny;
    double fn = kn * delta - damp * vn;
    if (fn < 0.0) fn = 0.0;    // a wall pushes, never pulls
    double fx = fn * nx, fy = fn * ny;

    if (xi) {
      // tangential spring on the sliding displacement, capped by mu fn
      const double tx = -ny, ty = nx;
      const double vt = vrx * tx + vry * ty;
      double xt = xi[i][0] * tx + xi[i][1] * ty + (advance ? vt * dt : 0.0);    // in the current tangent
      double ft = -kt * xt;
      const double fmax = mu * fn;
      if (fabs(ft) > fmax) {    // slip: the spring stays at the Coulomb bound
        ft = (ft > 0.0) ? fmax : -fmax;
        xt = -ft / kt;
      }
      if (advance) {
        xi[i][0] = xt * tx;
        xi[i][1] = xt * ty;
      }
      fx += ft * tx;
      fy += ft * ty;
    }

    f[i][0] += fx;
    f[i][1] += fy;
    fsum[0] -= fx;    // the force of the ice on the structure
    fsum[1] -= fy;
    fsum[3] += 1.0;
    esum += 0.5 * kn * delta * delta;
  }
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
    MPI_Allreduce(fsum, fall, 4, MPI_DOUBLE, MPI_SUM, world);
    force_flag = 1;
  }
  return fall[n];
}

void FixIceIndenter::write_restart(FILE *fp)
{
  // where the segment is now, so that a restart keeps it there
  const double t = (update->ntimestep - shiftstep) * dtlast;
  double list[3];
  for (int d = 0; d < 3; d++) list[d] = shift[d] + vmove[d] * t;
  if (comm->me == 0) {
    int size = 3 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 3, fp);
  }
}

void FixIceIndenter::restart(char *buf)
{
  auto list = (double *) buf;
  for (int d = 0; d < 3; d++) shift[d] = list[d];
  shiftstep = update->ntimestep;
}

double FixIceIndenter::memory_usage()
{
  return xi ? 3.0 * atom->nmax * sizeof(double) : 0.0;
}

void FixIceIndenter::grow_arrays(int nmax)
{
  memory->grow(xi, nmax, 3, "ice/indenter:xi");
  for (int i = nmax_xi; i < nmax; i++) xi[i][0] = xi[i][1] = xi[i][2] = 0.0;
  nmax_xi = nmax;
}

void FixIceIndenter::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int d = 0; d < 3; d++) xi[j][d] = xi[i][d];
}

void FixIceIndenter::set_arrays(int i)
{
  if (xi) xi[i][0] = xi[i][1] = xi[i][2] = 0.0;
}

int FixIceIndenter::pack_exchange(int i, double *buf)
{
  for (int d = 0; d < 3; d++) buf[d] = xi[i][d];
  return 3;
}

int FixIceIndenter::unpack_exchange(int nlocal, double *buf)
{
  for (int d = 0; d < 3; d++) xi[nlocal][d] = buf[d];
  return 3;
}

int FixIceIndenter::pack_restart(int i, double *buf)
{
  buf[0] = 4;
  for (int d = 0; d < 3; d++) buf[d + 1] = xi[i][d];
  return 4;
}

void FixIceIndenter::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  for (int d = 0; d < 3; d++) xi[nlocal][d] = extra[nlocal][m + 1 + d];
}

int FixIceIndenter::size_restart(int /*nlocal*/)
{
  return 4;
}

int FixIceIndenter::maxsize_restart()
{
  return 4;
}
