/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(ice/bond/local,ComputeIceBondLocal);
// clang-format on
#else

#ifndef LMP_COMPUTE_ICE_BOND_LOCAL_H
#define LMP_COMPUTE_ICE_BOND_LOCAL_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

// One row per bond with both atoms in the group (each bond once): its atoms, its
// strength and spring constant (the type's times the bond's ice/field factors), its
// rest length, and whether it is broken.
class ComputeIceBondLocal : public Compute {
 public:
  ComputeIceBondLocal(class LAMMPS *, int, char **);
  ~ComputeIceBondLocal() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

 private:
  enum Value { BATOM1, BATOM2, FT, K, R0, BROKEN };
  std::vector<Value> values;
  int nmax;
  double *vlocal;
  double **alocal;
};

}    // namespace LAMMPS_NS

#endif
#endif
