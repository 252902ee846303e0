/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ice/water,FixIceWater);
// clang-format on
#else

#ifndef LMP_FIX_ICE_WATER_H
#define LMP_FIX_ICE_WATER_H

#include "fix.h"
#include "ice_drag.h"

namespace LAMMPS_NS {

// The water under a floating sheet in a plan-view (2-D) model: form drag on each node
// moving through water at rest, F = -rho_w Cd D W |v| v / 2 (draft D, width W).
class FixIceWater : public Fix {
 public:
  FixIceWater(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  double coeff;            // rho_w Cd D W / 2: |F| = coeff v^2
  double fsum[3], fall[4];
  int force_flag;
  IceLattice::DragWork drag_work;

  void apply(bool advance);
};

}    // namespace LAMMPS_NS

#endif
#endif
