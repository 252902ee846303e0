/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(ice/cracks,ComputeIceCracks);
// clang-format on
#else

#ifndef LMP_COMPUTE_ICE_CRACKS_H
#define LMP_COMPUTE_ICE_CRACKS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeIceCracks : public Compute {
 public:
  ComputeIceCracks(class LAMMPS *, int, char **);
  ~ComputeIceCracks() override;
  void init() override {}    // (pure virtual in Compute) nothing to set up: the store is looked up per call
  void compute_vector() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
