/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "ice_drag.h"

#include "memory.h"

using namespace IceLattice;

DragWork::~DragWork()
{
  if (mem) mem->destroy(fdrag);
}

void DragWork::begin(LAMMPS_NS::Memory *memory, int nmax, int nlocal, bool advance, bool every_atom)
{
  mem = memory;
  // setup of a run: the first half-kick of the run will use these forces; its share
  // of the dissipation, F_d . v dt/2 (to O(dt^2)), replaces what was pending
  if (!advance) epending = 0.0;
  advancing = advance;
  if (nlocal > nmax_fd) {
    nmax_fd = nmax;
    mem->destroy(fdrag);
    mem->create(fdrag, nmax_fd, 6, "ice:fdrag");
  }
  if (!every_atom)
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 6; k++) fdrag[i][k] = 0.0;
  valid = advance;
}

void DragWork::record(int i, const double f[3], const double v[3], double c, double dt)
{
  for (int k = 0; k < 3; k++) {
    fdrag[i][k] = f[k];
    fdrag[i][3 + k] = v[k];
  }
  if (!advancing) epending += 0.5 * dt * c * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

void DragWork::end_of_step(double **v, const int *mask, int groupbit, int nlocal, double dt)
{
  if (!valid) return;
  double whole = 0.0, first = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *fd = fdrag[i];
    const double fv = fd[0] * v[i][0] + fd[1] * v[i][1] + fd[2] * v[i][2];
    whole -= fv * dt;
    first -= 0.25 * dt * (fv + fd[0] * fd[3] + fd[1] * fd[4] + fd[2] * fd[5]);
  }
  ediss += epending + first;
  epending = whole - first;
  valid = false;
}
