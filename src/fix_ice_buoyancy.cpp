/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   fix ID group ice/buoyancy rho_w RHO level Y0 (rho_ice RHOI | volume V)
                             [radius R] [thickness H] [drag CL CQ] [g G]

   Hydrostatic buoyancy of the part of each node below a horizontal water
   line (y = Y0 in 2-D, z = Y0 in 3-D), for use with LAMMPS's fix gravity.
   A node of volume V (V = m/RHOI, or V) is a disk (2-D; area V/H, radius
   sqrt(V/(pi H)) unless given) or a sphere (3-D; radius (3V/(4 pi))^(1/3)
   unless given), submerged according to the depth d = Y0 - y of its
   centre: fraction f(d) = segment area / disk area (2-D), cap volume /
   sphere volume (3-D). The fix adds, opposite to gravity,
       F_b = rho_w g V f(d)
   and the water drag F_d = -(CL + CQ |v|) v f(d) (water at rest).
   Potential energy (fix_modify energy yes): U = rho_w g V P(d), P' = f,
   P = 0 out of the water, P = d when fully submerged. Output: scalar U;
   vector [1] total buoyant force, [2-4] total drag force, [5] number of
   (partly) submerged nodes, [6] energy dissipated by drag since the fix
   was defined (kept in restart files), [7] total submerged volume.
------------------------------------------------------------------------- */

#include "fix_ice_buoyancy.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "ice_args.h"
#include "ice_restart.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double PI = 3.14159265358979323846;

/* submerged fraction f and potential P (length units, P' = f) of a disk
   (2-D) or sphere (3-D) of radius R whose centre is at depth d */

static void submerged(int dim, double d, double R, double &f, double &P)
{
  if (d <= -R) {
    f = P = 0.0;
    return;
  }
  if (d >= R) {
    f = 1.0;
    P = d;
    return;
  }
  const double t = d / R;
  if (dim == 2) {
    // circular segment below the line: R^2 (acos(-t) + t sqrt(1 - t^2))
    const double ac = acos(-t), sq = sqrt(1.0 - t * t);
    f = (ac + t * sq) / PI;
    P = R * (t * ac + sq - sq * sq * sq / 3.0) / PI;
  } else {
    // spherical cap of height a = R (1 + t): pi a^2 (3R - a) / 3
    const double s = 1.0 + t;
    f = 0.25 * s * s * (2.0 - t);
    P = 0.25 * R * s * s * s * (1.0 - 0.25 * s);
  }
}

