/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(ice/brittle,BondIceBrittle);
// clang-format on
#else

#ifndef LMP_BOND_ICE_BRITTLE_H
#define LMP_BOND_ICE_BRITTLE_H

#include "ice_bond_base.h"

#include <vector>

namespace LAMMPS_NS {

class BondIceBrittle : public IceBondBase {
 public:
  BondIceBrittle(class LAMMPS *);
  ~BondIceBrittle() override;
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
    double b_break;    // the dashpot's share in the breaking test: b, or 0 with break spring
  };

 protected:
  double *k, *b, *ft;    // spring, dashpot, strength (a force) per bond type
  int break_spring;      // bond_style keyword break: 0 total (spring + dashpot, default), 1 spring
  std::vector<TypeCoeff> coeffs;

  void allocate();
  void reset_keywords() override { break_spring = 0; }
  bool parse_keyword(const char *name, const char *value) override;
  const char *allowed_keywords() const override { return "break total|spring, handover F"; }
  template <bool DASHPOT, bool TALLY, bool FIELD> void compute_law(double dt);
};

}    // namespace LAMMPS_NS

#endif
#endif
