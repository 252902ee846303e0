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

#include "comm.h"
#include "error.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

using Store = FixIceBondState;

namespace {

// the values the element keeps per bond (declared in the constructor, in this order):
// DV the viscous elongation at the end of the last step computed, DV_OLD at its start,
// RATE the dashpot's rate^(1/n) in it, RATE_OLD the one its solve started from, so
// that a repeated solve of a step is bit-identical; in the stored values of a bond
// they start at Store::OWN, in store->values_list() at 0
enum { DV = 0, DV_OLD = 1, RATE = 2, RATE_OLD = 3, NVISC = 4 };

// The force law. newstep: a new step (else the same step again, from the same start);
// tally: a compute ice/energy wants the dissipated energy of this step.
struct MaxwellGlenLaw {
  static constexpr bool VELOCITY = false;
  static constexpr bool CENTRAL = true;
  const BondIceViscoelastic::TypeCoeff *coeff;
  const IceLattice::MaxwellGlen *glen;
  const double *r0;
  const unsigned char *status;
  double *visc;    // DV, DV_OLD, RATE, RATE_OLD per entry
  Store *store;
  bool newstep, tally, tally_break;
  const double *ft_factor;    // per-bond factors of Ft (fix ice/field), or nullptr

  ICE_LAW_INLINE double force(const IceLattice::BondView &bond, double &energy) const
  {
    const int n = bond.n, type = bond.type;
    const BondIceViscoelastic::TypeCoeff &c = coeff[type];
    const double delta = bond.r - r0[n];    // elongation: spring plus dashpot
    double *const h = visc + NVISC * n;
    double f;    // tension positive
    if (status[n] == Store::INTACT) {
      // spring = dashpot at the end of the step: the implicit Maxwell-Glen step, one
      // Newton step from the last step's rate, the general solver where that is not
      // accurate to tol; a repeated solve of a step starts from the same values
      const double dv_old = newstep ? h[DV] : h[DV_OLD];
      const double w_old = newstep ? h[RATE] : h[RATE_OLD];
      const IceLattice::MaxwellGlen &g = glen[type];
      IceLattice::MaxwellStep step;
      if (!g.step_warm(delta, dv_old, w_old, step)) step = g.step_cold(delta, dv_old, w_old);
      f = step.force;
      h[DV] = step.dv;
      h[DV_OLD] = dv_old;
      h[RATE] = step.w;
      h[RATE_OLD] = w_old;
      // the dashpot's work in this step: its force times its elongation
      if (tally) store->accumulate(n, Store::E_DAMP, f * (step.dv - dv_old));
      if (f > c.ft * (ft_factor ? ft_factor[n] : 1.0)) {    // breaks at the end of the step: its spring lets go
        store->set(n, Store::STATUS, Store::BROKEN);
        if (tally_break) store->accumulate(n, Store::E_BREAK, f * f * c.half_kinv);
        f = 0.0;
      }
    } else {
      // broken: the spring alone, on its own elongation (delta_v frozen), compression only
      const double e = delta - h[DV];
      f = (e < 0.0) ? c.k * e : 0.0;
    }
    energy = f * f * c.half_kinv;    // stored in the spring, f^2/(2k)
    return f;
  }
};

}    // namespace

BondIceViscoelastic::BondIceViscoelastic(LAMMPS *lmp) :
    IceBondBase(lmp, "ice/viscoelastic", {"delta_v", "delta_v_old", "rate_w", "rate_w_old"}),
    tol(IceLattice::MaxwellGlen::TOL_DEFAULT)
{
  using Args = IceLattice::ArgParser;
  declare_coeffs({{"k", &k, Args::POSITIVE, false},
                  {"B", &B, Args::POSITIVE, false},
                  {"n", &nexp, Args::POSITIVE, false},
                  {"Ft", &ft, Args::NONNEG, true}});
  check_stretch = true;    // of the spring alone: creep does not trip it
  stretch_has_creep = true;
  // the implicit step is set up per bond type: no per-bond factor of k
  applies_factor[Store::FACTOR_K] = false;
}

void BondIceViscoelastic::compute_bonds()
{
  // a new step starts from the viscous elongation at the end of the previous one; a
  // second call for the same step (the setup of a following run, or after
  // read_restart) starts again from the same values
  bool newstep;
  const double dt = step_dt(newstep);
  glen.clear();
  glen.emplace_back(1.0, 1.0, 3.0, 0.0);    // type 0: unused
  for (int i = 1; i <= atom->nbondtypes; i++) glen.emplace_back(k[i], B[i], nexp[i], dt, tol);
  coeffs.resize(atom->nbondtypes + 1);
  for (int i = 1; i <= atom->nbondtypes; i++) coeffs[i] = {k[i], ft[i], 0.5 / k[i]};

  const MaxwellGlenLaw law{coeffs.data(), glen.data(), store->r0_list(), store->status_list(),
                           store->values_list(), store, newstep, tally_energy() && newstep,
                           tally_energy(), store->ft_factor_list()};
  bond_loop(law);
}

/* bond_style ice/viscoelastic [tol T] [handover F] */

bool BondIceViscoelastic::parse_keyword(const char *name, const char *value)
{
  if (strcmp(name, "tol") != 0) return false;
  const double t = IceLattice::ArgParser(lmp, "Bond_style ice/viscoelastic").number("tol", value);
  if (!(t >= 1e-15 && t <= 1e-3))
    error->all(FLERR, "Bond_style ice/viscoelastic: tol must be between 1e-15 and 1e-3, got {}", value);
  tol = t;
  return true;
}

void BondIceViscoelastic::write_style_settings(FILE *fp)
{
  fwrite(&tol, sizeof(double), 1, fp);
  write_step(fp);
}

void BondIceViscoelastic::read_style_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &tol, sizeof(double), 1, fp, nullptr, error);
  MPI_Bcast(&tol, 1, MPI_DOUBLE, 0, world);
  read_step(fp);
}

// the spring's force at the end of the last step, from the stored viscous elongation
double BondIceViscoelastic::single_force(int type, double r, double /*rdot*/, const double *s, double &energy) const
{
  const double e = r - s[Store::R0] - s[Store::OWN + DV];    // the spring's elongation
  double fs = k[type] * e;
  if (s[Store::STATUS] != Store::INTACT && e >= 0.0) fs = 0.0;    // broken: compression only
  energy = 0.5 * fs * fs / k[type];
  return fs;
}
