/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(ice/energy,ComputeIceEnergy);
// clang-format on
#else

#ifndef LMP_COMPUTE_ICE_ENERGY_H
#define LMP_COMPUTE_ICE_ENERGY_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeIceEnergy : public Compute {
 public:
  ComputeIceEnergy(class LAMMPS *, int, char **);
  ~ComputeIceEnergy() override;
  void init() override;
  void compute_vector() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
