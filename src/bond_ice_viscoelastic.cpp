/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Visco-elastic normal element of Sayed & Timco (1998): a linear spring k
   in series with a Glen's-law dashpot F = B (d delta_v/dt)^(1/n). Each step
   the viscous part delta_v of the elongation r - r0 is advanced implicitly
   (ice_glen_solver.h), so that spring and dashpot carry the same force at
   the end of the step: stable for every dt, k and B. The element breaks in
   the step in which its force exceeds Ft; broken, it acts like a broken
   brittle element with its spring alone: F = min(0, k (r - r0 - delta_v))
   with delta_v frozen at breaking (the creep it had stays).
------------------------------------------------------------------------- */

#include "bond_ice_viscoelastic.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_ice_bond_state.h"
#include "force.h"
#include "ice_glen_solver.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

using State = FixIceBondState;

BondIceViscoelastic::BondIceViscoelastic(LAMMPS *lmp) :
    IceBondBase(lmp), k(nullptr), B(nullptr), nexp(nullptr), ft(nullptr),
    tol(IceLattice::MaxwellGlen::TOL_DEFAULT)
{
  style_name = "ice/viscoelastic";
  writedata = 1;
}

BondIceViscoelastic::~BondIceViscoelastic()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(k);
    memory->destroy(B);
    memory->destroy(nexp);
    memory->destroy(ft);
  }
}

void BondIceViscoelastic::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (neighbor->nbondlist == 0) return;

  // a new step starts from the viscous elongation at the end of the previous
  // one; a second call for the same step (the setup of a following run, or
  // after read_restart) starts again from the same value
  bool newstep;
  const double dt = step_dt(newstep);
  const bool tally = tally_energy && newstep;
  glen.clear();
  glen.emplace_back(1.0, 1.0, 3.0, 0.0);    // type 0: unused
  for (int i = 1; i <= atom->nbondtypes; i++) glen.emplace_back(k[i], B[i], nexp[i], dt, tol);
  coeffs.resize(atom->nbondtypes + 1);
  for (int i = 1; i <= atom->nbondtypes; i++) coeffs[i] = {k[i], ft[i], 0.5 / k[i]};

  // one copy of the force loop per combination of the run's options
  if (evflag) {
    if (force->newton_bond) eval<1, 1>(newstep, tally);
    else eval<1, 0>(newstep, tally);
  } else {
    if (force->newton_bond) eval<0, 1>(newstep, tally);
    else eval<0, 0>(newstep, tally);
  }
}

template <int EVFLAG, int NEWTON_BOND> void BondIceViscoelastic::eval(bool newstep, bool tally)
{
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  // flat views of LAMMPS's contiguous per-atom and bond-list arrays (x[i][d] == xx[3*i+d])
  const double *__restrict const xx = atom->x[0];
  double *__restrict const ff = atom->f[0];
  const int *__restrict const bondlist = neighbor->bondlist[0];
  const double *__restrict const r0 = state->r0_list();
  const unsigned char *const status = state->status_list();    // set() writes it
  // the bond's viscous elongation now and at the start of the step, the dashpot's
  // rate^(1/n) in the step and the one it was solved from: hot[4n] ... hot[4n+3]
  // (contiguous per bond)
  static_assert(State::NHOT == 4 && State::DELTA_V_OLD == State::DELTA_V + 1 &&
                    State::RATE_W == State::DELTA_V + 2 && State::RATE_W_OLD == State::DELTA_V + 3,
                "the layout of the per-bond viscous values");
  double *__restrict const hot = state->hot_list();
  const IceLattice::MaxwellGlen *__restrict const glen_t = glen.data();
  const TypeCoeff *__restrict const coeff = coeffs.data();
  const bool handover = state->handover;
  const int *const atype = atom->type;

  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[3 * n];
    const int i2 = bondlist[3 * n + 1];
    const int type = bondlist[3 * n + 2];
    if (type <= 0) continue;    // bond turned off by another command
    const TypeCoeff &c = coeff[type];

    const double *const x1 = xx + 3 * i1;
    const double *const x2 = xx + 3 * i2;
    const double delx = x1[0] - x2[0];
    const double dely = x1[1] - x2[1];
    const double delz = x1[2] - x2[2];
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double r = sqrt(rsq);
    // 1/r as r/r^2: the division runs beside the square root, not after it;
    // coincident nodes (closer than 1e-150: 1/r^2 would overflow): no direction, no force
    const double rinv = (rsq > 1e-300) ? r * (1.0 / rsq) : 0.0;
    const double delta = r - r0[n];    // elongation: spring plus dashpot
    // [0] delta_v, [1] delta_v at the step's start, [2] rate, [3] the rate solved from
    double *const h = hot + State::NHOT * n;

    double fs;    // tension positive
    if (status[n] == State::INTACT) {
      // spring = dashpot at the end of the step: the implicit Maxwell-Glen step
      // a repeated solve of a step starts from the same values as the first
      const double dv_old = newstep ? h[0] : h[1];
      const double w_old = newstep ? h[2] : h[3];
      // (one Newton step from the last step's rate; the general solver where
      // that is not accurate to tol)
      const IceLattice::MaxwellGlen &g = glen_t[type];
      IceLattice::MaxwellStep step;
      if (!g.step_warm(delta, dv_old, w_old, step)) step = g.step_cold(delta, dv_old, w_old);
      fs = step.force;
      h[0] = step.dv;
      h[1] = dv_old;
      h[2] = step.w;
      h[3] = w_old;
      // the dashpot's work in this step: its force times its elongation
      if (tally) state->add_energy(n, State::E_DAMP, fs * (step.dv - dv_old));
      if (fs > c.ft) {    // breaks at the end of the step: its spring lets go
        state->set(n, State::STATUS, State::BROKEN);
        if (tally_energy) state->add_energy(n, State::E_BREAK, fs * fs * c.half_kinv);
        fs = 0.0;    // broken, in tension
      }
    } else {
      // broken: the spring alone, on its own elongation (delta_v frozen), compression only
      const double e = delta - h[0];
      fs = (e < 0.0) ? c.k * e : 0.0;
      // separated beyond reach: over to the contacts (pair ice/contact), for good
      if (handover && e >= 0.0) state->hand_over(n, r * r, atype[i1], atype[i2]);
    }

    const double fbond = -fs * rinv;
    if (NEWTON_BOND || i1 < nlocal) {
      double *const f1 = ff + 3 * i1;
      f1[0] += delx * fbond;
      f1[1] += dely * fbond;
      f1[2] += delz * fbond;
    }
    if (NEWTON_BOND || i2 < nlocal) {
      double *const f2 = ff + 3 * i2;
      f2[0] -= delx * fbond;
      f2[1] -= dely * fbond;
      f2[2] -= delz * fbond;
    }
    // energy stored in the spring, fs^2/(2k)
    if (EVFLAG) ev_tally(i1, i2, nlocal, NEWTON_BOND, fs * fs * c.half_kinv, fbond, delx, dely, delz);
  }
}

