/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   fix ID group ice/drive vx vy vz [ramp T]

   Moves the group (a driven boundary) at a prescribed velocity: each
   component is a velocity (m/s) or NULL (free). Prescribed components follow
   v(t) = v ramp(t), ramp rising linearly from 0 to 1 over T (no ramp by
   default), exactly: x += dt v(t + dt/2). Free components are integrated by
   velocity-Verlet, like fix nve, so the group needs no other integrator (and
   must have none). Global vector: [1-3] the force of the rest of the system
   on the group (N; for prescribed components the force the drive holds
   against), [4] the work done by the drive on the rest of the system (J),
   counted from the fix's creation.
------------------------------------------------------------------------- */

#include "fix_ice_drive.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "ice_args.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

FixIceDrive::FixIceDrive(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), tramp(0.0), elapsed(0.0), work(0.0), massgroup(0.0)
{
  const IceLattice::ArgParser args(lmp, "Fix ice/drive");
  const char *usage = "fix ID group ice/drive vx vy vz [ramp T] (velocities in m/s or NULL)";
  if (narg != 6 && narg != 8) error->all(FLERR, "Illegal fix ice/drive command: expected '{}'", usage);
  for (int d = 0; d < 3; d++) {
    const char *a = arg[3 + d];
    driven[d] = strcmp(a, "NULL") != 0;
    vel[d] = 0.0;
    if (driven[d]) {
      if (!utils::is_double(a))
        args.fail(fmt::format("velocity component {} must be a number or NULL, got '{}'", "xyz"[d], a));
      vel[d] = args.number(fmt::format("velocity component {}", "xyz"[d]), a);
    }
  }
  if (narg == 8) {
    if (strcmp(arg[6], "ramp") != 0)
      error->all(FLERR, "Fix ice/drive: unknown keyword '{}' (expected '{}')", arg[6], usage);
    if (!utils::is_double(arg[7]) || !(atof(arg[7]) >= 0.0))
      args.fail(fmt::format("ramp time must be a number >= 0 ({}), got '{}'", IceLattice::unit(lmp, "time"), arg[7]));
    tramp = args.number("ramp time", arg[7], args.NONNEG);
  }
  if (!driven[0] && !driven[1] && !driven[2])
    error->all(FLERR, "Fix ice/drive: all velocity components are NULL: nothing to drive (use fix nve)");
  if (domain->dimension == 2 && driven[2] && vel[2] != 0.0)
    error->all(FLERR, "Fix ice/drive: in a 2-D run the z velocity must be NULL or 0, got {} (it would move "
                      "the atoms out of the plane)", arg[5]);
  for (int d = 0; d < 3; d++)
    if (driven[d] && !std::isfinite(vel[d] * vel[d]))
      error->all(FLERR, "Fix ice/drive: velocity component {} = {} is too large: its kinetic energy "
                        "overflows a double", "xyz"[d], arg[3 + d]);

  time_integrate = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 1;
  restart_global = 1;
  react[0] = react[1] = react[2] = 0.0;
}

int FixIceDrive::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixIceDrive::init()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix ice/drive does not support run_style respa");
  if (group->count(igroup) == 0)
    error->warning(FLERR, "Fix ice/drive {}: group {} has no atoms", id, group->names[igroup]);

  // no other integrator may move these atoms
  int *mask = atom->mask;
  for (int ifix = 0; ifix < modify->nfix; ifix++) {
    Fix *other = modify->fix[ifix];
    if (other == this || !other->time_integrate) continue;
    int overlap = 0, any = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && (mask[i] & other->groupbit)) overlap = 1;
    MPI_Allreduce(&overlap, &any, 1, MPI_INT, MPI_MAX, world);
    if (any)
      error->all(FLERR,
                 "Fix ice/drive {}: atoms of group {} are also integrated by fix {} ({}); "
                 "exclude them from that fix's group",
                 id, group->names[igroup], other->id, other->style);
  }
  massgroup = group->mass(igroup);
}

void FixIceDrive::reaction()
{
  double **f = atom->f;
  int *mask = atom->mask;
  double local[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int d = 0; d < 3; d++) local[d] += f[i][d];
  MPI_Allreduce(local, react, 3, MPI_DOUBLE, MPI_SUM, world);
}

void FixIceDrive::setup(int /*vflag*/)
{
  double **v = atom->v;
  int *mask = atom->mask;
  const double r = ramp(elapsed);
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int d = 0; d < 3; d++)
        if (driven[d]) v[i][d] = vel[d] * r;
  reaction();
}

void FixIceDrive::initial_integrate(int /*vflag*/)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  const double rmid = ramp(elapsed + 0.5 * dtv);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
    for (int d = 0; d < 3; d++) {
      if (driven[d]) {
        v[i][d] = vel[d] * rmid;
      } else {
        v[i][d] += dtfm * f[i][d];
      }
      x[i][d] += dtv * v[i][d];
    }
  }
  // work of the drive in the first half of the step: against the force at its start
  for (int d = 0; d < 3; d++)
    if (driven[d]) work -= 0.5 * dtv * react[d] * vel[d] * rmid;
}

void FixIceDrive::final_integrate()
{
  double **v = atom->v;
  double **f = atom->f;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  const double rold = ramp(elapsed), rmid = ramp(elapsed + 0.5 * dtv);
  elapsed += dtv;
  const double rnew = ramp(elapsed);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
    for (int d = 0; d < 3; d++) {
      if (driven[d])
        v[i][d] = vel[d] * rnew;
      else
        v[i][d] += dtfm * f[i][d];
    }
  }
  reaction();
  // second half: against the force at its end; plus the kinetic energy it gave the group
  for (int d = 0; d < 3; d++)
    if (driven[d]) {
      work -= 0.5 * dtv * react[d] * vel[d] * rmid;
      work += 0.5 * massgroup * vel[d] * vel[d] * (rnew * rnew - rold * rold);
    }
}

double FixIceDrive::compute_vector(int n)
{
  return (n < 3) ? react[n] : work;
}

void FixIceDrive::write_restart(FILE *fp)
{
  double list[2] = {elapsed, work};
  if (comm->me == 0) {
    int size = 2 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixIceDrive::restart(char *buf)
{
  auto list = (double *) buf;
  elapsed = list[0];
  work = list[1];
}
