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

BondIceBrittle::BondIceBrittle(LAMMPS *lmp) : IceBondBase(lmp), k(nullptr), b(nullptr), ft(nullptr), break_spring(0), tally_dt(-1.0)
{
  style_name = "ice/brittle";
  nvalues_needed = NVALUES_BRITTLE;    // r0 and status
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

namespace {

// which bond types have a dashpot: the force loop is compiled for each case
enum { DASHPOT_NONE = 0, DASHPOT_ALL = 1, DASHPOT_SOME = 2 };

// The x and y components of a per-atom 3-vector as one pair, for packed
// (SSE2, NEON) arithmetic; z goes alone. The pair does the same IEEE operations,
// in the same order, as the components one by one.
#if defined(__GNUC__)
typedef double XYPair __attribute__((vector_size(2 * sizeof(double))));
#else
struct XYPair {
  double v[2];
  double operator[](int i) const { return v[i]; }
};
inline XYPair operator+(const XYPair &a, const XYPair &b) { return {{a.v[0] + b.v[0], a.v[1] + b.v[1]}}; }
inline XYPair operator-(const XYPair &a, const XYPair &b) { return {{a.v[0] - b.v[0], a.v[1] - b.v[1]}}; }
inline XYPair operator*(const XYPair &a, const XYPair &b) { return {{a.v[0] * b.v[0], a.v[1] * b.v[1]}}; }
inline XYPair operator*(const XYPair &a, double s) { return {{a.v[0] * s, a.v[1] * s}}; }
#endif
inline XYPair load_xy(const double *p)
{
  XYPair a;
  memcpy(&a, p, sizeof(XYPair));
  return a;
}
inline void store_xy(double *p, const XYPair &a)
{
  memcpy(p, &a, sizeof(XYPair));
}

}    // namespace

void BondIceBrittle::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (neighbor->nbondlist == 0) return;

  // the constants of each bond type side by side; taken afresh in every call,
  // since fix adapt may change k and b (extract()) during a run
  const int ntypes = atom->nbondtypes;
  coeffs.resize(ntypes + 1);
  int ndashpot = 0;
  for (int i = 1; i <= ntypes; i++) {
    coeffs[i] = {k[i], b[i], ft[i], break_spring ? 0.0 : b[i]};
    if (b[i] != 0.0) ndashpot++;
  }
  const int dashpot = (ndashpot == 0) ? DASHPOT_NONE : (ndashpot == ntypes) ? DASHPOT_ALL : DASHPOT_SOME;

  // dissipated energy is tallied only while a compute ice/energy exists, once per step
  bool newstep;
  const double dt = step_dt(newstep);
  tally_dt = (tally_energy && newstep) ? dt : -1.0;

  if (tally_dt >= 0.0)
    eval_newton<1>(dashpot);
  else
    eval_newton<0>(dashpot);
}

// one copy of the force loop per combination of the run's options, as LAMMPS's
// OPT styles do: a scene pays only for what it uses
template <int TALLY> void BondIceBrittle::eval_newton(int dashpot)
{
  if (evflag) {
    if (force->newton_bond) eval_dashpot<1, 1, TALLY>(dashpot);
    else eval_dashpot<1, 0, TALLY>(dashpot);
  } else {
    if (force->newton_bond) eval_dashpot<0, 1, TALLY>(dashpot);
    else eval_dashpot<0, 0, TALLY>(dashpot);
  }
}

template <int EVFLAG, int NEWTON_BOND, int TALLY> void BondIceBrittle::eval_dashpot(int dashpot)
{
  if (dashpot == DASHPOT_ALL) eval<EVFLAG, NEWTON_BOND, DASHPOT_ALL, TALLY>();
  else if (dashpot == DASHPOT_SOME) eval<EVFLAG, NEWTON_BOND, DASHPOT_SOME, TALLY>();
  else eval<EVFLAG, NEWTON_BOND, DASHPOT_NONE, TALLY>();
}

