/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ice/drive,FixIceDrive);
// clang-format on
#else

#ifndef LMP_FIX_ICE_DRIVE_H
#define LMP_FIX_ICE_DRIVE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixIceDrive : public Fix {
 public:
  FixIceDrive(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  int driven[3];       // 1 if the component is prescribed
  double vel[3];       // prescribed velocity (after the ramp)
  double tramp;        // ramp time (0: none)
  double elapsed;      // time since the drive started
  double react[3];     // force of the rest of the system on the group (N)
  double work;         // work done by the drive on the rest of the system (J)
  double massgroup;
  double dtv, dtf;

  double ramp(double t) const { return (tramp > 0.0 && t < tramp) ? t / tramp : 1.0; }
  void reaction();
};

}    // namespace LAMMPS_NS

#endif
#endif
