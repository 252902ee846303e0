/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ice/clear,FixIceClear);
// clang-format on
#else

#ifndef LMP_FIX_ICE_CLEAR_H
#define LMP_FIX_ICE_CLEAR_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

// Clearing of crushed ice at a structure: every N steps, a node of the group that has
// no intact bond left and touches the structure of a fix ice/indenter leaves the
// model (in a plan-view model crushed ice extrudes out of the plane). Its broken
// bonds go with it (they keep counting as cracks), and so do its dissipated energies
// (they stay in compute ice/energy); the count, the mass and the energy it carried
// (kinetic and contact springs) are recorded.
class FixIceClear : public Fix {
 public:
  FixIceClear(class LAMMPS *, int, char **);
  ~FixIceClear() override;
  int setmask() override;
  void init() override;
  void end_of_step() override;
  void pre_exchange() override;
  void post_run() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  char *indenter_id;
  class FixIceIndenter *indenter;
  class FixIceBondState *store;
  // per atom (local and ghost): intact bonds (counted over the bond list), then
  // 1 for a node that leaves at the next reneighbouring
  double *flag;
  int nmax_flag;
  bool marked;                 // nodes are marked for the next step
  double pending_energy;       // this rank: the energy the marked nodes carry
  double removed[3];           // this rank: nodes, mass, energy removed so far

  void count_intact_bonds();
  double pair_energy_of_marked();
};

}    // namespace LAMMPS_NS

#endif
#endif