template <int EVFLAG, int NEWTON_BOND, int DASHPOT, int TALLY> void BondIceBrittle::eval()
{
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  // LAMMPS allocates its per-atom and bond-list arrays contiguously: index them
  // from the first row (x[i][d] == xx[3*i+d]), which saves a pointer load per access
  const double *__restrict const xx = atom->x[0];
  const double *__restrict const vv = atom->v[0];
  double *__restrict const ff = atom->f[0];
  const int *__restrict const bondlist = neighbor->bondlist[0];
  const TypeCoeff *__restrict const coeff = coeffs.data();
  const double *__restrict const r0 = state->r0_list();
  const unsigned char *const status = state->status_list();    // set() writes it
  const bool handover = state->handover;
  const int *const atype = atom->type;

  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[3 * n];
    const int i2 = bondlist[3 * n + 1];
    const int type = bondlist[3 * n + 2];
    if (type <= 0) continue;    // bond turned off by another command
    const TypeCoeff &c = coeff[type];

    // x1 - x2: x and y as one pair, z alone
    const double *const x1 = xx + 3 * i1;
    const double *const x2 = xx + 3 * i2;
    const XYPair delxy = load_xy(x1) - load_xy(x2);
    const double delx = delxy[0], dely = delxy[1];
    const double delz = x1[2] - x2[2];
    const XYPair sqxy = delxy * delxy;
    const double rsq = sqxy[0] + sqxy[1] + delz * delz;
    const double r = sqrt(rsq);
    // 1/r as r/r^2: the division runs beside the square root, not after it;
    // coincident nodes (closer than 1e-150: 1/r^2 would overflow): no direction, no force
    const double rinv = (rsq > 1e-300) ? r * (1.0 / rsq) : 0.0;

    const double dr = r - r0[n];

    // spring plus dashpot, tension positive; dr/dt = (x1 - x2).(v1 - v2) / r;
    // fbreak: the force the breaking test compares with Ft (without the dashpot
    // with break spring, b_break = 0)
    double fs = c.k * dr;
    double fbreak = fs;
    double rdot = 0.0;
    if (DASHPOT == DASHPOT_ALL || (DASHPOT == DASHPOT_SOME && c.b != 0.0)) {
      const double *const v1 = vv + 3 * i1;
      const double *const v2 = vv + 3 * i2;
      const XYPair dotxy = delxy * (load_xy(v1) - load_xy(v2));
      rdot = rinv * (dotxy[0] + dotxy[1] + delz * (v1[2] - v2[2]));
      fs += c.b * rdot;
      fbreak += c.b_break * rdot;
    }

    bool intact = status[n] == State::INTACT;
    if (intact && fbreak > c.ft) {
      state->set(n, State::STATUS, State::BROKEN);
      intact = false;
      // the spring's energy in tension is released
      if (TALLY && dr > 0.0) state->add_energy(n, State::E_BREAK, 0.5 * c.k * dr * dr);
    }
    if (!intact) {
      fs = (dr < 0.0) ? std::min(0.0, fs) : 0.0;    // compression only
      // separated beyond reach: over to the contacts (pair ice/contact), for good
      if (handover && dr > 0.0) state->hand_over(n, r * r, atype[i1], atype[i2]);
    }
    if (TALLY) tally_dissipation(n, c, intact, dr, rdot, fs);

    // tension pulls the atoms together: f1 = -fs (x1 - x2) / r = -f2
    const double fsr = fs * rinv;
    const XYPair fxy = delxy * fsr;
    const double fz = delz * fsr;
    if (NEWTON_BOND || i1 < nlocal) {
      double *const f1 = ff + 3 * i1;
      store_xy(f1, load_xy(f1) - fxy);
      f1[2] -= fz;
    }
    if (NEWTON_BOND || i2 < nlocal) {
      double *const f2 = ff + 3 * i2;
      store_xy(f2, load_xy(f2) + fxy);
      f2[2] += fz;
    }
    if (EVFLAG) {
      const double ebond = (intact || dr < 0.0) ? 0.5 * c.k * dr * dr : 0.0;
      ev_tally(i1, i2, nlocal, NEWTON_BOND, ebond, -fsr, delx, dely, delz);
    }
  }
}

/* ----------------------------------------------------------------------
   energy dissipated by bond-list entry n in this step (compute ice/energy):
   by the dashpot, b (dr/dt)^2 dt, while it acts; by a broken element that
   lets go of its compressed spring (force clipped to 0 while it opens),
   the spring energy it loses, -k dr dr/dt dt
------------------------------------------------------------------------- */

void BondIceBrittle::tally_dissipation(int n, const TypeCoeff &c, bool intact, double dr, double rdot,
                                       double fs)
{
  double e = 0.0;
  if (intact || (dr < 0.0 && fs < 0.0))
    e = c.b * rdot * rdot * tally_dt;
  else if (dr < 0.0)
    e = -c.k * dr * rdot * tally_dt;
  if (e != 0.0) state->add_energy(n, State::E_DAMP, e);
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

/* bond_style ice/brittle [break total|spring] [handover F] */

bool BondIceBrittle::parse_keyword(const char *name, const char *value)
{
  if (strcmp(name, "break") != 0) return false;
  if (strcmp(value, "total") == 0)
    break_spring = 0;
  else if (strcmp(value, "spring") == 0)
    break_spring = 1;
  else
    error->all(FLERR, "Bond_style ice/brittle: break must be total or spring, got '{}'", value);
  return true;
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
  state->check_blowup = 1;    // an elastic element stretched 10-fold means the run blew up
}

void BondIceBrittle::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  fwrite(&break_spring, sizeof(int), 1, fp);
  fwrite(&k[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&b[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&ft[1], sizeof(double), atom->nbondtypes, fp);
}

void BondIceBrittle::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  if (comm->me == 0) utils::sfread(FLERR, &break_spring, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&break_spring, 1, MPI_INT, 0, world);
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
