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
#include "memory.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

using Store = FixIceBondState;

namespace {

// the values the element keeps per bond-list entry (store->values_list())
enum { DV = Store::DELTA_V - Store::DELTA_V, DV_OLD = Store::DELTA_V_OLD - Store::DELTA_V,
       RATE = Store::RATE_W - Store::DELTA_V, RATE_OLD = Store::RATE_W_OLD - Store::DELTA_V, NVISC = 4 };

// The force law. newstep: a new step (else the same step again, from the same start);
// tally: a compute ice/energy wants the dissipated energy of this step.
struct MaxwellGlenLaw {
  static constexpr bool VELOCITY = false;
  const BondIceViscoelastic::TypeCoeff *coeff;
  const IceLattice::MaxwellGlen *glen;
  const double *r0;
  const unsigned char *status;
  double *visc;    // DV, DV_OLD, RATE, RATE_OLD per entry
  Store *store;
  bool newstep, tally, tally_break;
  const double *ft_factor;    // per-bond factors of Ft (fix ice/field), or nullptr

  ICE_LAW_INLINE double force(int n, int type, double r, double /*rdot*/, double &energy) const
  {
    const BondIceViscoelastic::TypeCoeff &c = coeff[type];
    const double delta = r - r0[n];    // elongation: spring plus dashpot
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
    IceBondBase(lmp, "ice/viscoelastic", Store::NVALUES_VISCOELASTIC), k(nullptr), B(nullptr),
    nexp(nullptr), ft(nullptr), tol(IceLattice::MaxwellGlen::TOL_DEFAULT)
{
  check_stretch = true;    // of the spring alone: creep does not trip it
  stretch_has_creep = true;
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
                           store->values_list(), store, newstep, tally_energy && newstep,
                           tally_energy != 0, store->ft_factor_list()};
  bond_loop(law);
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
  const double t = IceLattice::ArgParser(lmp, "Bond_style ice/viscoelastic").number("tol", value);
  if (!(t >= 1e-15 && t <= 1e-3))
    error->all(FLERR, "Bond_style ice/viscoelastic: tol must be between 1e-15 and 1e-3, got {}", value);
  tol = t;
  return true;
}

/* bond_coeff T k B n Ft */

void BondIceViscoelastic::coeff(int narg, char **arg)
{
  check_coeff_count(narg, 5, "bond_coeff T k B n Ft");
  if (!allocated) allocate();
  make_store();    // the box exists now
  int ilo, ihi;
  check_type_range(arg[0], ilo, ihi);
  const IceLattice::ArgParser args = coeff_parser();
  const double k_one = args.number("k", arg[1], args.POSITIVE);
  const double B_one = args.number("B", arg[2], args.POSITIVE);
  const double n_one = args.number("n", arg[3], args.POSITIVE);
  const double ft_one = args.number_or_inf("Ft", arg[4]);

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
  const double *s = bond_values(i, j);
  if (!s || s[Store::STATUS] == Store::UNSET) return 0.0;
  const double delta = r - s[Store::R0];
  const double e = delta - s[Store::DELTA_V];    // the spring's elongation
  double fs = k[type] * e;
  if (s[Store::STATUS] != Store::INTACT && e >= 0.0) fs = 0.0;    // broken: compression only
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
