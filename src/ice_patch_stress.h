/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_PATCH_STRESS_H
#define ICE_PATCH_STRESS_H

#include "fix_ice_atom_values.h"
#include "ice_atom_quantity.h"

namespace IceLattice {

// The stress of a node's patch: the mean of the node stresses (NodeStress, the input of
// this step) of the node and its bonded neighbours, so that a failure criterion sees the
// stress of the ice around a node rather than the scatter from node to node that the
// irregular lattice makes. Columns: those of NodeStress's stress, then the number of
// neighbours.
class PatchStress : public AtomQuantity {
 public:
  // values: the per-atom quantities; node_offset: where NodeStress sits in their rows
  PatchStress(int dimension, const LAMMPS_NS::FixIceAtomValues *values, int node_offset) :
      dim(dimension), atom_values(values), node(node_offset)
  {
  }
  static constexpr const char *NAME = "patch_stress";
  const char *name() const override { return NAME; }
  int columns(int /*dimension*/) const override { return ncomp() + 1; }
  int ncomp() const { return (dim == 3) ? 6 : 3; }

  void tally(const BondView &b, double /*r0*/, const double * /*f1*/, double *q1, double *q2) const override
  {
    const int nc = ncomp();
    if (q1) {
      const double *s = atom_values->input(b.i2, node);
      for (int k = 0; k < nc; k++) q1[k] += s[k];
      q1[nc] += 1.0;
    }
    if (q2) {
      const double *s = atom_values->input(b.i1, node);
      for (int k = 0; k < nc; k++) q2[k] += s[k];
      q2[nc] += 1.0;
    }
  }
  void finish(int i, double *q) const override
  {
    const int nc = ncomp();
    const double *own = atom_values->input(i, node);
    const double inv = 1.0 / (1.0 + q[nc]);
    for (int k = 0; k < nc; k++) q[k] = (q[k] + own[k]) * inv;
  }

 private:
  int dim;
  const LAMMPS_NS::FixIceAtomValues *atom_values;
  int node;
};

}    // namespace IceLattice

#endif
