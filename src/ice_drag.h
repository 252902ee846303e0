/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_ICE_DRAG_H
#define LMP_ICE_DRAG_H

#include "ice_restart.h"

namespace LAMMPS_NS {
class Memory;
}

namespace IceLattice {

// The energy a velocity-dependent force (water drag) dissipates, exactly as velocity
// Verlet applies it. The drag force F_d of step n, computed from the half-step
// velocity v', acts in the second half-kick of step n (v' -> v, the velocity at the
// end of the step), dissipating -F_d . (v' + v)/2 dt/2, and in the first half-kick of
// step n+1, which together with it dissipates exactly -F_d . v dt. The second part is
// kept pending until that half-kick has happened, so that the accumulated energy
// always matches the current velocities. Used by fix ice/buoyancy and fix ice/water.
class DragWork {
 public:
  ~DragWork();
  // before the forces of a step (advance) or of the setup of a run; nmax: atom->nmax;
  // every_atom: record() is called for every atom of the group (else the forces of
  // the atoms it is not called for are set to 0 here)
  void begin(LAMMPS_NS::Memory *memory, int nmax, int nlocal, bool advance, bool every_atom);
  // the drag force f on local atom i, computed from its velocity v; c = |f|/|v|
  void record(int i, const double f[3], const double v[3], double c, double dt);
  // at the end of a step: the velocities at its end
  void end_of_step(double **v, const int *mask, int groupbit, int nlocal, double dt);
  double dissipated() const { return ediss; }    // this rank, up to the current velocities
  // the fix's global restart record: the energy dissipated so far (summed over the ranks)
  void write_restart(FILE *fp, MPI_Comm world, int me) const { write_rank_sums(fp, world, me, &ediss, 1); }
  void read_restart(const char *buf, int me) { read_rank_sums(buf, me, &ediss, 1); }

 private:
  double **fdrag = nullptr;    // per local atom: drag force and the velocity it used
  int nmax_fd = 0;
  double ediss = 0.0;          // this rank
  double epending = 0.0;       // dissipated in the first half-kick of the next step
  bool valid = false;          // fdrag holds the forces of the current step
  bool advancing = false;
  LAMMPS_NS::Memory *mem = nullptr;
};

}    // namespace IceLattice

#endif
