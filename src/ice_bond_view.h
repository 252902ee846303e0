/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_BOND_VIEW_H
#define ICE_BOND_VIEW_H

namespace IceLattice {

// What a force law sees of one bond-list entry n (bond type `type`, atoms i1 and i2):
// the bond vector del = x1 - x2, its length r and 1/r (0 for coincident atoms), and,
// for a law with VELOCITY, dr/dt and the atoms' velocities
struct BondView {
  int n, type, i1, i2;
  double del[3];
  double r, rinv;
  double rdot;              // (x1 - x2).(v1 - v2) / r; VELOCITY laws only
  const double *v1, *v2;    // VELOCITY laws only
};

}    // namespace IceLattice

#endif
