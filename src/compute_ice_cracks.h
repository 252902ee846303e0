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

#include <cmath>

namespace LAMMPS_NS {

class ComputeIceCracks : public Compute {
 public:
  ComputeIceCracks(class LAMMPS *, int, char **);
  ~ComputeIceCracks() override;
  void init() override;
  void compute_vector() override;

  // crack length (2-D) or area (3-D) of one broken bond of rest length r0: the face
  // of the dual (Voronoi) cell it cuts, r0/sqrt(3) or r0^2/(2 sqrt(2))
  static double crack_measure(int dimension, double r0)
  {
    return (dimension == 3) ? r0 * r0 / (2.0 * std::sqrt(2.0)) : r0 / std::sqrt(3.0);
  }
};

}    // namespace LAMMPS_NS

#endif
#endif
