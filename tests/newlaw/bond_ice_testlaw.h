/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   A throwaway bond law for the test suite only (tests/test_newlaw.py): it
   shows that a law with its own per-bond value, a force that is not along
   the bond and a per-atom input is one new file plus one registration line.
------------------------------------------------------------------------- */

#ifndef LMP_BOND_ICE_TESTLAW_H
#define LMP_BOND_ICE_TESTLAW_H

#include "ice_bond_base.h"

#include <vector>

namespace LAMMPS_NS {

// bond_style ice/testlaw, bond_coeff T k c smax: a spring k along the bond, a dashpot c
// on the atoms' relative velocity across the bond, and a break where the mean normal
// stress of the two nodes (their NodeStress, tension positive) exceeds smax (Pa x m,
// 2-D). Its own value per bond: the largest spring force it has carried.
class BondIceTestlaw : public IceBondBase {
 public:
  BondIceTestlaw(class LAMMPS *);
  void compute_bonds() override;
  void init_style() override;
  double single_force(int type, double r, double rdot, const double *s, double &energy) const override;
  struct TypeCoeff {
    double k, c, smax;
  };

 protected:
  double *k, *c, *smax;
  std::vector<TypeCoeff> coeffs;
  int stress_offset = -1;
};

}    // namespace LAMMPS_NS

#endif
