/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(ice/fragments,ComputeIceFragments);
// clang-format on
#else

#ifndef LMP_COMPUTE_ICE_FRAGMENTS_H
#define LMP_COMPUTE_ICE_FRAGMENTS_H

#include "compute.h"
#include "ice_fragments.h"

#include <vector>

namespace LAMMPS_NS {

// The fragments of the group's ice from the intact bonds (IceLattice::FragmentLabels):
// a global vector of counts and sizes and a global array, the size distribution in
// bins of 2^k nodes and of 2^k V0 of volume (mass / rho)
class ComputeIceFragments : public Compute {
 public:
  ComputeIceFragments(class LAMMPS *, int, char **);
  ~ComputeIceFragments() override;
  void init() override {}
  void compute_vector() override;
  void compute_array() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  enum { NFRAG = 0, LARGEST, MEAN_WEIGHTED, NSINGLE, LARGEST_VOLUME, NVECTOR };
  enum { EDGE_NODES = 0, COUNT_NODES, NODES, EDGE_VOLUME, COUNT_VOLUME, VOLUME, NCOLUMNS };

 private:
  IceLattice::FragmentLabels labels;
  int nbins;
  double rho;        // density: a node's volume is its mass / rho
  double vunit;      // V0 of the volume bins; <= 0: the smallest node volume of the group
  bigint computed;   // the step of the last evaluation (-1: none)
  std::vector<double> set_nodes, set_volume;    // per union-find set on this rank
  void evaluate();   // both the vector and the array
};

}    // namespace LAMMPS_NS

#endif
#endif