void BondIceViscoelastic::init_style()
{
  IceBondBase::init_style();
  state->check_blowup = 0;    // creep may take an element far beyond its rest length
  state->cache_viscous = 1;   // delta_v and its rate per bond-list entry, contiguous
}

void BondIceViscoelastic::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  memory->create(k, np1, "bond:k");
  memory->create(B, np1, "bond:B");
  memory->create(nexp, np1, "bond:n");
  memory->create(ft, np1, "bond:ft");
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
}

/* bond_style ice/viscoelastic [tol T] [handover F] */

bool BondIceViscoelastic::parse_keyword(const char *name, const char *value)
{
  if (strcmp(name, "tol") != 0) return false;
  const double t = utils::numeric(FLERR, value, false, lmp);
  if (!(t >= 1e-15 && t <= 1e-3))
    error->all(FLERR, "Bond_style ice/viscoelastic: tol must be between 1e-15 and 1e-3, got {}", value);
  tol = t;
  return true;
}

/* bond_coeff T k B n Ft */

void BondIceViscoelastic::coeff(int narg, char **arg)
{
  bad_count(narg, 5, "bond_coeff T k B n Ft");
  if (!allocated) allocate();
  int ilo, ihi;
  check_type_range(arg[0], ilo, ihi);
  const double k_one = parse_positive("k", arg[1]);
  const double B_one = parse_positive("B", arg[2]);
  const double n_one = parse_positive("n", arg[3]);
  const double ft_one = parse_strength(arg[4]);

  for (int i = ilo; i <= ihi; i++) {
    k[i] = k_one;
    B[i] = B_one;
    nexp[i] = n_one;
    ft[i] = ft_one;
    setflag[i] = 1;
  }
}

void BondIceViscoelastic::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  fwrite(&tol, sizeof(double), 1, fp);
  write_step(fp);
  fwrite(&k[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&B[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&nexp[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&ft[1], sizeof(double), atom->nbondtypes, fp);
}

void BondIceViscoelastic::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  if (comm->me == 0) utils::sfread(FLERR, &tol, sizeof(double), 1, fp, nullptr, error);
  MPI_Bcast(&tol, 1, MPI_DOUBLE, 0, world);
  read_step(fp);
  allocate();
  double *arrays[4] = {k, B, nexp, ft};
  for (auto a : arrays) {
    if (comm->me == 0) utils::sfread(FLERR, &a[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    MPI_Bcast(&a[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  }
  for (int i = 1; i <= atom->nbondtypes; i++) setflag[i] = 1;
}

void BondIceViscoelastic::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) {
    if (std::isinf(ft[i]))
      fprintf(fp, "%d %.15g %.15g %.15g inf\n", i, k[i], B[i], nexp[i]);
    else
      fprintf(fp, "%d %.15g %.15g %.15g %.15g\n", i, k[i], B[i], nexp[i], ft[i]);
  }
}

/* ----------------------------------------------------------------------
   force and energy of the bond i-j with its stored viscous elongation (the
   spring's force at the end of the last step); never changes the state
------------------------------------------------------------------------- */

double BondIceViscoelastic::single(int type, double rsq, int i, int j, double &fforce)
{
  fforce = 0.0;
  if (type <= 0) return 0.0;
  const double r = sqrt(rsq);
  const double *s = bond_state(i, j);
  if (!s || s[State::STATUS] == State::UNSET) return 0.0;
  const double delta = r - s[State::R0];
  const double e = delta - s[State::DELTA_V];    // the spring's elongation
  double fs = k[type] * e;
  if (s[State::STATUS] != State::INTACT && e >= 0.0) fs = 0.0;    // broken: compression only
  fforce = (r > 0.0) ? -fs / r : 0.0;
  return 0.5 * fs * fs / k[type];
}

void *BondIceViscoelastic::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "k") == 0) return (void *) k;
  if (strcmp(str, "B") == 0) return (void *) B;
  if (strcmp(str, "n") == 0) return (void *) nexp;
  if (strcmp(str, "Ft") == 0) return (void *) ft;
  return nullptr;
}
