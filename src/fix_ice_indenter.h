/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ice/indenter,FixIceIndenter);
// clang-format on
#else

#ifndef LMP_FIX_ICE_INDENTER_H
#define LMP_FIX_ICE_INDENTER_H

#include "fix.h"
#include "ice_contact.h"
#include "ice_shape.h"

#include <memory>

namespace LAMMPS_NS {

class FixIceIndenter : public Fix {
 public:
  FixIceIndenter(class LAMMPS *, int, char **);
  ~FixIceIndenter() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  // local atom i overlaps the structure now: true, and the energy of its contact's
  // springs (fix ice/clear takes it out of the budget with the node)
  bool touches(int i, double &spring_energy);

 private:
  std::unique_ptr<IceLattice::Shape> shape;    // the structure's shape (ice_shape.h)
  const IceLattice::ShapeType *shape_type;
  IceLattice::ContactCoeff law;    // the contact law's constants
  double radius;                   // of the nodes' disks
  double vmove[3];         // velocity of the structure
  double shift[3];         // displacement of the structure so far
  bigint shiftstep;        // the step at which shift applies
  double dtlast;           // the time step the structure moves with
  double esum, fsum[4], fall[5];
  double ediss;            // this rank: energy dissipated by the dashpot and by slip so far
  int force_flag;
  // per atom: the contact's history (ice_contact.h), and whether it touched in the
  // last step; allocated only when the law keeps a history (friction or damping)
  static constexpr int TOUCHING = IceLattice::NHISTORY, HISTORY_WIDTH = IceLattice::NHISTORY + 1;
  double **history;
  int nmax_history;

  // the checks of each setup: the node radius against the lattice spacing, the time
  // step against the contact's critical one; and of each step: the speed of a node in
  // contact against BLOWUP_SPEED length sqrt(kn/m) (length: min(R, l))
  double spacing;          // l: the mean length of the group's intact bonds (0: no bonds)
  double blowup_length;    // min(R, l)
  void check_setup();

  void current_shift(double *d) const;    // how far the structure has moved
  void apply(IceLattice::ContactStep step);
};

}    // namespace LAMMPS_NS

#endif
#endif
