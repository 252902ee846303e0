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
#include "ice_softening_branch.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

using Store = FixIceBondState;

namespace {

// the element's own value per bond: the largest stretch its spring has reached
enum { U_MAX = Store::OWN };

using IceLattice::damage_energy;
using IceLattice::spring_force;

// The force law. DASHPOT: some bond type has b > 0; TALLY: a compute ice/energy wants
// the dissipated energy of this step; FIELD: per-bond factors of Ft and k (fix ice/field;
// the ductility u_f / u_t stays the type's, so W scales as Ft^2 / k).
template <bool DASHPOT, bool TALLY, bool FIELD> struct SofteningLaw {
  static constexpr bool VELOCITY = DASHPOT;
  static constexpr bool CENTRAL = true;
  const BondIceSoftening::TypeCoeff *coeff;
  const double *r0;
  const unsigned char *status;
  double *umax;    // largest stretch reached, per bond-list entry
  Store *store;
  double dt;       // this step's (0 for a repeated step: no dashpot tally)
  bool tally_damage;
  const double *ft_factor, *k_factor;
  bigint *skipped;

  ICE_LAW_INLINE double force(const IceLattice::BondView &bond, double &energy) const
  {
    const int n = bond.n;
    const double rdot = bond.rdot;
    const auto c = IceLattice::with_factors<FIELD>(coeff[bond.type], n, k_factor, ft_factor);
    const double u = bond.r - r0[n];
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
    IceBondBase(lmp, "ice/softening", {"u_max"}), skipped(0), warned_skip(false)
{
  using Args = IceLattice::ArgParser;
  declare_coeffs({{"k", &k, Args::POSITIVE, false},
                  {"b", &b, Args::NONNEG, false},
                  {"Ft", &ft, Args::NONNEG, true},
                  {"W", &wf, Args::NONNEG, true}});
  check_stretch = true;
}

void BondIceSoftening::compute_bonds()
{
  const int ntypes = atom->nbondtypes;
  coeffs.resize(ntypes + 1);
  for (int i = 1; i <= ntypes; i++) coeffs[i] = {k[i], b[i], ft[i], ductility(i)};
  const bool dashpot = any_positive(b);
  // the damage is a maximum: a repeated step (setup) sees the same stretch and adds
  // nothing, so it is tallied whenever asked; the dashpot only in a new step
  bool newstep;
  const double dt = step_dt(newstep);
  const bigint before = skipped;
  IceLattice::with_flags(
      [&](auto with_dashpot, auto tally, auto field) {
        const SofteningLaw<decltype(with_dashpot)::value, decltype(tally)::value, decltype(field)::value> law{
            coeffs.data(), store->r0_list(), store->status_list(), store->values_list(), store,
            newstep ? dt : 0.0, tally, store->ft_factor_list(), store->k_factor_list(), &skipped};
        bond_loop(law);
      },
      dashpot, tally_energy(), store->has_factors());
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

/* bond_coeff T k b Ft W */

// the values of one bond_coeff command: k, b, Ft, W
void BondIceSoftening::check_coeff(const double *values, char **arg)
{
  const double k_one = values[0], ft_one = values[2], w_one = values[3];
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
}

void BondIceSoftening::init_style()
{
  needs_ghost_velocity = any_positive(b);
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

// the element at its stored damage (largest stretch); broken, compression only
double BondIceSoftening::single_force(int type, double r, double rdot, const double *s, double &energy) const
{
  const double u = r - s[Store::R0];
  const double kb = k[type] * bond_factor(s, Store::FACTOR_K);
  const double ftb = ft[type] * bond_factor(s, Store::FACTOR_FT);
  if (s[Store::STATUS] != Store::INTACT) {
    energy = (u < 0.0) ? 0.5 * kb * u * u : 0.0;
    return (u < 0.0) ? std::min(0.0, kb * u + b[type] * rdot) : 0.0;
  }
  const double ut = ftb / kb;
  const double uf = ut * ductility(type);
  const double um = s[U_MAX];
  const double spring = (u > ut && u >= um && u >= uf) ? 0.0 : spring_force(u, um, ut, uf, kb, ftb);
  energy = 0.5 * spring * u;
  return spring + b[type] * rdot;
}
