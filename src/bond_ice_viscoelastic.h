/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(ice/viscoelastic,BondIceViscoelastic);
// clang-format on
#else

#ifndef LMP_BOND_ICE_VISCOELASTIC_H
#define LMP_BOND_ICE_VISCOELASTIC_H

#include "ice_bond_base.h"
#include "ice_glen_solver.h"

#include <vector>

namespace LAMMPS_NS {

class BondIceViscoelastic : public IceBondBase {
 public:
  BondIceViscoelastic(class LAMMPS *);
  ~BondIceViscoelastic() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;
  double stiffness(int type) const override { return (setflag && setflag[type]) ? k[type] : 0.0; }

  // the constants of one bond type, side by side for the force loop
  struct TypeCoeff {
    double k, ft, half_kinv;
  };

 protected:
  double *k, *B, *nexp, *ft;    // spring, dashpot B, Glen exponent n, strength (a force)
  double tol;    // bond_style keyword tol: accuracy of the one-Newton-step update (n = 3)
  std::vector<IceLattice::MaxwellGlen> glen;    // per type, for this step's dt
  std::vector<TypeCoeff> coeffs;

  void allocate();
  void reset_keywords() override { tol = IceLattice::MaxwellGlen::TOL_DEFAULT; }
  bool parse_keyword(const char *name, const char *value) override;
  const char *allowed_keywords() const override { return "tol T, handover F"; }
};

}    // namespace LAMMPS_NS

#endif
#endif
