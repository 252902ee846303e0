/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   A rigid structure that pushes the nodes of the group away: a straight
   segment (2-D, in the xy plane), a plane (3-D half-space) or a solid
   truncated cone around a vertical axis (3-D); each shape is a class of
   its own (ice_shape.h, ice_shape_<name>.cpp) that gives the overlap and
   the normal. A node is a disk (sphere) of radius R; where it overlaps the
   structure by delta = R - d (d: distance from the node to the structure),
   the contact law of ice_contact.h acts along the normal n from the
   structure to the node (spring kn, dashpot C, Coulomb friction mu through
   a tangential spring kt, with the grammar and defaults of
   ContactLawParser; its history is kept per atom). `move vx vy vz` gives the structure a constant velocity.
   Output: the force of the ice ON the structure [1-3], the number of nodes
   in contact [4], the energy dissipated by the contact's dashpot and
   friction since the fix was defined [5]; fix_modify energy yes adds the
   contact springs' energy to pe.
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
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

FixIceIndenter::FixIceIndenter(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), shape_type(nullptr), radius(-1.0), shiftstep(0), esum(0.0), ediss(0.0), force_flag(0),
    history(nullptr), nmax_history(0)
{
  const IceLattice::ArgParser args(lmp, "Fix ice/indenter");
  const std::string usage =
      fmt::format("fix ID group ice/indenter {}, then {} radius R [move vx vy vz]", IceLattice::shape_usage(),
                  IceLattice::ContactLawParser::GRAMMAR);

  // the shape and its numbers (ice_shape.h)
  shape_type = (narg > 3) ? IceLattice::find_shape(arg[3]) : nullptr;
  const int nshape = shape_type ? shape_type->nargs() : 0;
  if (!shape_type || narg < 4 + nshape)
    error->all(FLERR, "Illegal fix ice/indenter command: expected '{}'", usage);
  shape = shape_type->create(args, arg + 4);

  // the contact law's keywords (ice_contact.h) and the fix's own: the node radius, the move
  IceLattice::ContactLawParser contact_law(lmp, args, usage);
  vmove[0] = vmove[1] = vmove[2] = 0.0;
  for (int iarg = 4 + nshape; iarg < narg;) {
    if (const int next = contact_law.parse(narg, arg, iarg)) {
      iarg = next;
      continue;
    }
    const std::string key(arg[iarg]);
    if (key == "radius") {
      IceLattice::ContactLawParser::need_values(args, narg, arg, iarg, 1);
      radius = args.number("radius", arg[iarg + 1], args.POSITIVE);
      iarg += 2;
    } else if (key == "move") {
      IceLattice::ContactLawParser::need_values(args, narg, arg, iarg, 3);
      for (int d = 0; d < 3; d++) vmove[d] = args.number("move velocity", arg[iarg + 1 + d]);
      iarg += 4;
    } else {
      error->all(FLERR, "Fix ice/indenter: unknown keyword '{}' (expected '{}')", key, usage);
    }
  }
  law = contact_law.coefficients();
  if (radius < 0.0)
    error->all(FLERR, "Fix ice/indenter: the node radius is not set: add 'radius R' (m), e.g. half the lattice spacing");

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
  // the structure has moved with the time step of the runs so far: keep where it is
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
  if (shape_type->dimension == 2 && domain->dimension != 2 && comm->me == 0)
    error->warning(FLERR, "Fix ice/indenter {}: in 3-D a {} is a vertical wall, unbounded in z (forces in x and y only)",
                   id, shape_type->name);
  if (shape_type->dimension == 3 && domain->dimension != 3)
    error->all(FLERR, "Fix ice/indenter {}: the shape {} is 3-D: it needs dimension 3 (in 2-D use segment)", id,
               shape_type->name);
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

void FixIceIndenter::current_shift(double *d) const
{
  // the structure moves with vmove; shift follows the current step
  const double t = (update->ntimestep - shiftstep) * dtlast;
  for (int k = 0; k < 3; k++) d[k] = shift[k] + vmove[k] * t;
}

/* the contact law on every node of the group that overlaps the structure */

void FixIceIndenter::apply(IceLattice::ContactStep step)
{
  double moved[3];
  current_shift(moved);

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
    const double delta = shape->overlap(x[i], moved, radius, n);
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
  double moved[3], n[3];
  current_shift(moved);
  spring_energy = 0.0;
  const double delta = shape->overlap(atom->x[i], moved, radius, n);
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
  // where the structure is now, so that a restart keeps it there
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
