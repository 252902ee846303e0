/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(ice/cracks/atom,ComputeIceCracksAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_ICE_CRACKS_ATOM_H
#define LMP_COMPUTE_ICE_CRACKS_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeIceCracksAtom : public Compute {
 public:
  ComputeIceCracksAtom(class LAMMPS *, int, char **);
  ~ComputeIceCracksAtom() override;
  void init() override {}
  void compute_peratom() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  int nmax;
  double *nbroken;    // per atom: broken bonds it takes part in
};

}    // namespace LAMMPS_NS

#endif
#endif
