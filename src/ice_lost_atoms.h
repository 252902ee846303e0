/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_LOST_ATOMS_H
#define ICE_LOST_ATOMS_H

#include "lmptype.h"

namespace LAMMPS_NS {
class LAMMPS;
}

namespace IceLattice {

// A bond whose partner atom is not known to the rank that owns the bond, found by the
// bond style's check at a neighbour-list build (IceBondBase::check_bonds). Either the
// partner left the box through a non-periodic 'f' boundary (LAMMPS drops such atoms
// and says so only at the next thermo output), or it is alive but farther away than
// the ghost-atom cutoff. report() tells which, on all ranks at once.
struct MissingPartner {
  LAMMPS_NS::tagint atom = 0, partner = 0;    // the bond; 0: none found on this rank
  bool broken = false;
  bool warned = false;    // thermo_modify lost warn: once
  void note(LAMMPS_NS::tagint i, LAMMPS_NS::tagint j, bool is_broken)
  {
    if (atom) return;    // the first one
    atom = i;
    partner = j;
    broken = is_broken;
  }
  // collective (every rank, at each neighbour-list build): if some rank noted a bond,
  // stop with the cause (an atom that left the box: as thermo_modify lost says, error
  // or warning; else the ghost cutoff), then forget it
  void report(LAMMPS_NS::LAMMPS *lmp, const char *style);
};

}    // namespace IceLattice

#endif
