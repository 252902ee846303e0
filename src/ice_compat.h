/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   The few LAMMPS API calls that differ between 29 Sep 2021 (Debian bookworm)
   and current versions (4 Feb 2025), wrapped once. CMake defines
   ICELATTICE_COMM_2021 when comm.h has the 2021 names.
------------------------------------------------------------------------- */

#ifndef ICE_COMPAT_H
#define ICE_COMPAT_H

#include "comm.h"

namespace IceLattice {

template <class C> inline void reverse_comm(LAMMPS_NS::Comm *comm, C *client)
{
#ifdef ICELATTICE_COMM_2021
  comm->reverse_comm_compute(client);
#else
  comm->reverse_comm(client);
#endif
}

}    // namespace IceLattice

#endif
