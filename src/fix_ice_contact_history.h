/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ICE_CONTACT_HISTORY,FixIceContactHistory);
// clang-format on
#else

#ifndef LMP_FIX_ICE_CONTACT_HISTORY_H
#define LMP_FIX_ICE_CONTACT_HISTORY_H

#include "fix_neigh_history.h"

namespace LAMMPS_NS {

// The contact history of pair ice/contact (internal style, created by the pair style):
// LAMMPS's neighbour history (FixNeighHistory), except at write_restart. Its
// write_restart() copies the history from the neighbour list into the per-atom
// partner lists again (pre_exchange), but the write_restart command has just moved
// the atoms and rebuilt the ghost atoms, so that the list no longer matches them: a
// contact with a ghost atom lost its history or got another's (LAMMPS 29 Sep 2021 and
// 4 Feb 2025; lammps/lammps#3022). Between runs the partner lists are current
// (post_run made the copy); only a restart file written during a run (the restart
// command) needs it. Its global restart record carries the pair style's dissipated
// energies (pvector), summed over the ranks.
class FixIceContactHistory : public FixNeighHistory {
 public:
  static constexpr const char *STYLE = "ICE_CONTACT_HISTORY";
  FixIceContactHistory(class LAMMPS *, int, char **);
  void write_restart(FILE *) override;
  void restart(char *) override;
  double restored[2];    // the dissipated energies of the restart file (all ranks)
  bool has_restored;
};

}    // namespace LAMMPS_NS

#endif
#endif
