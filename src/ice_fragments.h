/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_FRAGMENTS_H
#define ICE_FRAGMENTS_H

#include "pointers.h"

namespace LAMMPS_NS {
class Compute;
}

#include <vector>

namespace IceLattice {

// The fragments of the ice: the connected pieces of the graph of intact bonds (both
// atoms in the group), for compute ice/fragment/atom and compute ice/fragments.
//
// Every atom of the group gets the smallest atom ID of its fragment (as LAMMPS's
// compute fragment/atom), atoms outside the group 0. A bond joins its atoms while it
// is intact by the per-bond state of the IceLattice bond style (fix ice/bond/state;
// a bond the style has not seen yet counts as intact, and without an IceLattice bond
// style every bond does); bonds of type <= 0 (turned off) join nothing.
//
// On each rank a union-find over the local and ghost atoms joins the atoms of the
// intact bonds that the rank's atoms list; then the smallest ID of each set is spread
// to its members, ghost values go to their owners (reverse communication, the minimum:
// with newton_bond on a bond is listed with one of its atoms only) and back to the
// ghosts (forward communication), until no ID changes on any rank. The number of
// rounds is that of the rank boundaries a fragment crosses in a chain, plus one. The
// result does not depend on the number of ranks.
//
// The computes own one each, call label() and forward their pack/unpack_*_comm calls.
class FragmentLabels : protected LAMMPS_NS::Pointers {
 public:
  FragmentLabels(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Compute *owner);
  ~FragmentLabels() override;
  static constexpr int COMM_SIZE = 1;    // the computes' comm_forward and comm_reverse

  // fragment IDs of the local and ghost atoms in ids(); degree(i): the intact bonds of
  // local atom i to atoms of the group. dynamic: the group is dynamic (the ghost
  // atoms' masks are communicated first)
  void label(int groupbit, bool dynamic);
  double *ids() const { return id; }
  int degree(int i) const { return deg[i]; }
  // the set of atom i on this rank (an atom index); the atoms of one set share an ID
  int set_of(int i) { return root(i); }
  int rounds() const { return nrounds; }    // of the last label()
  double memory_usage() const;

  int pack_forward_comm(int n, int *list, double *buf);
  void unpack_forward_comm(int n, int first, double *buf);
  int pack_reverse_comm(int n, int first, double *buf);
  void unpack_reverse_comm(int n, int *list, double *buf);

 private:
  LAMMPS_NS::Compute *owner;
  enum { MASK, IDS, DEGREE } mode;
  int nmax;
  double *id;     // per atom (local and ghost): fragment ID
  int *deg;       // per atom: intact bonds in the group
  int *parent;    // union-find over local and ghost atoms
  int *weight;    // per set root: its atoms (union by size: shallow trees)
  double *best;   // per set root: the smallest ID of its members
  int nrounds;
  bool changed;    // a local atom's ID fell in this round (also in unpack_reverse_comm)

  void grow();
  int root(int i);
  void unite(int i, int j);
};

}    // namespace IceLattice

#endif
