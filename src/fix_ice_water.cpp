/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   fix ID group ice/water rho_w RHO draft D width W [cd CD]

   Water drag in a plan-view (2-D, xy) model of a floating sheet: a node
   moving with velocity v through water at rest feels the form drag of its
   submerged edge, draft D (m) times width W (m, about the node spacing),
       F = -rho_w Cd D W |v| v / 2        (Cd default 1.0).
   Output: global vector [1-2] total drag force (x, y), [3] 0, [4] energy
   dissipated by the drag since the fix was defined (kept in restart files;
   exact for velocity Verlet, ice_drag.h).
------------------------------------------------------------------------- */

#include "fix_ice_water.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "ice_args.h"
#include "ice_restart.h"
#include "update.h"

#include <cmath>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr const char *USAGE = "fix ID group ice/water rho_w RHO draft D width W [cd CD]";

FixIceWater::FixIceWater(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg), coeff(0.0), force_flag(0)
{
  const IceLattice::ArgParser args(lmp, "Fix ice/water");
  double rho = -1.0, draft = -1.0, width = -1.0, cd = 1.0;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    const std::string key(arg[iarg]);
    if (iarg + 1 >= narg) error->all(FLERR, "Fix ice/water: keyword {} needs a value ('{}')", key, USAGE);
    if (key == "rho_w")
      rho = args.number("rho_w", arg[iarg + 1], args.POSITIVE);
    else if (key == "draft")
      draft = args.number("draft", arg[iarg + 1], args.POSITIVE);
    else if (key == "width")
      width = args.number("width", arg[iarg + 1], args.POSITIVE);
    else if (key == "cd")
      cd = args.number("cd", arg[iarg + 1], args.NONNEG);
    else
      error->all(FLERR, "Fix ice/water: unknown keyword '{}' (expected '{}')", key, USAGE);
  }
  if (rho < 0.0 || draft < 0.0 || width < 0.0)
    error->all(FLERR, "Illegal fix ice/water command: rho_w, draft and width are required ('{}')", USAGE);
  if (domain->dimension != 2)
    error->all(FLERR, "Fix ice/water is for plan-view 2-D models; in 3-D use fix ice/buoyancy with drag");
  coeff = 0.5 * rho * cd * draft * width;
  fsum[0] = fsum[1] = fsum[2] = 0.0;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 1;
  restart_global = 1;
}

int FixIceWater::setmask()
{
  return POST_FORCE | END_OF_STEP;
}

void FixIceWater::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix ice/water does not support run_style respa");
}

void FixIceWater::setup(int /*vflag*/)
{
  apply(false);
}

void FixIceWater::post_force(int /*vflag*/)
{
  apply(true);
}

void FixIceWater::apply(bool advance)
{
  double **v = atom->v;
  double **f = atom->f;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dt = update->dt;
  fsum[0] = fsum[1] = fsum[2] = 0.0;
  force_flag = 0;
  drag_work.begin(memory, atom->nmax, nlocal, advance, true);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double vel[3] = {v[i][0], v[i][1], 0.0};
    const double c = coeff * sqrt(vel[0] * vel[0] + vel[1] * vel[1]);
    const double fd[3] = {-c * vel[0], -c * vel[1], 0.0};
    f[i][0] += fd[0];
    f[i][1] += fd[1];
    fsum[0] += fd[0];
    fsum[1] += fd[1];
    drag_work.record(i, fd, vel, c, dt);
  }
}

void FixIceWater::end_of_step()
{
  drag_work.end_of_step(atom->v, atom->mask, groupbit, atom->nlocal, update->dt);
  force_flag = 0;
}

double FixIceWater::compute_vector(int n)
{
  if (force_flag == 0) {
    const double mine[4] = {fsum[0], fsum[1], fsum[2], drag_work.dissipated()};
    MPI_Allreduce(mine, fall, 4, MPI_DOUBLE, MPI_SUM, world);
    force_flag = 1;
  }
  return fall[n];
}

void FixIceWater::write_restart(FILE *fp)
{
  drag_work.write_restart(fp, world, comm->me);
}

void FixIceWater::restart(char *buf)
{
  drag_work.read_restart(buf, comm->me);
  force_flag = 0;
}
