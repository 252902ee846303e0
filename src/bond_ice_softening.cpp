/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Softening normal element: the brittle element of Sayed & Timco (1998)
   with a linear softening branch after its strength, so that breaking one
   element takes a prescribed work of fracture W (a material's fracture
   energy G_F times the element's share of a crack). Spring stretch
   u = r - r0, tension positive:
     u <= u_t = Ft / k:          F = k u                 (elastic)
     u_t < u < u_f = 2 W / Ft:   F = Ft (u_f - u) / (u_f - u_t)   (softening)
     u >= u_f:                   broken (compression only, as ice/brittle)
   Unloading and reloading from the largest stretch reached, u_max > u_t,
   follow the secant to the origin; in compression the full spring acts.
   The area under the curve up to u_f is W: W >= Ft^2 / (2 k), and
   W = Ft^2 / (2 k) is the brittle element (break on the spring force).
   A dashpot b acts in parallel while the element is not broken.
------------------------------------------------------------------------- */

#include "bond_ice_softening.h"

#include "comm.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

using Store = FixIceBondState;

namespace {

// Energy dissipated by an element whose largest stretch is u (u_t < u <= u_f): the
// area under the loading curve up to u minus the energy the secant would give back.
inline double damage_energy(double u, double ut, double uf, double ft)
{
  if (u <= ut) return 0.0;
  const double fu = ft * (uf - u) / (uf - ut);
  return 0.5 * ft * ut + 0.5 * (ft + fu) * (u - ut) - 0.5 * fu * u;
}

// The spring's force at stretch u below the end of the branch (u < u_f) for the largest
// stretch um reached so far: elastic, on the softening branch, or on the secant
inline double spring_force(double u, double um, double ut, double uf, double k, double ft)
{
  if (u > ut && u >= um) return ft * (uf - u) / (uf - ut);                // softening
  if (um > ut && u > 0.0) return ft * (uf - um) / ((uf - ut) * um) * u;    // secant
  return k * u;    // elastic, or a damaged element in compression: the full spring
}

// The force law. DASHPOT: some bond type has b > 0; TALLY: a compute ice/energy wants
// the dissipated energy of this step; FIELD: per-bond factors of Ft and k (fix ice/field;
// the ductility u_f / u_t stays the type's, so W scales as Ft^2 / k).
template <bool DASHPOT, bool TALLY, bool FIELD> struct SofteningLaw {
  static constexpr bool VELOCITY = DASHPOT;
  const BondIceSoftening::TypeCoeff *coeff;
  const double *r0;
  const unsigned char *status;
  double *umax;    // largest stretch reached, per bond-list entry
  Store *store;
  double dt;       // this step's (0 for a repeated step: no dashpot tally)
  bool tally_damage;
  const double *ft_factor, *k_factor;
  bigint *skipped;

  ICE_LAW_INLINE double force(int n, int type, double r, double rdot, double &energy) const
  {
    BondIceSoftening::TypeCoeff c = coeff[type];
    if (FIELD) {
      c.k *= k_factor[n];
      c.ft *= ft_factor[n];
    }
    const double u = r - r0[n];
    if (status[n] != Store::INTACT) {
      // broken: compression only, while the atoms are closer than r0
      double f = c.k * u;
      if (DASHPOT) f += c.b * rdot;
      f = (u < 0.0) ? std::min(0.0, f) : 0.0;
      if (TALLY && u < 0.0) store->accumulate(n, Store::E_DAMP, (f < 0.0) ? c.b * rdot * rdot * dt : -c.k * u * rdot * dt);
      energy = (u < 0.0) ? 0.5 * c.k * u * u : 0.0;
      return f;
    }

    const double ut = c.ft / c.k;    // Ft = inf: never softens
    const double uf = ut * c.ductility;
    const double um = umax[n];
    if (u > ut && u >= um && u >= uf) {
      // broken: what the element had not yet dissipated is released now; an element
      // that jumps from the elastic range over the whole branch releases its spring
      const double before = damage_energy(std::max(um, ut), ut, uf, c.ft);
      double released = 0.5 * c.ft * uf - before;
      if (um <= ut) {
        released = std::max(released, 0.5 * c.k * u * u);
        if (c.ductility > 1.0 + 1e-9) ++*skipped;
      }
      store->set(n, Store::STATUS, Store::BROKEN);
      if (tally_damage) store->accumulate(n, Store::E_BREAK, released);
      energy = 0.0;
      return 0.0;
    }
    const double fs = spring_force(u, um, ut, uf, c.k, c.ft);
    if (u > ut && u >= um) {
      // further along the softening branch: the damage grows
      if (tally_damage)
        store->accumulate(n, Store::E_BREAK,
                          damage_energy(u, ut, uf, c.ft) - damage_energy(std::max(um, ut), ut, uf, c.ft));
      umax[n] = u;
    }
    energy = 0.5 * fs * u;
    double f = fs;
    if (DASHPOT) {
      f += c.b * rdot;
      if (TALLY) store->accumulate(n, Store::E_DAMP, c.b * rdot * rdot * dt);
    }
    return f;
  }
};

}    // namespace

BondIceSoftening::BondIceSoftening(LAMMPS *lmp) :
    IceBondBase(lmp, "ice/softening", Store::NVALUES_SOFTENING), skipped(0), k(nullptr), b(nullptr),
    ft(nullptr), wf(nullptr), warned_skip(false)
{
  writedata = 1;
  check_stretch = true;
}

BondIceSoftening::~BondIceSoftening()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(k);
    memory->destroy(b);
    memory->destroy(ft);
    memory->destroy(wf);
  }
}

