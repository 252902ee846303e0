/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ice/buoyancy,FixIceBuoyancy);
// clang-format on
#else

#ifndef LMP_FIX_ICE_BUOYANCY_H
#define LMP_FIX_ICE_BUOYANCY_H

#include "fix.h"
#include "ice_drag.h"

#include <string>

namespace LAMMPS_NS {

class FixIceBuoyancy : public Fix {
 public:
  FixIceBuoyancy(class LAMMPS *, int, char **);
  ~FixIceBuoyancy() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  double rho_w;            // water density
  double level;            // water line (y in 2-D, z in 3-D)
  double rho_ice;          // node volume = mass / rho_ice (if > 0)
  double volume;           // or a given node volume (if > 0)
  double radius;           // disk / sphere radius (if > 0; else the equivalent radius)
  double thickness;        // out-of-plane thickness of a 2-D model
  double cl, cq;           // linear and quadratic drag coefficients (per node)
  double gset;             // the `g` keyword (< 0: from fix gravity)
  double g;                // gravity magnitude used in the current step
  int vert;                // the vertical axis: 1 (y, 2-D) or 2 (z, 3-D)
  int dim;                 // 2 or 3
  std::string gravity_id;  // the fix gravity found at init
  double *gvec;            // its acceleration vector (extract "gvec"), or nullptr

  double esum;             // buoyancy potential energy on this rank
  double fsum[7];          // this rank: Fb, drag x y z, count, drag dissipation, submerged volume
  double fall[7];
  int force_flag;
  IceLattice::DragWork drag_work;    // the energy dissipated by drag

  void apply(bool advance);
  void current_gravity();
};

}    // namespace LAMMPS_NS

#endif
#endif
