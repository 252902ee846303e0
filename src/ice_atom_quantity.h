/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_ATOM_QUANTITY_H
#define ICE_ATOM_QUANTITY_H

#include "ice_bond_view.h"

namespace IceLattice {

// A per-atom quantity built from the bond forces of a step (a node stress, say). A
// bond style or a compute asks FixIceAtomValues to keep one; the bond loop hands it
// every bond's force, and FixIceAtomValues sums the ghost atoms' parts into their
// owners, lets the quantity finish each owned row, and gives the force laws of the
// next step the rows on owned and ghost atoms. A new quantity is a class of this kind
// in its own file.
class AtomQuantity {
 public:
  virtual ~AtomQuantity() = default;
  virtual const char *name() const = 0;    // one instance per name
  virtual int columns(int dimension) const = 0;
  // one bond's part: f1 the force on atom b.i1 (-f1 on b.i2), r0 the bond's rest
  // length; q1, q2 the rows of the two atoms, nullptr for an atom whose part another
  // rank adds (newton_bond off, ghost atom)
  virtual void tally(const BondView &b, double r0, const double *f1, double *q1, double *q2) const = 0;
  // owned atom i's row once every bond's part is in it
  virtual void finish(int /*i*/, double * /*q*/) const {}
};

}    // namespace IceLattice

#endif
