/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   bond_style ice/... broken type N (ice_broken_type.h)
------------------------------------------------------------------------- */

#include "ice_broken_type.h"

#include "atom.h"
#include "error.h"
#include "fix_ice_bond_state.h"
#include "force.h"
#include "lammps.h"
#include "neighbor.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;

namespace IceLattice {

int BrokenTypes::parse(LAMMPS *lmp, const char *style, int narg, char **arg)
{
  if (narg < 3 || strcmp(arg[1], "type") != 0)
    lmp->error->all(FLERR, "Bond_style {}: the keyword broken takes 'broken type N' (N: the first bond type "
                           "of broken bonds)", style);
  const std::string n(arg[2]);
  if (!utils::is_integer(n) || utils::inumeric(FLERR, n.c_str(), false, lmp) < 2)
    lmp->error->all(FLERR, "Bond_style {}: broken type N needs a whole number N >= 2 (bond types 1 .. N-1 "
                           "break into types N .. 2N-2), got '{}'", style, arg[2]);
  first = utils::inumeric(FLERR, n.c_str(), false, lmp);
  return 3;
}

void BrokenTypes::check_types(LAMMPS *lmp, const char *style) const
{
  if (!on()) return;
  const int want = 2 * (first - 1);
  if (lmp->atom->nbondtypes != want)
    lmp->error->all(FLERR,
                    "Bond_style {} broken type {}: bond types 1-{} break into types {}-{}, so the box needs "
                    "exactly {} bond types, it has {} (create_box ... bond/types {})",
                    style, first, first - 1, first, want, want, lmp->atom->nbondtypes, want);
}

void BrokenTypes::copy_coeffs(LAMMPS *lmp, const std::vector<double *> &columns, int *setflag) const
{
  if (!on() || !setflag) return;
  const int ntypes = lmp->atom->nbondtypes;
  for (int t = 1; t < first && broken_of(t) <= ntypes; t++) {
    if (!setflag[t]) continue;
    for (double *c : columns) c[broken_of(t)] = c[t];
    setflag[broken_of(t)] = 1;
  }
}

void BrokenTypes::mark_broken(LAMMPS *lmp, FixIceBondState *store) const
{
  if (!on()) return;
  int **bondlist = lmp->neighbor->bondlist;
  const int nbondlist = lmp->neighbor->nbondlist;
  const unsigned char *status = store->status_list();
  for (int n = 0; n < nbondlist; n++)
    if (is_broken(bondlist[n][2]) && status[n] == FixIceBondState::INTACT)
      store->set(n, FixIceBondState::STATUS, FixIceBondState::BROKEN);
}

// the slot of local atom i's bond with the atom of tag partner
static void set_type(Atom *atom, int i, tagint partner, int type)
{
  for (int m = 0; m < atom->num_bond[i]; m++)
    if (atom->bond_atom[i][m] == partner && atom->bond_type[i][m] > 0) {
      atom->bond_type[i][m] = type;
      return;
    }
}

void BrokenTypes::retype(LAMMPS *lmp, const FixIceBondState *store) const
{
  if (!on()) return;
  Atom *atom = lmp->atom;
  int **bondlist = lmp->neighbor->bondlist;
  const int nbondlist = lmp->neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const bool newton_bond = lmp->force->newton_bond != 0;
  const unsigned char *status = store->status_list();
  const tagint *tag = atom->tag;
  for (int n = 0; n < nbondlist; n++) {
    const int t = bondlist[n][2];
    if (t <= 0 || t >= first || status[n] < FixIceBondState::BROKEN) continue;
    const int i1 = bondlist[n][0], i2 = bondlist[n][1];
    bondlist[n][2] = broken_of(t);
    // the bond list is built from the first atom's list (and, with newton_bond off,
    // the bond is also in the second atom's list where that one is local)
    set_type(atom, i1, tag[i2], broken_of(t));
    if (!newton_bond && i2 < nlocal) set_type(atom, i2, tag[i1], broken_of(t));
  }
}

}    // namespace IceLattice
