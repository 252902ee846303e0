/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(ice/softening,BondIceSoftening);
// clang-format on
#else

#ifndef LMP_BOND_ICE_SOFTENING_H
#define LMP_BOND_ICE_SOFTENING_H

#include "ice_bond_base.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace LAMMPS_NS {

class BondIceSoftening : public IceBondBase {
 public:
  BondIceSoftening(class LAMMPS *);
  ~BondIceSoftening() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void init_style() override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;
  double stiffness(int type) const override { return (setflag && setflag[type]) ? k[type] : 0.0; }

  // the constants of one bond type, side by side for the force loop
  struct TypeCoeff {
    double k, b, ft;
    double ductility;    // u_f / u_t = 2 W k / Ft^2 >= 1: the end of the softening branch
  };

  // bonds that crossed their whole softening branch within one step (this run, this rank)
  bigint skipped;

 protected:
  double *k, *b, *ft, *wf;    // spring, dashpot, strength (a force), work of fracture per type
  std::vector<TypeCoeff> coeffs;
  bool warned_skip;

  void allocate();
  // u_f / u_t = 2 W k / Ft^2 of a type (1 for Ft = inf)
  double ductility(int type) const
  {
    return std::isfinite(ft[type]) ? std::max(1.0, 2.0 * wf[type] * k[type] / (ft[type] * ft[type])) : 1.0;
  }
  template <bool DASHPOT, bool TALLY, bool FIELD> void compute_law();
};

}    // namespace LAMMPS_NS

#endif
#endif
