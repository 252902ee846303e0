/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_BOND_LISTS_H
#define ICE_BOND_LISTS_H

#include "atom.h"
#include "fix_ice_bond_state.h"

namespace IceLattice {

// Local atom i lets go of its bond with the atom of tag `partner`: the bond leaves the
// atom's bond list (its last bond takes the slot) and its stored values are
// forgotten. False where atom i does not list the bond (newton_bond on: its partner
// may list it).
inline bool remove_bond(LAMMPS_NS::Atom *atom, LAMMPS_NS::FixIceBondState *store, int i,
                        LAMMPS_NS::tagint partner)
{
  store->erase(i, partner);
  int *num_bond = atom->num_bond;
  LAMMPS_NS::tagint **bond_atom = atom->bond_atom;
  int **bond_type = atom->bond_type;
  for (int m = 0; m < num_bond[i]; m++)
    if (bond_atom[i][m] == partner) {
      const int last = num_bond[i] - 1;
      bond_atom[i][m] = bond_atom[i][last];
      bond_type[i][m] = bond_type[i][last];
      num_bond[i]--;
      return true;
    }
  return false;
}

// Local atom i's special lists (1-2, 1-3, 1-4 neighbours) lose every partner t with
// gone(t), keeping the order of the others; returns the 1-2 neighbours it lost
template <class Gone> int remove_special(LAMMPS_NS::Atom *atom, int i, Gone gone)
{
  LAMMPS_NS::tagint *sp = atom->special[i];
  int *ns = atom->nspecial[i];
  int kept = 0, n12 = 0, n13 = 0;
  for (int k = 0; k < ns[2]; k++) {
    if (gone(sp[k])) continue;
    sp[kept++] = sp[k];
    if (k < ns[0]) n12++;
    if (k < ns[1]) n13++;
  }
  const int lost12 = ns[0] - n12;
  ns[0] = n12;
  ns[1] = n13;
  ns[2] = kept;
  return lost12;
}

}    // namespace IceLattice

#endif
