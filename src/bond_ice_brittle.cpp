/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Brittle normal element of Sayed & Timco (1998): a linear spring k and a
   dashpot b in parallel, F = k (r - r0) + b dr/dt (tension positive). The
   element breaks in the step in which F exceeds its strength Ft; a broken
   element transmits compression only, while r < r0.
------------------------------------------------------------------------- */

#include "bond_ice_brittle.h"

#include "comm.h"
#include "error.h"
#include "memory.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

using Store = FixIceBondState;

namespace {

// The force law. DASHPOT: some bond type has b > 0; TALLY: a compute ice/energy
// wants the dissipated energy of this step (dt); FIELD: per-bond factors of Ft and k
// (fix ice/field).
template <bool DASHPOT, bool TALLY, bool FIELD> struct BrittleLaw {
  static constexpr bool VELOCITY = DASHPOT;
  const BondIceBrittle::TypeCoeff *coeff;
  const double *r0;
  const unsigned char *status;
  Store *store;
  double dt;
  const double *ft_factor, *k_factor;

  ICE_LAW_INLINE double force(int n, int type, double r, double rdot, double &energy) const
  {
    BondIceBrittle::TypeCoeff c = coeff[type];
    if (FIELD) {
      c.k *= k_factor[n];
      c.ft *= ft_factor[n];
    }
    const double dr = r - r0[n];
    // spring plus dashpot; fbreak: what the breaking test compares with Ft
    double f = c.k * dr;
    double fbreak = f;
    if (DASHPOT) {
      f += c.b * rdot;
      fbreak += c.b_break * rdot;
    }
    bool intact = status[n] == Store::INTACT;
    if (intact && fbreak > c.ft) {
      store->set(n, Store::STATUS, Store::BROKEN);
      intact = false;
      // the spring's energy in tension is released
      if (TALLY && dr > 0.0) store->accumulate(n, Store::E_BREAK, 0.5 * c.k * dr * dr);
    }
    if (!intact) f = (dr < 0.0) ? std::min(0.0, f) : 0.0;    // compression only
    if (TALLY) {
      // dissipated in this step: by the dashpot, b (dr/dt)^2 dt, while it acts; by a
      // broken element that lets go of its compressed spring (force clipped to 0
      // while it opens), the spring energy it loses, -k dr dr/dt dt
      double e = 0.0;
      if (intact || (dr < 0.0 && f < 0.0))
        e = c.b * rdot * rdot * dt;
      else if (dr < 0.0)
        e = -c.k * dr * rdot * dt;
      if (e != 0.0) store->accumulate(n, Store::E_DAMP, e);
    }
    energy = (intact || dr < 0.0) ? 0.5 * c.k * dr * dr : 0.0;
    return f;
  }
};

}    // namespace

BondIceBrittle::BondIceBrittle(LAMMPS *lmp) :
    IceBondBase(lmp, "ice/brittle", Store::NVALUES_BRITTLE), k(nullptr), b(nullptr), ft(nullptr),
    break_spring(0)
{
  writedata = 1;
  check_stretch = true;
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
  if (neighbor->nbondlist == 0) return;

  // taken afresh in every call: fix adapt may change k and b (extract()) during a run
  const int ntypes = atom->nbondtypes;
  coeffs.resize(ntypes + 1);
  bool dashpot = false;
  for (int i = 1; i <= ntypes; i++) {
    coeffs[i] = {k[i], b[i], ft[i], break_spring ? 0.0 : b[i]};
    if (b[i] != 0.0) dashpot = true;
  }
  // dissipated energy is tallied only while a compute ice/energy exists, once per step
  bool newstep;
  const double dt = step_dt(newstep);
  const bool tally = tally_energy && newstep;

  if (store->has_factors()) {
    if (dashpot) {
      if (tally) compute_law<true, true, true>(dt);
      else compute_law<true, false, true>(dt);
    } else {
      if (tally) compute_law<false, true, true>(dt);
      else compute_law<false, false, true>(dt);
    }
  } else {
    if (dashpot) {
      if (tally) compute_law<true, true, false>(dt);
      else compute_law<true, false, false>(dt);
    } else {
      if (tally) compute_law<false, true, false>(dt);
      else compute_law<false, false, false>(dt);
    }
  }
}

template <bool DASHPOT, bool TALLY, bool FIELD> void BondIceBrittle::compute_law(double dt)
{
  const BrittleLaw<DASHPOT, TALLY, FIELD> law{coeffs.data(), store->r0_list(), store->status_list(), store, dt,
                                               store->ft_factor_list(), store->k_factor_list()};
  bond_loop(law);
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
  check_coeff_count(narg, 4, "bond_coeff T k b Ft");
  if (!allocated) allocate();
  make_store();    // the box exists now
  int ilo, ihi;
  check_type_range(arg[0], ilo, ihi);
  const IceLattice::ArgParser args = coeff_parser();
  const double k_one = args.number("k", arg[1], args.NONNEG);
  const double b_one = args.number("b", arg[2], args.NONNEG);
  const double ft_one = args.number_or_inf("Ft", arg[3]);

  for (int i = ilo; i <= ihi; i++) {
    k[i] = k_one;
    b[i] = b_one;
    ft[i] = ft_one;
    setflag[i] = 1;
  }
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
  for (double *a : {k, b, ft}) {
    if (comm->me == 0) utils::sfread(FLERR, &a[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    MPI_Bcast(&a[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  }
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
  const double *s = bond_values(i, j);
  if (!s || s[Store::STATUS] == Store::UNSET) return 0.0;    // not seen yet: at rest

  const double dr = r - s[Store::R0];
  double **x = atom->x;
  double **v = atom->v;
  double rdot = 0.0;
  if (r > 0.0)
    rdot = ((x[i][0] - x[j][0]) * (v[i][0] - v[j][0]) + (x[i][1] - x[j][1]) * (v[i][1] - v[j][1]) +
            (x[i][2] - x[j][2]) * (v[i][2] - v[j][2])) / r;
  // the bond's own spring constant (fix ice/field), else its type's
  double kb = k[type];
  if (store->has_factors() && s[store->factor_index(Store::FACTOR_K)] != 0.0)
    kb *= s[store->factor_index(Store::FACTOR_K)];
  double fs = kb * dr + b[type] * rdot;
  const bool intact = s[Store::STATUS] == Store::INTACT;
  if (!intact) fs = (dr < 0.0) ? std::min(0.0, fs) : 0.0;
  fforce = (r > 0.0) ? -fs / r : 0.0;
  return (intact || dr < 0.0) ? 0.5 * kb * dr * dr : 0.0;
}

void *BondIceBrittle::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "k") == 0) return (void *) k;
  if (strcmp(str, "b") == 0) return (void *) b;
  if (strcmp(str, "Ft") == 0) return (void *) ft;
  return nullptr;
}
