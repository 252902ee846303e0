/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ice/handover,FixIceHandover);
// clang-format on
#else

#ifndef LMP_FIX_ICE_HANDOVER_H
#define LMP_FIX_ICE_HANDOVER_H

#include "fix.h"
#include "fix_ice_bond_state.h"

#include <unordered_map>
#include <vector>

namespace LAMMPS_NS {

// The hand-over from bonds to contacts (created by the bond styles while a pair
// ice/contact exists). A broken bond whose atoms are farther apart than `factor` r0
// and than the contact distance of their atom types carries no force and never will
// as a bond: the bond loop marks it REMOVED (consider()), and at the next
// reneighbouring (and at the end of a run) this fix deletes it from the bond lists
// and the 1-2 special lists of both atoms, so that the pair style's next neighbour
// list holds the pair as an ordinary contact. Rank-local: an atom's lists are edited
// by its owner; for a partner that is a ghost atom here, the request travels to its
// owner by reverse communication.
class FixIceHandover : public Fix {
 public:
  static constexpr const char *ID = "ICE_HANDOVER";
  static constexpr double FACTOR_DEFAULT = 1.5;    // bond_style keyword handover

  FixIceHandover(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void pre_exchange() override;
  void min_pre_exchange() override;
  void post_run() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  // the bond style's settings, at each init
  void configure(FixIceBondState *bond_store, double handover_factor, double **cutsq)
  {
    store = bond_store;
    factor = handover_factor;
    contact_cutsq = cutsq;
  }
  // bond-list entry n, broken and carrying no force, atoms rsq^(1/2) apart
  void consider(int n, double rsq, int itype, int jtype)
  {
    if (store->status_list()[n] != FixIceBondState::BROKEN) return;
    const double rh = factor * store->r0_list()[n];
    if (rsq > rh * rh && rsq > contact_cutsq[itype][jtype])
      store->set(n, FixIceBondState::STATUS, FixIceBondState::REMOVED);
  }

  // delete the bonds marked REMOVED now (also called by fix ice/clear before it
  // deletes atoms)
  void remove_marked();

 private:
  FixIceBondState *store;
  double factor;
  double **contact_cutsq;    // the pair style's cutsq[itype][jtype]
  int max_requests;          // requests per atom in one exchange (its 1-2 partners at most)
  // requests (partner tag, r0) per atom index, for the reverse communication
  std::unordered_map<int, std::vector<double>> requests;
  struct End {
    int i;             // local atom
    tagint partner;    // tag of the other atom of the bond
    double r0;
  };
  std::vector<End> ends;    // this exchange's removals on this rank

  void post_request(int i, tagint partner, double r0);
  int remove_end(int i, tagint partner, double r0);
};

}    // namespace LAMMPS_NS

#endif
#endif
