/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Normal element whose failure is decided on the stress at the bond. The
   stress sigma at the bond is the mean of its two nodes' stresses from the
   bond forces of the last step (IceLattice::NodeStress; in 2-D over the
   thickness h), with principal stresses s1 >= s3 (tension positive). An
   intact element (spring k, dashpot b, F = k u + b du/dt, u = r - r0)
   fails
     in tension, where s1 >= sigma_t and the bond lies within 60 degrees of
       the direction of s1 (a crack normal to s1 cuts it) while it is
       stretched: from the stretch u0 and force f0 it has then, it softens
       linearly to zero force at u_f = 2 W / f0, W = G_F (pi/4) h r0 / sqrt(3)
       (2-D; the work of fracture of ice/softening's material sets), with
       secant unloading; broken, it carries compression only;
     in shear or compression, where the Coulomb envelope with a tension
       cut-off is reached: (s1 - s3)/2 >= c cos(phi) - (s1 + s3)/2 sin(phi),
       tan(phi) = mu, c cos(phi) = sigma_c (1 - sin(phi)) / 2 so that uniaxial
       compression fails at sigma_c, while it is compressed: it is crushed.
       A crushed element carries compression up to the force it had then
       (perfectly plastic: it shortens at that force, the work going into
       crushing) and no tension.
------------------------------------------------------------------------- */

#include "bond_ice_coulomb.h"

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "ice_crack.h"
#include "ice_node_stress.h"
#include "ice_patch_stress.h"
#include "ice_softening_branch.h"

#include <algorithm>
#include <cmath>
#include <memory>

using namespace LAMMPS_NS;

using Store = FixIceBondState;

namespace {

// the element's own values per bond: MODE (ELASTIC, SOFTENING, CRUSHED), F0 and U0 the
// force and stretch where it failed, UH the largest stretch (softening) or the plastic
// shortening offset (crushed: the spring acts on u - UH)
enum { MODE = 0, F0 = 1, U0 = 2, UH = 3, NOWN = 4 };
enum { ELASTIC = 0, SOFTENING = 1, CRUSHED = 2 };

// principal stresses s1 >= s3 of the symmetric 3-D stress s (xx yy zz xy xz yz) and the
// unit direction n1 of s1
inline void principal3(const double *s, double &s1, double &s3, double n1[3])
{
  const double a[3][3] = {{s[0], s[3], s[4]}, {s[3], s[1], s[5]}, {s[4], s[5], s[2]}};
  const double p1 = s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
  const double q = (s[0] + s[1] + s[2]) / 3.0;
  const double p2 = (s[0] - q) * (s[0] - q) + (s[1] - q) * (s[1] - q) + (s[2] - q) * (s[2] - q) + 2.0 * p1;
  const double p = sqrt(p2 / 6.0);
  if (p <= 1e-300) {
    s1 = s3 = q;
    n1[0] = 1.0;
    n1[1] = n1[2] = 0.0;
    return;
  }
  double bm[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) bm[i][j] = (a[i][j] - (i == j ? q : 0.0)) / p;
  const double det = bm[0][0] * (bm[1][1] * bm[2][2] - bm[1][2] * bm[2][1]) -
      bm[0][1] * (bm[1][0] * bm[2][2] - bm[1][2] * bm[2][0]) + bm[0][2] * (bm[1][0] * bm[2][1] - bm[1][1] * bm[2][0]);
  const double phi = acos(std::max(-1.0, std::min(1.0, 0.5 * det))) / 3.0;
  s1 = q + 2.0 * p * cos(phi);
  s3 = q + 2.0 * p * cos(phi + 2.0 * M_PI / 3.0);
  // n1: the largest cross product of two rows of a - s1 I
  double m[3][3];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) m[i][j] = a[i][j] - (i == j ? s1 : 0.0);
  double best = -1.0;
  for (int r = 0; r < 3; r++) {
    const double *x = m[r], *y = m[(r + 1) % 3];
    const double c[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
    const double len = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    if (len > best) {
      best = len;
      for (int d = 0; d < 3; d++) n1[d] = c[d];
    }
  }
  const double len = sqrt(best);
  for (int d = 0; d < 3; d++) n1[d] = (len > 0.0) ? n1[d] / len : (d == 0 ? 1.0 : 0.0);
}

// The force law. DASHPOT: some bond type has b > 0; TALLY: a compute ice/energy wants
// the dissipated energy of this step.
template <bool DASHPOT, bool TALLY> struct CoulombLaw {
  static constexpr bool VELOCITY = DASHPOT;
  static constexpr bool CENTRAL = true;
  const BondIceCoulomb::TypeCoeff *coeff;
  const double *r0;
  const unsigned char *status;
  double *own;    // NOWN per bond-list entry
  Store *store;
  const FixIceAtomValues *stress;
  int offset, dim;
  double dt;    // this step's (0 for a repeated step: no dashpot tally)
  bool tally_failure;

  // an intact element's spring force plus its dashpot, whose work is tallied
  ICE_LAW_INLINE double with_dashpot(double spring, const IceLattice::BondView &bond,
                                     const BondIceCoulomb::TypeCoeff &c, int n) const
  {
    if (!DASHPOT) return spring;
    if (TALLY) store->accumulate(n, Store::E_DAMP, c.b * bond.rdot * bond.rdot * dt);
    return spring + c.b * bond.rdot;
  }

  ICE_LAW_INLINE double force(const IceLattice::BondView &bond, double &energy) const
  {
    const int n = bond.n;
    const BondIceCoulomb::TypeCoeff &c = coeff[bond.type];
    const double u = bond.r - r0[n];
    double *const s = own + NOWN * n;
    energy = 0.0;

    if (status[n] != Store::INTACT) {
      if (s[MODE] == CRUSHED) {
        // compression up to the force it had when crushed, no tension
        double e = u - s[UH];
        double f = c.k * e;
        if (DASHPOT) f += c.b * bond.rdot;
        if (f >= 0.0 || e >= 0.0) return 0.0;
        if (f < -s[F0]) {
          // it shortens at that force: the offset follows, the work goes into crushing
          const double uh = u + s[F0] / c.k;
          if (tally_failure) store->accumulate(n, Store::E_BREAK, s[F0] * (s[UH] - uh));
          s[UH] = uh;
          e = u - uh;
          f = -s[F0];
        }
        energy = 0.5 * c.k * e * e;
        return f;
      }
      // broken in tension: compression only, while the atoms are closer than r0
      double f = c.k * u;
      if (DASHPOT) f += c.b * bond.rdot;
      f = (u < 0.0) ? std::min(0.0, f) : 0.0;
      if (TALLY && u < 0.0) store->accumulate(n, Store::E_DAMP, (f < 0.0) ? c.b * bond.rdot * bond.rdot * dt : -c.k * u * bond.rdot * dt);
      energy = (u < 0.0) ? 0.5 * c.k * u * u : 0.0;
      return f;
    }

    if (s[MODE] == SOFTENING) {
      const double ut = s[U0], ft = s[F0];
      const double uf = 2.0 * c.w_per_crack * IceLattice::crack_measure(dim, r0[n]) / ft;
      const double um = s[UH];
      if (u >= um && u >= uf) {
        if (tally_failure)
          store->accumulate(n, Store::E_BREAK, 0.5 * ft * uf - IceLattice::damage_energy(std::max(um, ut), ut, uf, ft));
        store->set(n, Store::STATUS, Store::BROKEN);
        return 0.0;
      }
      const double fs = IceLattice::spring_force(u, um, ut, uf, c.k, ft);
      if (u > um) {
        if (tally_failure)
          store->accumulate(n, Store::E_BREAK,
                            IceLattice::damage_energy(u, ut, uf, ft) - IceLattice::damage_energy(std::max(um, ut), ut, uf, ft));
        s[UH] = u;
      }
      energy = 0.5 * fs * u;
      return with_dashpot(fs, bond, c, n);
    }

    // elastic: does the stress at the bond reach the envelope? Its principal stresses
    // s1 >= s3, and whether the bond lies within 60 degrees of the direction of s1
    const double spring = c.k * u;
    const double *q1 = stress->input(bond.i1, offset), *q2 = stress->input(bond.i2, offset);
    double s1, s3;
    bool along;
    if (dim == 2) {
      const double sxx = 0.5 * (q1[0] + q2[0]) * c.inv_h, syy = 0.5 * (q1[1] + q2[1]) * c.inv_h;
      const double sxy = 0.5 * (q1[2] + q2[2]) * c.inv_h;
      const double mid = 0.5 * (sxx + syy), half = 0.5 * (sxx - syy);
      const double radius = sqrt(half * half + sxy * sxy);
      s1 = mid + radius;
      s3 = mid - radius;
      // the normal stress along the bond is s1 cos^2 + s3 sin^2 of its angle to n1:
      // within 60 degrees where it is at least s3 + (s1 - s3)/4
      const double ex = bond.del[0] * bond.rinv, ey = bond.del[1] * bond.rinv;
      const double snn = sxx * ex * ex + syy * ey * ey + 2.0 * sxy * ex * ey;
      along = snn >= s3 + 0.5 * radius;
    } else {
      double sb[6], n1[3];
      for (int k = 0; k < 6; k++) sb[k] = 0.5 * (q1[k] + q2[k]);
      principal3(sb, s1, s3, n1);
      along = fabs(bond.del[0] * n1[0] + bond.del[1] * n1[1] + bond.del[2] * n1[2]) * bond.rinv >= 0.5;
    }
    if (spring > 0.0 && s1 >= c.sigt && along) {
      // fails in tension: softening from here, or broken where the work of fracture is
      // below the elastic energy it holds (a spacing coarser than the process zone)
      const double w = c.w_per_crack * IceLattice::crack_measure(dim, r0[n]);
      if (2.0 * w <= spring * u) {
        if (tally_failure) store->accumulate(n, Store::E_BREAK, 0.5 * spring * u);
        s[MODE] = SOFTENING;
        store->set(n, Store::STATUS, Store::BROKEN);
        return 0.0;
      }
      s[MODE] = SOFTENING;
      s[F0] = spring;
      s[U0] = u;
      s[UH] = u;
    } else if (spring < 0.0 && 0.5 * (s1 - s3) + 0.5 * (s1 + s3) * c.sinphi >= c.cohesion) {
      // crushed: compression up to this force from now on
      s[MODE] = CRUSHED;
      s[F0] = -spring;
      s[U0] = u;
      s[UH] = 0.0;
      store->set(n, Store::STATUS, Store::BROKEN);
    }
    energy = 0.5 * spring * u;
    return with_dashpot(spring, bond, c, n);
  }
};

}    // namespace

BondIceCoulomb::BondIceCoulomb(LAMMPS *lmp) :
    IceBondBase(lmp, "ice/coulomb", {"mode", "f_fail", "u_fail", "u_hist"}), stress_offset(0)
{
  using Args = IceLattice::ArgParser;
  declare_coeffs({{"k", &k, Args::POSITIVE, false},
                  {"b", &b, Args::NONNEG, false},
                  {"sigma_t", &sigt, Args::POSITIVE, true},
                  {"sigma_c", &sigc, Args::POSITIVE, true},
                  {"mu", &mu, Args::NONNEG, false},
                  {"G_F", &gf, Args::NONNEG, true},
                  {"h", &h, Args::POSITIVE, false}});
  check_stretch = true;
  // the strengths are stresses of the continuum: no per-bond factors of Ft; k would
  // change the stress the node sees, not the element's strength: none either
  applies_factor[Store::FACTOR_FT] = applies_factor[Store::FACTOR_K] = false;
}

void BondIceCoulomb::check_coeff(const double *values, char **arg)
{
  if (domain->dimension == 3 && values[6] != 1.0)
    error->all(FLERR, "Bond_coeff ice/coulomb: h is the thickness of a 2-D sheet; in 3-D the node stress is over "
                      "the node's volume: give h = 1 (got {})", arg[7]);
}

void BondIceCoulomb::init_style()
{
  needs_ghost_velocity = any_positive(b);
  IceBondBase::init_style();
  const int node = FixIceAtomValues::keep(lmp, std::make_unique<IceLattice::NodeStress>(domain->dimension));
  stress_offset = FixIceAtomValues::keep(
      lmp, std::make_unique<IceLattice::PatchStress>(domain->dimension, FixIceAtomValues::find(lmp), node));
}

void BondIceCoulomb::compute_bonds()
{
  const int ntypes = atom->nbondtypes;
  const bool dim3 = domain->dimension == 3;
  coeffs.resize(ntypes + 1);
  for (int i = 1; i <= ntypes; i++) {
    const double sinphi = mu[i] / sqrt(1.0 + mu[i] * mu[i]);
    coeffs[i] = {k[i], b[i], sigt[i], 0.5 * sigc[i] * (1.0 - sinphi), sinphi, work_per_crack(i),
                 dim3 ? 1.0 : 1.0 / h[i]};
  }
  bool newstep;
  const double dt = step_dt(newstep);
  IceLattice::with_flags(
      [&](auto with_dashpot, auto tally) {
        const CoulombLaw<decltype(with_dashpot)::value, decltype(tally)::value> law{
            coeffs.data(), store->r0_list(), store->status_list(), store->values_list(), store,
            atom_values, stress_offset, domain->dimension, newstep ? dt : 0.0, tally_energy()};
        bond_loop(law);
      },
      any_positive(b), tally_energy() && newstep);
}

double BondIceCoulomb::work_per_crack(int type) const
{
  return gf[type] * 0.25 * M_PI * (domain->dimension == 3 ? 1.0 : h[type]);
}

bool BondIceCoulomb::failed_in_shear(const double *s) const
{
  return s[Store::OWN + MODE] == CRUSHED;
}

// the element at its stored state
double BondIceCoulomb::single_force(int type, double r, double rdot, const double *s, double &energy) const
{
  const double u = r - s[Store::R0];
  const double *o = s + Store::OWN;
  energy = 0.0;
  if (s[Store::STATUS] != Store::INTACT) {
    if (o[MODE] == CRUSHED) {
      const double e = u - o[UH];
      if (e >= 0.0) return 0.0;
      const double f = std::max(-o[F0], k[type] * e + b[type] * rdot);
      energy = 0.5 * k[type] * e * e;
      return std::min(0.0, f);
    }
    energy = (u < 0.0) ? 0.5 * k[type] * u * u : 0.0;
    return (u < 0.0) ? std::min(0.0, k[type] * u + b[type] * rdot) : 0.0;
  }
  double fs = k[type] * u;
  if (o[MODE] == SOFTENING) {
    const double w = work_per_crack(type) * IceLattice::crack_measure(domain->dimension, s[Store::R0]);
    const double uf = 2.0 * w / o[F0];
    fs = (u >= o[UH] && u >= uf) ? 0.0 : IceLattice::spring_force(u, o[UH], o[U0], uf, k[type], o[F0]);
  }
  energy = 0.5 * fs * u;
  return fs + b[type] * rdot;
}
