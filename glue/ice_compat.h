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
#include "neighbor.h"
#ifdef ICELATTICE_COMM_2021
#include "neigh_request.h"
#endif

namespace IceLattice {

template <class C> inline void reverse_comm(LAMMPS_NS::Comm *comm, C *client)
{
#ifdef ICELATTICE_COMM_2021
  comm->reverse_comm_compute(client);
#else
  comm->reverse_comm(client);
#endif
}

template <class C> inline void forward_comm(LAMMPS_NS::Comm *comm, C *client)
{
#ifdef ICELATTICE_COMM_2021
  comm->forward_comm_compute(client);
#else
  comm->forward_comm(client);
#endif
}

template <class F> inline void reverse_comm_fix(LAMMPS_NS::Comm *comm, F *fix, int size)
{
#ifdef ICELATTICE_COMM_2021
  comm->reverse_comm_fix(fix, size);
#else
  comm->reverse_comm(fix, size);
#endif
}

template <class F> inline void forward_comm_fix(LAMMPS_NS::Comm *comm, F *fix, int size)
{
#ifdef ICELATTICE_COMM_2021
  comm->forward_comm_fix(fix, size);
#else
  comm->forward_comm(fix, size);
#endif
}

// a half neighbour list of a pair style (instance: its instance_me), with
// neighbour history (FixNeighHistory)
template <class P>
inline void request_history_list(LAMMPS_NS::Neighbor *neighbor, P *pair, int instance)
{
#ifdef ICELATTICE_COMM_2021
  const int irequest = neighbor->request(pair, instance);
  neighbor->requests[irequest]->history = 1;
#else
  (void) instance;
  neighbor->add_request(pair, LAMMPS_NS::NeighConst::REQ_HISTORY);
#endif
}

}    // namespace IceLattice

#endif
