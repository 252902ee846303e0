/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_ICE_RESTART_H
#define LMP_ICE_RESTART_H

#include <mpi.h>

#include <cstdio>
#include <vector>

namespace IceLattice {

// A fix's global restart record of n values that each rank accumulates its share of
// (dissipated energies, removed nodes): the sums over the ranks, written by rank 0.
inline void write_rank_sums(FILE *fp, MPI_Comm world, int me, const double *mine, int n)
{
  std::vector<double> all(n);
  MPI_Allreduce(const_cast<double *>(mine), all.data(), n, MPI_DOUBLE, MPI_SUM, world);
  if (me == 0) {
    const int size = n * (int) sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(all.data(), sizeof(double), n, fp);
  }
}

// ... read back: rank 0 takes the sums, the other ranks 0, so that the ranks' shares
// add up to them again
inline void read_rank_sums(const char *buf, int me, double *mine, int n)
{
  auto list = (const double *) buf;
  for (int k = 0; k < n; k++) mine[k] = (me == 0) ? list[k] : 0.0;
}

}    // namespace IceLattice

#endif
