/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_BROKEN_TYPE_H
#define ICE_BROKEN_TYPE_H

#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
class FixIceBondState;
}    // namespace LAMMPS_NS

namespace IceLattice {

// bond_style ice/... broken type N: broken bonds show in LAMMPS's own tools.
//
// The bond types below N (1 .. N-1) are those of intact bonds; a bond of type t that
// breaks gets type t + N - 1 (types N .. 2N-2, the box has exactly 2N-2 bond types), in
// the bond lists of its atoms and in the step's bond list. So `compute property/local
// btype`, `dump local`, `write_data`, `delete_bonds ... bond T` and viewers that
// colour bonds by type see the cracks. A broken type takes the coefficients of its
// intact type, always (copied at each bond_coeff and each force computation, so fix
// adapt on the intact type acts on both): the broken element keeps the behaviour of
// its own type (compression only with that type's k and b), and runs with and without
// the keyword are the same step by step. A bond of a broken type that the per-bond
// state holds as intact (one read from a data file, which keeps no per-bond state) is
// broken.
class BrokenTypes {
 public:
  int first = 0;    // N; 0: off
  bool on() const { return first > 0; }
  bool is_broken(int type) const { return on() && type >= first; }
  int intact_of(int type) const { return is_broken(type) ? type - first + 1 : type; }
  int broken_of(int type) const { return type + first - 1; }

  // the keyword at arg[0] ("broken type N"): returns the words it takes (3)
  int parse(LAMMPS_NS::LAMMPS *lmp, const char *style, int narg, char **arg);
  // the box has the bond types the keyword needs (2N - 2)
  void check_types(LAMMPS_NS::LAMMPS *lmp, const char *style) const;
  // the coefficient columns (index 1..nbondtypes) and setflag: each broken type takes
  // its intact type's values, where that one is set
  void copy_coeffs(LAMMPS_NS::LAMMPS *lmp, const std::vector<double *> &columns, int *setflag) const;
  // at a neighbour-list build, before the forces: bonds of a broken type are broken
  void mark_broken(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixIceBondState *store) const;
  // after the forces: the bonds that broke get their broken type (bond list, atoms' lists)
  void retype(LAMMPS_NS::LAMMPS *lmp, const LAMMPS_NS::FixIceBondState *store) const;
};

}    // namespace IceLattice

#endif