FixIceBuoyancy::FixIceBuoyancy(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), rho_w(-1.0), level(0.0), rho_ice(-1.0), volume(-1.0), radius(-1.0),
    thickness(1.0), cl(0.0), cq(0.0), gset(-1.0), g(0.0), vert(1), dim(2), gvec(nullptr),
    esum(0.0), force_flag(0)
{
  const char *usage = "fix ID group ice/buoyancy rho_w RHO level Y0 (rho_ice RHOI | volume V) "
                      "[radius R] [thickness H] [drag CL CQ] [g G]";
  if (narg < 9)
    error->all(FLERR, "Illegal fix ice/buoyancy command: expected '{}'", usage);
  const IceLattice::ArgParser args(lmp, "Fix ice/buoyancy");
  bool have_level = false;
  int iarg = 3;
  while (iarg < narg) {
    const std::string key(arg[iarg]);
    const int need = (key == "drag") ? 2 : 1;
    if (iarg + need >= narg)
      error->all(FLERR, "Fix ice/buoyancy: keyword {} needs {} value(s) (expected '{}')", key,
                 need, usage);
    const char *val = arg[iarg + 1];
    if (key == "rho_w") {
      rho_w = args.number("rho_w", val);
      if (rho_w <= 0.0) error->all(FLERR, "Fix ice/buoyancy: rho_w must be > 0, got {}", val);
    } else if (key == "level") {
      level = args.number("level", val);
      have_level = true;
    } else if (key == "rho_ice") {
      rho_ice = args.number("rho_ice", val);
      if (rho_ice <= 0.0) error->all(FLERR, "Fix ice/buoyancy: rho_ice must be > 0, got {}", val);
    } else if (key == "volume") {
      volume = args.number("volume", val);
      if (volume <= 0.0) error->all(FLERR, "Fix ice/buoyancy: volume must be > 0, got {}", val);
    } else if (key == "radius") {
      radius = args.number("radius", val);
      if (radius <= 0.0) error->all(FLERR, "Fix ice/buoyancy: radius must be > 0, got {}", val);
    } else if (key == "thickness") {
      thickness = args.number("thickness", val);
      if (thickness <= 0.0)
        error->all(FLERR, "Fix ice/buoyancy: thickness must be > 0, got {}", val);
    } else if (key == "drag") {
      cl = args.number("drag CL", val);
      cq = args.number("drag CQ", arg[iarg + 2]);
      if (cl < 0.0 || cq < 0.0)
        error->all(FLERR, "Fix ice/buoyancy: drag CL and CQ must be >= 0, got {} {}", val,
                   arg[iarg + 2]);
    } else if (key == "g") {
      gset = args.number("g", val);
      if (gset <= 0.0) error->all(FLERR, "Fix ice/buoyancy: g must be > 0, got {}", val);
    } else {
      error->all(FLERR, "Fix ice/buoyancy: unknown keyword '{}' (expected '{}')", key, usage);
    }
    iarg += 1 + need;
  }
  if (rho_w < 0.0)
    error->all(FLERR, "Fix ice/buoyancy: the water density is missing: add 'rho_w RHO' (expected '{}')",
               usage);
  if (!have_level)
    error->all(FLERR, "Fix ice/buoyancy: the water line is missing: add 'level Y0' (expected '{}')",
               usage);
  if (rho_ice > 0.0 && volume > 0.0)
    error->all(FLERR, "Fix ice/buoyancy: give either rho_ice or volume, not both");
  if (rho_ice < 0.0 && volume < 0.0)
    error->all(FLERR,
               "Fix ice/buoyancy: the node volume is missing: add 'rho_ice RHOI' (volume = "
               "mass/RHOI) or 'volume V'");

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 7;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
  restart_global = 1;
  dynamic_group_allow = 1;
  for (int k = 0; k < 7; k++) fsum[k] = fall[k] = 0.0;
}

FixIceBuoyancy::~FixIceBuoyancy()
{
}

int FixIceBuoyancy::setmask()
{
  int mask = POST_FORCE;
  if (cl > 0.0 || cq > 0.0) mask |= END_OF_STEP;
  return mask;
}

void FixIceBuoyancy::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix ice/buoyancy does not support run_style respa");
  dim = domain->dimension;
  vert = (dim == 2) ? 1 : 2;
  if (group->count(igroup) == 0)
    error->warning(FLERR, "Fix ice/buoyancy {}: group {} has no atoms", id, group->names[igroup]);

  // the fix gravity whose acceleration is the g of the buoyancy
  gvec = nullptr;
  gravity_id.clear();
  Fix *grav = nullptr;
  int igrav = -1, iself = -1;
  for (int i = 0; i < modify->nfix; i++) {
    Fix *other = modify->fix[i];
    if (other == this) iself = i;
    if (!utils::strmatch(other->style, "^gravity")) continue;
    if (grav)
      error->all(FLERR,
                 "Fix ice/buoyancy {}: more than one fix gravity ({} and {}); give the magnitude "
                 "with 'g G'",
                 id, grav->id, other->id);
    grav = other;
    igrav = i;
  }
  if (grav && gset < 0.0) {
    int dimx = 0;
    gvec = static_cast<double *>(grav->extract("gvec", dimx));
    if (!gvec || dimx != 1)
      error->all(FLERR, "Fix ice/buoyancy {}: cannot read the acceleration of fix gravity {}; give 'g G'",
                 id, grav->id);
  }
  if (grav) {
    gravity_id = grav->id;
    // every atom of this group should feel that gravity
    int *mask = atom->mask;
    int outside = 0, any = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && !(mask[i] & grav->groupbit)) outside = 1;
    MPI_Allreduce(&outside, &any, 1, MPI_INT, MPI_MAX, world);
    if (any && comm->me == 0)
      error->warning(FLERR, "Fix ice/buoyancy {}: some atoms of group {} are not in the group of fix gravity {}",
                     id, group->names[igroup], grav->id);
    if (gvec && igrav > iself && comm->me == 0)
      error->warning(FLERR,
                     "Fix ice/buoyancy {}: defined before fix gravity {}; define it after, so that a "
                     "variable gravity is read in the same step",
                     id, grav->id);
  } else if (gset < 0.0) {
    error->all(FLERR,
               "Fix ice/buoyancy {}: no fix gravity found: define one (e.g. fix g all gravity 9.81 "
               "vector 0 -1 0 in 2-D) or give the magnitude with 'g G'",
               id);
  }
  if (radius < 0.0 && dim == 3 && thickness != 1.0 && comm->me == 0)
    error->warning(FLERR, "Fix ice/buoyancy {}: thickness is used in 2-D only", id);
}

