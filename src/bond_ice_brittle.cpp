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
  static constexpr bool CENTRAL = true;
  const BondIceBrittle::TypeCoeff *coeff;
  const double *r0;
  const unsigned char *status;
  Store *store;
  double dt;
  const double *ft_factor, *k_factor;
  bool spring_only;    // break spring: the breaking test takes the spring's force alone

  ICE_LAW_INLINE double force(const IceLattice::BondView &bond, double &energy) const
  {
    const int n = bond.n;
    const double rdot = bond.rdot;
    const auto c = IceLattice::with_factors<FIELD>(coeff[bond.type], n, k_factor, ft_factor);
    const double dr = bond.r - r0[n];
    const double spring = c.k * dr;
    double f = DASHPOT ? spring + c.b * rdot : spring;
    // what the breaking test compares with Ft
    const double fbreak = spring_only ? spring : f;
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
    IceBondBase(lmp, "ice/brittle"), break_spring(0)
{
  using Args = IceLattice::ArgParser;
  declare_coeffs({{"k", &k, Args::NONNEG, false}, {"b", &b, Args::NONNEG, false}, {"Ft", &ft, Args::NONNEG, true}});
  check_stretch = true;
}

void BondIceBrittle::compute_bonds()
{
  // taken afresh in every call: fix adapt may change k and b (extract()) during a run
  const int ntypes = atom->nbondtypes;
  coeffs.resize(ntypes + 1);
  for (int i = 1; i <= ntypes; i++) coeffs[i] = {k[i], b[i], ft[i]};
  const bool dashpot = any_positive(b);
  // dissipated energy is tallied only while a compute ice/energy exists, once per step
  bool newstep;
  const double dt = step_dt(newstep);
  IceLattice::with_flags(
      [&](auto with_dashpot, auto tally, auto field) {
        const BrittleLaw<decltype(with_dashpot)::value, decltype(tally)::value, decltype(field)::value> law{
            coeffs.data(), store->r0_list(), store->status_list(), store, dt,
            store->ft_factor_list(), store->k_factor_list(), break_spring != 0};
        bond_loop(law);
      },
      dashpot, tally_energy() && newstep, store->has_factors());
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

void BondIceBrittle::init_style()
{
  needs_ghost_velocity = any_positive(b);
  IceBondBase::init_style();
}

void BondIceBrittle::write_style_settings(FILE *fp)
{
  fwrite(&break_spring, sizeof(int), 1, fp);
}

void BondIceBrittle::read_style_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &break_spring, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&break_spring, 1, MPI_INT, 0, world);
}

// the spring and dashpot of a bond; broken, compression only
double BondIceBrittle::single_force(int type, double r, double rdot, const double *s, double &energy) const
{
  const double dr = r - s[Store::R0];
  const double kb = k[type] * bond_factor(s, Store::FACTOR_K);
  double fs = kb * dr + b[type] * rdot;
  const bool intact = s[Store::STATUS] == Store::INTACT;
  if (!intact) fs = (dr < 0.0) ? std::min(0.0, fs) : 0.0;
  energy = (intact || dr < 0.0) ? 0.5 * kb * dr * dr : 0.0;
  return fs;
}
