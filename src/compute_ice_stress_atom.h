/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(ice/stress/atom,ComputeIceStressAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_ICE_STRESS_ATOM_H
#define LMP_COMPUTE_ICE_STRESS_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

// compute ID group ice/stress/atom [thickness H]: the stress at each node from the
// forces of its bonds in the last force computation (IceLattice::NodeStress), in
// pressure units, tension positive: xx yy xy (2-D, over the node's area times H) or
// xx yy zz xy xz yz (3-D, over its volume)
class ComputeIceStressAtom : public Compute {
 public:
  ComputeIceStressAtom(class LAMMPS *, int, char **);
  ~ComputeIceStressAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  double thickness;
  int offset;    // of the stress in FixIceAtomValues' rows
  int ncomp;
  int nmax;
  double **stress;
};

}    // namespace LAMMPS_NS

#endif
#endif