/* g of the current step: the `g` keyword, or the magnitude of fix gravity,
   which must point down the vertical axis */

void FixIceBuoyancy::current_gravity()
{
  if (!gvec) {
    g = gset;
    return;
  }
  const double gm = sqrt(gvec[0] * gvec[0] + gvec[1] * gvec[1] + gvec[2] * gvec[2]);
  double side = 0.0;
  for (int d = 0; d < dim; d++)
    if (d != vert) side += gvec[d] * gvec[d];
  if (gm > 0.0 && (gvec[vert] >= 0.0 || sqrt(side) > 1.0e-9 * gm))
    error->all(FLERR,
               "Fix ice/buoyancy {}: fix gravity {} must point along -{} (the water line is {} = "
               "const), its acceleration is ({}, {}, {})",
               id, gravity_id, "xyz"[vert], "xyz"[vert], gvec[0], gvec[1], gvec[2]);
  g = gm;
}

void FixIceBuoyancy::setup(int /*vflag*/)
{
  // the drag is explicit: a fully submerged node of mass m loses CL dt / m of its
  // velocity per step; at 2 and above the velocity grows instead (check the lightest)
  if (cl > 0.0) {
    double mlocal = HUGE_VAL, mmin = HUGE_VAL;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & groupbit) mlocal = MIN(mlocal, atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]]);
    MPI_Allreduce(&mlocal, &mmin, 1, MPI_DOUBLE, MPI_MIN, world);
    const double r = (mmin < HUGE_VAL && mmin > 0.0) ? cl * update->dt * force->ftm2v / mmin : 0.0;
    if (r >= 1.0)
      error->all(FLERR,
                 "Fix ice/buoyancy {}: drag CL = {} with timestep {} and node mass {}: CL dt / m = {:.3g} "
                 ">= 1, the explicit drag would go unstable; reduce the timestep or CL",
                 id, cl, update->dt, mmin, r);
    if (r > 0.1 && comm->me == 0)
      error->warning(FLERR, "Fix ice/buoyancy {}: CL dt / m = {:.3g} > 0.1: the drag is resolved coarsely in time",
                     id, r);
  }
  if (gset > 0.0 && !gravity_id.empty() && comm->me == 0) {
    const int ig = modify->find_fix(gravity_id);
    Fix *grav = (ig >= 0) ? modify->fix[ig] : nullptr;
    int dimx = 0;
    auto gv = grav ? static_cast<double *>(grav->extract("gvec", dimx)) : nullptr;
    if (gv) {
      const double gm = sqrt(gv[0] * gv[0] + gv[1] * gv[1] + gv[2] * gv[2]);
      if (fabs(gm - gset) > 1.0e-6 * gset)
        error->warning(FLERR, "Fix ice/buoyancy {}: g = {} differs from the magnitude {} of fix gravity {}",
                       id, gset, gm, gravity_id);
    }
  }

  // a water line outside the box (the current one: a shrink-wrapped box has just been
  // reset to the atoms) that leaves every node of the group fully submerged or dry is
  // most likely a mistake (e.g. the level given in the wrong units or axis)
  const double lo = domain->boxlo[vert], hi = domain->boxhi[vert];
  if (level > hi || level < lo) {
    double **x = atom->x;
    double *rmass = atom->rmass;
    double *mass = atom->mass;
    int *type = atom->type;
    int *mask = atom->mask;
    int mine[3] = {0, 0, 0}, all[3] = {0, 0, 0};    // partly submerged, fully submerged, dry
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double V = (volume > 0.0) ? volume : (rmass ? rmass[i] : mass[type[i]]) / rho_ice;
      double R = radius;
      if (R < 0.0) R = (dim == 2) ? sqrt(V / (PI * thickness)) : cbrt(0.75 * V / PI);
      const double depth = level - x[i][vert];
      if (depth >= R)
        mine[1]++;
      else if (depth <= -R)
        mine[2]++;
      else
        mine[0]++;
    }
    MPI_Allreduce(mine, all, 3, MPI_INT, MPI_SUM, world);
    if (all[0] == 0 && (all[1] > 0 || all[2] > 0) && comm->me == 0)
      error->warning(FLERR,
                     "Fix ice/buoyancy {}: the water line level {} = {} is {} the box ({} from {} to "
                     "{}): every node of group {} is {}",
                     id, "xyz"[vert], level, level > hi ? "above the top of" : "below the bottom of",
                     "xyz"[vert], lo, hi, group->names[igroup],
                     level > hi ? "fully submerged" : "dry (no buoyancy, no drag)");
  }
  apply(false);
}