void BondIceSoftening::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (neighbor->nbondlist == 0) return;

  const int ntypes = atom->nbondtypes;
  coeffs.resize(ntypes + 1);
  bool dashpot = false;
  for (int i = 1; i <= ntypes; i++) {
    coeffs[i] = {k[i], b[i], ft[i], ductility(i)};
    if (b[i] != 0.0) dashpot = true;
  }
  const bigint before = skipped;
  if (store->has_factors()) {
    if (dashpot) {
      if (tally_energy) compute_law<true, true, true>();
      else compute_law<true, false, true>();
    } else {
      if (tally_energy) compute_law<false, true, true>();
      else compute_law<false, false, true>();
    }
  } else {
    if (dashpot) {
      if (tally_energy) compute_law<true, true, false>();
      else compute_law<true, false, false>();
    } else {
      if (tally_energy) compute_law<false, true, false>();
      else compute_law<false, false, false>();
    }
  }
  if (skipped > before && !warned_skip) {
    warned_skip = true;
    error->warning(FLERR,
                   "Bond style ice/softening: at step {} a bond went from its elastic range past the "
                   "end of its softening branch (u_f = 2 W / Ft) within one step: the time step does "
                   "not resolve the softening, so the bond's force skipped the branch (its work of "
                   "fracture is still counted). Reduce the timestep, or raise W",
                   update->ntimestep);
  }
}

template <bool DASHPOT, bool TALLY, bool FIELD> void BondIceSoftening::compute_law()
{
  // the damage is a maximum: a repeated step (setup) sees the same stretch and adds
  // nothing, so it is tallied whenever asked; the dashpot only in a new step
  bool newstep;
  const double dt = step_dt(newstep);
  const SofteningLaw<DASHPOT, TALLY, FIELD> law{coeffs.data(), store->r0_list(), store->status_list(),
                                                store->values_list(), store, newstep ? dt : 0.0,
                                                TALLY, store->ft_factor_list(), store->k_factor_list(),
                                                &skipped};
  bond_loop(law);
}

void BondIceSoftening::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  memory->create(k, np1, "bond:k");
  memory->create(b, np1, "bond:b");
  memory->create(ft, np1, "bond:ft");
  memory->create(wf, np1, "bond:W");
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
}

/* bond_coeff T k b Ft W */

void BondIceSoftening::coeff(int narg, char **arg)
{
  check_coeff_count(narg, 5, "bond_coeff T k b Ft W");
  if (!allocated) allocate();
  make_store();    // the box exists now
  int ilo, ihi;
  check_type_range(arg[0], ilo, ihi);
  const IceLattice::ArgParser args = coeff_parser();
  const double k_one = args.number("k", arg[1], args.POSITIVE);
  const double b_one = args.number("b", arg[2], args.NONNEG);
  const double ft_one = args.number_or_inf("Ft", arg[3]);
  const double w_one = args.number_or_inf("W", arg[4]);
  if (std::isfinite(ft_one)) {
    // the element cannot dissipate less than the elastic energy it holds at Ft: below
    // it the force would have to fall back along a snap-back branch (u_f < u_t)
    const double elastic = ft_one * ft_one / (2.0 * k_one);
    if (!(w_one >= elastic * (1.0 - 1e-12)))
      error->all(FLERR,
                 "Bond_coeff ice/softening: W = {} is below Ft^2/(2k) = {:.6g}, the elastic energy of "
                 "the element at its strength: the softening branch would snap back. Use W >= Ft^2/(2k) "
                 "(W = Ft^2/(2k) is the brittle element), or lower Ft to sqrt(2 k W) = {:.6g}",
                 arg[4], elastic, sqrt(2.0 * k_one * w_one));
    if (!std::isfinite(w_one))
      error->all(FLERR, "Bond_coeff ice/softening: W must be finite where Ft is ({} given)", arg[4]);
  }
  for (int i = ilo; i <= ihi; i++) {
    k[i] = k_one;
    b[i] = b_one;
    ft[i] = ft_one;
    wf[i] = w_one;
    setflag[i] = 1;
  }
}

