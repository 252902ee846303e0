/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_NODE_STRESS_H
#define ICE_NODE_STRESS_H

#include "ice_atom_quantity.h"

namespace IceLattice {

// The stress at a node from the forces of its bonds (tension positive), the virial
// stress over the node's reference cell:
//   sigma_i = -1/A_i sum_j (1/2) (x_i - x_j) (x) f_ij,   f_ij the force of bond ij on i,
// A_i the area (2-D; times the thickness this is a force per length) or volume (3-D) of
// the whole cell of a lattice with the node's mean bond length: sqrt(3)/2 <r0^2> (the
// regular triangular lattice) or <r0^3>/sqrt(2) (fcc), <.> the mean over its bonds. A
// node on a free edge has fewer bonds but the same cell, so that a uniform strain along
// the edge gives it the stress of the nodes inside (and the stress normal to a free
// edge is smaller there, as the traction-free edge has it).
// Columns: xx yy xy (2-D) or xx yy zz xy xz yz (3-D), then the sum over the node's bonds
// of its cell per bond (sqrt(3)/12 r0^2 or r0^3/(12 sqrt 2)) and their number.
class NodeStress : public AtomQuantity {
 public:
  explicit NodeStress(int dimension) : dim(dimension) {}
  static constexpr const char *NAME = "stress";
  const char *name() const override { return NAME; }
  int columns(int /*dimension*/) const override { return ncomp() + 2; }
  int ncomp() const { return (dim == 3) ? 6 : 3; }

  void tally(const BondView &b, double r0, const double *f1, double *q1, double *q2) const override
  {
    const double *d = b.del;
    // -(1/2) del (x) f1, the same for both atoms (del and f change sign together)
    if (dim == 3) {
      const double w[6] = {-0.5 * d[0] * f1[0], -0.5 * d[1] * f1[1], -0.5 * d[2] * f1[2],
                           -0.25 * (d[0] * f1[1] + d[1] * f1[0]), -0.25 * (d[0] * f1[2] + d[2] * f1[0]),
                           -0.25 * (d[1] * f1[2] + d[2] * f1[1])};
      const double share = r0 * r0 * r0 * (1.0 / (12.0 * 1.4142135623730951));
      add(q1, w, 6, share);
      add(q2, w, 6, share);
    } else {
      const double w[3] = {-0.5 * d[0] * f1[0], -0.5 * d[1] * f1[1], -0.25 * (d[0] * f1[1] + d[1] * f1[0])};
      const double share = r0 * r0 * 0.14433756729740643;    // sqrt(3)/12
      add(q1, w, 3, share);
      add(q2, w, 3, share);
    }
  }
  void finish(int /*i*/, double *q) const override
  {
    const int nc = ncomp();
    // the whole cell: the bonds' shares scaled to the 6 (2-D) or 12 (3-D) of a full node
    const double cell = q[nc] * ((dim == 3) ? 12.0 : 6.0) / q[nc + 1];
    const double inv = (q[nc + 1] > 0.0 && cell > 0.0) ? 1.0 / cell : 0.0;
    for (int k = 0; k < nc; k++) q[k] *= inv;
  }

 private:
  int dim;
  static void add(double *q, const double *w, int nc, double share)
  {
    if (!q) return;
    for (int k = 0; k < nc; k++) q[k] += w[k];
    q[nc] += share;
    q[nc + 1] += 1.0;
  }
};

}    // namespace IceLattice

#endif
