/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_NODE_STRESS_H
#define ICE_NODE_STRESS_H

#include "ice_atom_quantity.h"

namespace IceLattice {

// The stress at a node from the forces of its bonds (tension positive), the virial
// stress over the node's reference share of the lattice:
//   sigma_i = -1/A_i sum_j (1/2) (x_i - x_j) (x) f_ij,   f_ij the force of bond ij on i,
// A_i = sum_j a(r0_ij) its area (2-D: sqrt(3)/12 r0^2 per bond, the sixth of a regular
// lattice's sqrt(3)/2 l^2 per node; times the thickness this is a force per length)
// or volume (3-D: r0^3/(12 sqrt 2) per bond, the twelfth of an fcc lattice's l^3/sqrt 2).
// Columns: xx yy xy (2-D) or xx yy zz xy xz yz (3-D), then the area or volume.
class NodeStress : public AtomQuantity {
 public:
  explicit NodeStress(int dimension) : dim(dimension) {}
  static constexpr const char *NAME = "stress";
  const char *name() const override { return NAME; }
  int columns(int /*dimension*/) const override { return ncomp() + 1; }
  int ncomp() const { return (dim == 3) ? 6 : 3; }

  void tally(const BondView &b, double r0, const double *f1, double *q1, double *q2) const override
  {
    const double *d = b.del;
    // -(1/2) del (x) f1, the same for both atoms (del and f change sign together)
    double w[6];
    w[0] = -0.5 * d[0] * f1[0];
    w[1] = -0.5 * d[1] * f1[1];
    if (dim == 3) {
      w[2] = -0.5 * d[2] * f1[2];
      w[3] = -0.25 * (d[0] * f1[1] + d[1] * f1[0]);
      w[4] = -0.25 * (d[0] * f1[2] + d[2] * f1[0]);
      w[5] = -0.25 * (d[1] * f1[2] + d[2] * f1[1]);
    } else {
      w[2] = -0.25 * (d[0] * f1[1] + d[1] * f1[0]);
    }
    const double share = (dim == 3) ? r0 * r0 * r0 / (12.0 * 1.4142135623730951) : r0 * r0 * 0.14433756729740643;
    const int nc = ncomp();
    for (double *q : {q1, q2})
      if (q) {
        for (int k = 0; k < nc; k++) q[k] += w[k];
        q[nc] += share;
      }
  }
  void finish(double *q) const override
  {
    const int nc = ncomp();
    const double inv = (q[nc] > 0.0) ? 1.0 / q[nc] : 0.0;
    for (int k = 0; k < nc; k++) q[k] *= inv;
  }

 private:
  int dim;
};

}    // namespace IceLattice

#endif
