/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "bond_ice_testlaw.h"

#include "domain.h"
#include "ice_node_stress.h"

#include <algorithm>
#include <cmath>
#include <memory>

using namespace LAMMPS_NS;

using Store = FixIceBondState;

namespace {

enum { FMAX = Store::OWN };    // the style's own value, in a bond's stored values

struct TestLaw {
  static constexpr bool VELOCITY = true;
  static constexpr bool CENTRAL = false;
  const BondIceTestlaw::TypeCoeff *coeff;
  const double *r0;
  const unsigned char *status;
  double *fmax;    // per bond-list entry
  Store *store;
  const FixIceAtomValues *values;
  int offset;

  ICE_LAW_INLINE void force(const IceLattice::BondView &b, double f1[3], double &energy) const
  {
    const BondIceTestlaw::TypeCoeff &t = coeff[b.type];
    f1[0] = f1[1] = f1[2] = 0.0;
    energy = 0.0;
    if (status[b.n] != Store::INTACT) return;
    // the nodes' stress, from the bond forces of the last step (owned and ghost atoms)
    const double *s1 = values->input(b.i1, offset), *s2 = values->input(b.i2, offset);
    const double mean = 0.25 * (s1[0] + s1[1] + s2[0] + s2[1]);
    if (mean > t.smax) {
      store->set(b.n, Store::STATUS, Store::BROKEN);
      return;
    }
    const double u = b.r - r0[b.n];
    const double fs = t.k * u;    // tension positive
    fmax[b.n] = std::max(fmax[b.n], fs);
    energy = 0.5 * t.k * u * u;
    // the spring along the bond, the dashpot on the whole relative velocity
    for (int d = 0; d < 3; d++) f1[d] = -fs * b.del[d] * b.rinv - t.c * (b.v1[d] - b.v2[d]);
  }
};

}    // namespace

BondIceTestlaw::BondIceTestlaw(LAMMPS *lmp) : IceBondBase(lmp, "ice/testlaw", {"fmax"})
{
  using Args = IceLattice::ArgParser;
  declare_coeffs({{"k", &k, Args::POSITIVE, false}, {"c", &c, Args::NONNEG, false}, {"smax", &smax, Args::ANY, true}});
  applies_factor[Store::FACTOR_FT] = applies_factor[Store::FACTOR_K] = false;
}

void BondIceTestlaw::init_style()
{
  needs_ghost_velocity = true;
  IceBondBase::init_style();
  stress_offset = FixIceAtomValues::keep(lmp, std::make_unique<IceLattice::NodeStress>(domain->dimension));
}

void BondIceTestlaw::compute_bonds()
{
  coeffs.resize(atom->nbondtypes + 1);
  for (int i = 1; i <= atom->nbondtypes; i++) coeffs[i] = {k[i], c[i], smax[i]};
  const TestLaw law{coeffs.data(), store->r0_list(), store->status_list(), store->values_list(),
                    store, atom_values, stress_offset};
  bond_loop(law);
}

double BondIceTestlaw::single_force(int type, double r, double /*rdot*/, const double *s, double &energy) const
{
  if (s[Store::STATUS] != Store::INTACT) return energy = 0.0;
  const double u = r - s[Store::R0];
  energy = 0.5 * k[type] * u * u;
  return k[type] * u;
}