void BondIceSoftening::init_style()
{
  needs_ghost_velocity = false;
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && b[i] > 0.0) needs_ghost_velocity = true;
  IceBondBase::init_style();
  warned_skip = false;
  // the softening branch of each type: its length and slope, for the log
  if (comm->me == 0)
    for (int i = 1; i <= atom->nbondtypes; i++)
      if (setflag[i] && std::isfinite(ft[i]))
        utils::logmesg(lmp,
                       "Bond style ice/softening: type {}: u_t = Ft/k = {:.4g}, u_f = 2W/Ft = {:.4g} "
                       "({:.4g} u_t), softening slope {:.4g} k\n",
                       i, ft[i] / k[i], 2.0 * wf[i] / ft[i], 2.0 * wf[i] * k[i] / (ft[i] * ft[i]),
                       (2.0 * wf[i] * k[i] > ft[i] * ft[i] * (1.0 + 1e-12))
                           ? -(ft[i] / k[i]) / (2.0 * wf[i] / ft[i] - ft[i] / k[i])
                           : -INFINITY);
}

void BondIceSoftening::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (double *a : {k, b, ft, wf}) fwrite(&a[1], sizeof(double), atom->nbondtypes, fp);
}

void BondIceSoftening::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (double *a : {k, b, ft, wf}) {
    if (comm->me == 0) utils::sfread(FLERR, &a[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    MPI_Bcast(&a[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  }
  for (int i = 1; i <= atom->nbondtypes; i++) setflag[i] = 1;
}

void BondIceSoftening::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) {
    if (std::isinf(ft[i]))
      fprintf(fp, "%d %.15g %.15g inf %.15g\n", i, k[i], b[i], wf[i]);
    else
      fprintf(fp, "%d %.15g %.15g %.15g %.15g\n", i, k[i], b[i], ft[i], wf[i]);
  }
}

/* ----------------------------------------------------------------------
   force and energy of the bond between atoms i and j at its stored damage;
   the dashpot uses the atoms' current velocities. Never changes the state.
------------------------------------------------------------------------- */

double BondIceSoftening::single(int type, double rsq, int i, int j, double &fforce)
{
  fforce = 0.0;
  if (type <= 0) return 0.0;
  const double r = sqrt(rsq);
  const double *s = bond_values(i, j);
  if (!s || s[Store::STATUS] == Store::UNSET) return 0.0;    // not seen yet: at rest

  const double u = r - s[Store::R0];
  double **x = atom->x;
  double **v = atom->v;
  double rdot = 0.0;
  if (r > 0.0)
    rdot = ((x[i][0] - x[j][0]) * (v[i][0] - v[j][0]) + (x[i][1] - x[j][1]) * (v[i][1] - v[j][1]) +
            (x[i][2] - x[j][2]) * (v[i][2] - v[j][2])) / r;
  double kb = k[type], ftb = ft[type];
  if (store->has_factors()) {
    if (s[store->factor_index(Store::FACTOR_K)] != 0.0) kb *= s[store->factor_index(Store::FACTOR_K)];
    if (s[store->factor_index(Store::FACTOR_FT)] != 0.0) ftb *= s[store->factor_index(Store::FACTOR_FT)];
  }
  double fs, energy;
  if (s[Store::STATUS] != Store::INTACT) {
    fs = (u < 0.0) ? std::min(0.0, kb * u + b[type] * rdot) : 0.0;
    energy = (u < 0.0) ? 0.5 * kb * u * u : 0.0;
  } else {
    const double ut = ftb / kb;
    const double uf = ut * ductility(type);
    const double um = s[Store::U_MAX];
    const double spring = (u > ut && u >= um && u >= uf) ? 0.0 : spring_force(u, um, ut, uf, kb, ftb);
    energy = 0.5 * spring * u;
    fs = spring + b[type] * rdot;
  }
  fforce = (r > 0.0) ? -fs / r : 0.0;
  return energy;
}

void *BondIceSoftening::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "k") == 0) return (void *) k;
  if (strcmp(str, "b") == 0) return (void *) b;
  if (strcmp(str, "Ft") == 0) return (void *) ft;
  if (strcmp(str, "W") == 0) return (void *) wf;
  return nullptr;
}
