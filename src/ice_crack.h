/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_CRACK_H
#define ICE_CRACK_H

#include <cmath>

namespace IceLattice {

// crack length (2-D) or area (3-D) of one broken bond of rest length r0: the face of
// the dual (Voronoi) cell it cuts, r0/sqrt(3) or r0^2/(2 sqrt(2)) (compute ice/cracks,
// and the cracks of bonds that fix ice/handover and fix ice/clear remove)
inline double crack_measure(int dimension, double r0)
{
  return (dimension == 3) ? r0 * r0 / (2.0 * std::sqrt(2.0)) : r0 / std::sqrt(3.0);
}

}    // namespace IceLattice

#endif
