/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(ice/coulomb,BondIceCoulomb);
// clang-format on
#else

#ifndef LMP_BOND_ICE_COULOMB_H
#define LMP_BOND_ICE_COULOMB_H

#include "ice_bond_base.h"

#include <vector>

namespace LAMMPS_NS {

// bond_style ice/coulomb, bond_coeff T k b sigma_t sigma_c mu G_F h: a normal element
// (spring k, dashpot b) whose failure is decided on the stress at the bond, the mean of
// its two nodes' stresses (IceLattice::NodeStress of the last step, over the thickness h
// in 2-D), against a tension cut-off sigma_t and the Coulomb envelope of uniaxial
// compressive strength sigma_c and friction coefficient mu. In tension it then softens
// with the fracture energy G_F (the ice/softening branch); in shear or compression it is
// crushed: its compressive force stays at most the force it carried then (a plastic
// residual), and it carries no tension.
class BondIceCoulomb : public IceBondBase {
 public:
  BondIceCoulomb(class LAMMPS *);
  void compute_bonds() override;
  void init_style() override;
  double single_force(int type, double r, double rdot, const double *s, double &energy) const override;
  bool failed_in_shear(const double *s) const override;

  // the constants of one bond type, side by side for the force loop
  struct TypeCoeff {
    double k, b, sigt;
    double cohesion;    // c cos(phi) = sigma_c (1 - sin(phi)) / 2 of the envelope
    double sinphi;      // mu / sqrt(1 + mu^2)
    double w_per_crack; // G_F pi/4 x h (2-D): the work of fracture per crack measure
    double inv_h;       // 1/h (2-D), 1 (3-D)
  };

 protected:
  double *k, *b, *sigt, *sigc, *mu, *gf, *h;
  std::vector<TypeCoeff> coeffs;
  int stress_offset;
  void check_coeff(const double *values, char **arg) override;
  // the work of fracture per crack measure of a type: G_F (pi/4) h (2-D), G_F (pi/4) (3-D)
  double work_per_crack(int type) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
