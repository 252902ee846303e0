/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ice/field,FixIceField);
// clang-format on
#else

#ifndef LMP_FIX_ICE_FIELD_H
#define LMP_FIX_ICE_FIELD_H

#include "fix.h"
#include "ice_random_field.h"

namespace LAMMPS_NS {

// Heterogeneous ice: the strength Ft or the spring constant k of every bond with both
// atoms in the group times a factor f from a stationary random field of unit mean
// (ice_random_field.h), evaluated at the bond's mid-point at the first setup that sees
// the bond and kept in the per-bond store.
class FixIceField : public Fix {
 public:
  FixIceField(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup_post_neighbor() override;
  double compute_vector(int) override;

 private:
  int which;                          // FixIceBondState::FACTOR_FT or FACTOR_K
  IceLattice::FieldSpec spec;         // marginal, correlation, seed, grid spacing
  IceLattice::RandomField field;      // the Gaussian field on its grid (made when needed)
  IceLattice::RandomField::Grid field_grid;    // its grid, fixed at the first setup
  bool grid_fixed;                    // the grid's extent is that of the first setup
  double stats[4];                    // mean, standard deviation, min, max of f

  void assign();
  void take_stats();
};

}    // namespace LAMMPS_NS

#endif
#endif
