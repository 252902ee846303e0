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
  // the structure's shape and its geometry at the start (before any move):
  //   SEGMENT: end points a0-b0 (xy); PLANE: point p0 on it, unit normal pn (towards the
  //   ice); CONE: axis through (p0[0], p0[1]), radius r1 at z1, r2 at z2 (z1 < z2)
  enum Shape { SEGMENT, PLANE, CONE } shape;
  double a0[2], b0[2];
  double p0[3], pn[3];
  double z1, r1, z2, r2;
  IceLattice::ContactCoeff law;    // the contact law's constants
  double radius;                   // of the nodes' disks
  double vmove[3];         // segment velocity
  double shift[3];         // displacement of the segment so far
  bigint shiftstep;        // the step at which shift applies
  double dtlast;           // the time step the segment moves with
  double esum, fsum[4], fall[5];
  double ediss;            // this rank: energy dissipated by the dashpot and by slip so far
  int force_flag;
  // per atom: the contact's history (ice_contact.h), and whether it touched in the
  // last step; allocated only when the law keeps a history (friction or damping)
  static constexpr int TOUCHING = IceLattice::NHISTORY, HISTORY_WIDTH = IceLattice::NHISTORY + 1;
  double **history;
  int nmax_history;

  void current_shift(double *d) const;    // how far the structure has moved
  // overlap R - d of the node at xi with the structure moved by d (0 when it does not
  // touch), and then the unit normal n from the structure to the node
  double overlap(const double *xi, const double *d, double *n) const;
  double overlap_segment(const double *xi, const double *d, double *n) const;
  double overlap_plane(const double *xi, const double *d, double *n) const;
  double overlap_cone(const double *xi, const double *d, double *n) const;
  void apply(IceLattice::ContactStep step);
};

}    // namespace LAMMPS_NS

#endif
#endif
