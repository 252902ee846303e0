/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Brittle normal element of Sayed & Timco (1998): a linear spring k and a
   dashpot b in parallel, F = k (r - r0) + b dr/dt (tension positive). The
   element breaks in the step in which F exceeds its strength Ft; a broken
   element transmits compression only, while r < r0.
------------------------------------------------------------------------- */

#include "bond_ice_brittle.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_ice_bond_state.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

using State = FixIceBondState;

BondIceBrittle::BondIceBrittle(LAMMPS *lmp) : IceBondBase(lmp), k(nullptr), b(nullptr), ft(nullptr)
{
  style_name = "ice/brittle";
  writedata = 1;
}

BondIceBrittle::~BondIceBrittle()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(k);
    memory->destroy(b);
    memory->destroy(ft);
  }
}

void BondIceBrittle::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  const int nbondlist = neighbor->nbondlist;
  if (nbondlist == 0) return;

  // LAMMPS allocates its per-atom and bond-list arrays contiguously: index
  // them from the first row (x[i][d] == xx[3*i+d]) and save a pointer load per access
  const double *__restrict const xx = atom->x[0];
  const double *__restrict const vv = atom->v[0];
  double *__restrict const ff = atom->f[0];
  const int *__restrict const bondlist = neighbor->bondlist[0];
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  const double *__restrict const kk = k;
  const double *__restrict const bb = b;
  const double *__restrict const ftt = ft;
  const double *__restrict const r0 = state->r0_list();
  const unsigned char *const status = state->status_list();    // set() writes it

  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[3 * n];
    const int i2 = bondlist[3 * n + 1];
    const int type = bondlist[3 * n + 2];
    if (type <= 0) continue;    // bond turned off by another command

    const double *__restrict const x1 = xx + 3 * i1;
    const double *__restrict const x2 = xx + 3 * i2;
    const double delx = x1[0] - x2[0];
    const double dely = x1[1] - x2[1];
    const double delz = x1[2] - x2[2];
    const double r = sqrt(delx * delx + dely * dely + delz * delz);
    const double rinv = (r > 0.0) ? 1.0 / r : 0.0;    // coincident nodes: no direction, no force

    const double dr = r - r0[n];

    // spring plus dashpot, tension positive; dr/dt = (x1 - x2).(v1 - v2) / r
    double fs = kk[type] * dr;
    if (bb[type] != 0.0) {
      const double *__restrict const v1 = vv + 3 * i1;
      const double *__restrict const v2 = vv + 3 * i2;
      fs += bb[type] * rinv *
          (delx * (v1[0] - v2[0]) + dely * (v1[1] - v2[1]) + delz * (v1[2] - v2[2]));
    }

    bool intact = status[n] == State::INTACT;
    if (intact && fs > ftt[type]) {
      state->set(n, State::STATUS, State::BROKEN);
      intact = false;
    }
    if (!intact) fs = (dr < 0.0) ? std::min(0.0, fs) : 0.0;    // compression only

    const double fbond = -fs * rinv;
    if (newton_bond || i1 < nlocal) {
      double *__restrict const f1 = ff + 3 * i1;
      f1[0] += delx * fbond;
      f1[1] += dely * fbond;
      f1[2] += delz * fbond;
    }
    if (newton_bond || i2 < nlocal) {
      double *__restrict const f2 = ff + 3 * i2;
      f2[0] -= delx * fbond;
      f2[1] -= dely * fbond;
      f2[2] -= delz * fbond;
    }
    if (evflag) {
      const double ebond = (intact || dr < 0.0) ? 0.5 * kk[type] * dr * dr : 0.0;
      ev_tally(i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz);
    }
  }
}

void BondIceBrittle::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  memory->create(k, np1, "bond:k");
  memory->create(b, np1, "bond:b");
  memory->create(ft, np1, "bond:ft");
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
}

/* bond_coeff T k b Ft */

void BondIceBrittle::coeff(int narg, char **arg)
{
  bad_count(narg, 4, "bond_coeff T k b Ft");
  if (!allocated) allocate();
  int ilo, ihi;
  check_type_range(arg[0], ilo, ihi);
  const double k_one = parse_nonneg("k", arg[1]);
  const double b_one = parse_nonneg("b", arg[2]);
  const double ft_one = parse_strength(arg[3]);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    k[i] = k_one;
    b[i] = b_one;
    ft[i] = ft_one;
    setflag[i] = 1;
    count++;
  }
  if (count == 0) error->all(FLERR, "Bond_coeff {}: no bond type matches '{}'", style_name, arg[0]);
}

void BondIceBrittle::init_style()
{
  needs_ghost_velocity = false;
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && b[i] > 0.0) needs_ghost_velocity = true;
  IceBondBase::init_style();
}

void BondIceBrittle::write_restart(FILE *fp)
{
  fwrite(&k[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&b[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&ft[1], sizeof(double), atom->nbondtypes, fp);
}

void BondIceBrittle::read_restart(FILE *fp)
{
  allocate();
  if (comm->me == 0) {
    utils::sfread(FLERR, &k[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    utils::sfread(FLERR, &b[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    utils::sfread(FLERR, &ft[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
  }
  MPI_Bcast(&k[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  MPI_Bcast(&b[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  MPI_Bcast(&ft[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= atom->nbondtypes; i++) setflag[i] = 1;
}

void BondIceBrittle::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) {
    if (std::isinf(ft[i]))
      fprintf(fp, "%d %.15g %.15g inf\n", i, k[i], b[i]);
    else
      fprintf(fp, "%d %.15g %.15g %.15g\n", i, k[i], b[i], ft[i]);
  }
}

/* ----------------------------------------------------------------------
   force and energy of the bond between atoms i and j; the dashpot uses the
   atoms' current velocities. Never changes the bond's state.
------------------------------------------------------------------------- */

double BondIceBrittle::single(int type, double rsq, int i, int j, double &fforce)
{
  fforce = 0.0;
  if (type <= 0) return 0.0;
  const double r = sqrt(rsq);
  const double *s = bond_state(i, j);
  if (!s || s[State::STATUS] == State::UNSET) return 0.0;    // not seen yet: at rest

  const double dr = r - s[State::R0];
  double **x = atom->x;
  double **v = atom->v;
  double rdot = 0.0;
  if (r > 0.0)
    rdot = ((x[i][0] - x[j][0]) * (v[i][0] - v[j][0]) + (x[i][1] - x[j][1]) * (v[i][1] - v[j][1]) +
            (x[i][2] - x[j][2]) * (v[i][2] - v[j][2])) / r;
  double fs = k[type] * dr + b[type] * rdot;
  const bool intact = s[State::STATUS] == State::INTACT;
  if (!intact) fs = (dr < 0.0) ? std::min(0.0, fs) : 0.0;
  fforce = (r > 0.0) ? -fs / r : 0.0;
  return (intact || dr < 0.0) ? 0.5 * k[type] * dr * dr : 0.0;
}

void *BondIceBrittle::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "k") == 0) return (void *) k;
  if (strcmp(str, "b") == 0) return (void *) b;
  if (strcmp(str, "Ft") == 0) return (void *) ft;
  return nullptr;
}
