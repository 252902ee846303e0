/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(ice/fragment/atom,ComputeIceFragmentAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_ICE_FRAGMENT_ATOM_H
#define LMP_COMPUTE_ICE_FRAGMENT_ATOM_H

#include "compute.h"
#include "ice_fragments.h"

namespace LAMMPS_NS {

// Per-atom fragment ID from the intact bonds (IceLattice::FragmentLabels): the
// smallest atom ID of the atom's fragment; 0 outside the group (and, with single no,
// for a node with no intact bond, as LAMMPS's compute fragment/atom)
class ComputeIceFragmentAtom : public Compute {
 public:
  ComputeIceFragmentAtom(class LAMMPS *, int, char **);
  void init() override;
  void compute_peratom() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  IceLattice::FragmentLabels labels;
  bool single_own_id;    // single yes: a node with no intact bond is a fragment of its own
};

}    // namespace LAMMPS_NS

#endif
#endif
