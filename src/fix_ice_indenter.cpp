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
#include "fix_ice_bond_state.h"
#include "ice_args.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

// a node radius above RADIUS_MAX l (l: the lattice spacing) is not a node's disk (a
// radius in the wrong units, or the spacing's); above l the disks of bonded
// neighbours overlap: a warning
static constexpr double RADIUS_MAX = 5.0;
// a node in contact moving relative to the structure faster than BLOWUP_SPEED
// min(R, l) sqrt(kn/m) (1000 x the contact's speed scale): the run has gone unstable
static constexpr double BLOWUP_SPEED = 1000.0;

FixIceIndenter::FixIceIndenter(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), shape_type(nullptr), radius(-1.0), shiftstep(0), esum(0.0), ediss(0.0), force_flag(0),
    history(nullptr), nmax_history(0), spacing(0.0), blowup_length(0.0)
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
  check_setup();
  apply(IceLattice::ContactStep::REPEAT);    // the forces of the current step again
}

/* ----------------------------------------------------------------------
   at each setup: the node radius against the lattice spacing (a radius in
   the wrong units puts every node deep into the structure: forces of kn R,
   kinetic energies of orders of magnitude more than any work done), and
   the time step against the contact's critical one, 2 sqrt(m/kn) for the
   lightest node against the rigid structure (damping: C dt / m < 2)
------------------------------------------------------------------------- */

void FixIceIndenter::check_setup()
{
  // l: the mean length of the intact bonds with an atom in the group, now
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **x = atom->x;
  FixIceBondState *store = FixIceBondState::find(lmp);
  const unsigned char *status = store ? store->status_list() : nullptr;
  double local[2] = {0.0, 0.0}, sum[2];
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int i1 = neighbor->bondlist[n][0], i2 = neighbor->bondlist[n][1];
    if (neighbor->bondlist[n][2] <= 0 || !((mask[i1] | mask[i2]) & groupbit)) continue;
    if (status && status[n] != FixIceBondState::INTACT) continue;
    const double dx = x[i1][0] - x[i2][0], dy = x[i1][1] - x[i2][1], dz = x[i1][2] - x[i2][2];
    local[0] += sqrt(dx * dx + dy * dy + dz * dz);
    local[1] += 1.0;
  }
  MPI_Allreduce(local, sum, 2, MPI_DOUBLE, MPI_SUM, world);
  spacing = (sum[1] > 0.0) ? sum[0] / sum[1] : 0.0;
  blowup_length = (spacing > 0.0) ? MIN(radius, spacing) : radius;
  if (spacing > 0.0 && radius > RADIUS_MAX * spacing)
    error->all(FLERR,
               "Fix ice/indenter {}: the node radius R = {:.4g} is {:.3g} times the lattice spacing l = {:.4g} "
               "(the mean length of the group's intact bonds): every node would overlap the structure by up to R "
               "and be pushed with up to kn R = {:.4g} (force units). R is the radius of a node's disk, in the "
               "length units of the run, typically l/2",
               id, radius, radius / spacing, spacing, law.kn * radius);
  if (spacing > 0.0 && radius > spacing && comm->me == 0)
    error->warning(FLERR,
                   "Fix ice/indenter {}: the node radius R = {:.4g} is larger than the lattice spacing l = {:.4g}: "
                   "the disks of bonded neighbours overlap (typically R = l/2)",
                   id, radius, spacing);

  // nodes that start deep in the structure (placed inside the ice): their springs'
  // energy turns into kinetic energy
  double moved[3], nrm[3], deep[2] = {0.0, 0.0}, alldeep[2];
  current_shift(moved);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double delta = shape->overlap(x[i], moved, radius, nrm);
    if (delta > 0.5 * radius) {
      deep[0] += 1.0;
      deep[1] += 0.5 * law.kn * delta * delta;
    }
  }
  MPI_Allreduce(deep, alldeep, 2, MPI_DOUBLE, MPI_SUM, world);
  if (alldeep[0] > 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix ice/indenter {}: {:.0f} node(s) overlap the structure by more than R/2 at the setup (step {}): "
                   "the structure is inside the ice; their contact springs hold {:.4g} (energy units), which the "
                   "run turns into kinetic energy",
                   id, alldeep[0], update->ntimestep, alldeep[1]);

  // the critical time step of the lightest node on the structure's spring
  double mlocal = HUGE_VAL, mmin = HUGE_VAL;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) mlocal = MIN(mlocal, atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]]);
  MPI_Allreduce(&mlocal, &mmin, 1, MPI_DOUBLE, MPI_MIN, world);
  const double m = mmin / force->ftm2v;
  if (!(m > 0.0) || !(m < HUGE_VAL)) return;
  const double dtcrit = 2.0 * sqrt(m / law.kn);
  const double damp = law.damp * update->dt / m;
  if ((update->dt > dtcrit || damp >= 2.0) && comm->me == 0)
    error->warning(FLERR,
                   "Fix ice/indenter {}: timestep {:.4g} against the contact's critical time step 2 sqrt(m/kn) = "
                   "{:.4g} of the lightest node (m = {:.4g}) and damping C dt / m = {:.3g} (must be < 2): the "
                   "contact is unstable, nodes will gain energy at each impact; reduce the timestep, kn or damp",
                   id, update->dt, dtcrit, mmin, damp);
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
    // a node in contact that moves faster than no ice lattice does: the run has blown up
    if (step == IceLattice::ContactStep::ADVANCE && blowup_length > 0.0) {
      const double mi = (atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]]) / force->ftm2v;
      const double v2 = vr[0] * vr[0] + vr[1] * vr[1] + vr[2] * vr[2];
      const double scale = blowup_length * sqrt(law.kn / mi);
      if (!(v2 <= BLOWUP_SPEED * BLOWUP_SPEED * scale * scale))
        error->one(FLERR,
                   "Fix ice/indenter {}: node {} touches the structure at {:.4g} (velocity units) relative to it, "
                   "{:.3g} times the contact's speed scale min(R, l) sqrt(kn/m) = {:.4g}, at step {}: the run has "
                   "gone unstable (its kinetic energy grows with no work to supply it). Likely causes: a time step "
                   "above the contact's critical 2 sqrt(m/kn) (the setup warns), or a node radius R or kn in the "
                   "wrong units",
                   id, atom->tag[i], sqrt(v2), sqrt(v2) / scale, scale, update->ntimestep);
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