void FixIceBuoyancy::post_force(int /*vflag*/)
{
  apply(true);
}

/* advance: a step of the run (the drag power is accumulated); else the
   forces at the setup of a run */

void FixIceBuoyancy::apply(bool advance)
{
  current_gravity();
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const bool drag = (cl > 0.0 || cq > 0.0);
  const double rg = rho_w * g;
  const double dt = update->dt;

  esum = 0.0;
  for (int k = 0; k < 7; k++) fsum[k] = 0.0;
  force_flag = 0;
  if (drag) drag_work.begin(memory, atom->nmax, nlocal, advance, false);

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double depth = level - x[i][vert];
    const double V = (volume > 0.0) ? volume : (rmass ? rmass[i] : mass[type[i]]) / rho_ice;
    double R = radius;
    if (R < 0.0) R = (dim == 2) ? sqrt(V / (PI * thickness)) : cbrt(0.75 * V / PI);
    if (depth <= -R) continue;
    double frac, P;
    submerged(dim, depth, R, frac, P);
    const double fb = rg * V * frac;
    f[i][vert] += fb;
    fsum[0] += fb;
    fsum[4] += 1.0;
    fsum[6] += V * frac;
    esum += rg * V * P;
    if (drag) {
      const double vx = v[i][0], vy = v[i][1], vz = (dim == 3) ? v[i][2] : 0.0;
      const double speed = sqrt(vx * vx + vy * vy + vz * vz);
      const double c = (cl + cq * speed) * frac;
      const double fx = -c * vx, fy = -c * vy, fz = -c * vz;
      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
      fsum[1] += fx;
      fsum[2] += fy;
      fsum[3] += fz;
      const double fd[3] = {fx, fy, fz}, vd[3] = {vx, vy, vz};
      drag_work.record(i, fd, vd, c, dt);
    }
  }
}

/* the energy dissipated by drag (ice_drag.h) */

void FixIceBuoyancy::end_of_step()
{
  if (cl <= 0.0 && cq <= 0.0) return;
  drag_work.end_of_step(atom->v, atom->mask, groupbit, atom->nlocal, update->dt);
  force_flag = 0;    // [6] changed: the sums are taken again when next asked for
}

double FixIceBuoyancy::compute_scalar()
{
  double e = 0.0;
  MPI_Allreduce(&esum, &e, 1, MPI_DOUBLE, MPI_SUM, world);
  return e;
}

double FixIceBuoyancy::compute_vector(int n)
{
  if (force_flag == 0) {
    fsum[5] = drag_work.dissipated();
    MPI_Allreduce(fsum, fall, 7, MPI_DOUBLE, MPI_SUM, world);
    force_flag = 1;
  }
  return fall[n];
}

void FixIceBuoyancy::write_restart(FILE *fp)
{
  drag_work.write_restart(fp, world, comm->me);    // the energy dissipated by drag so far
}

void FixIceBuoyancy::restart(char *buf)
{
  drag_work.read_restart(buf, comm->me);
  force_flag = 0;
}
