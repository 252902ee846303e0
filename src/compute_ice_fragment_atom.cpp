/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Per-atom vector: the fragment ID of each atom of the group from the intact
   bonds only (the smallest atom ID of the atoms joined to it by chains of
   intact bonds), the same on any number of ranks; 0 outside the group.
   LAMMPS's compute fragment/atom follows the 1-2 special lists, which keep
   broken bonds until pair ice/contact's hand-over removes them.
------------------------------------------------------------------------- */

#include "compute_ice_fragment_atom.h"

#include "atom.h"
#include "error.h"
#include "group.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

static constexpr const char *USAGE = "compute ID group ice/fragment/atom [single yes|no]";

ComputeIceFragmentAtom::ComputeIceFragmentAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), labels(lmp, this), single_own_id(true)
{
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "single") != 0 || iarg + 1 >= narg)
      error->all(FLERR, "Illegal compute ice/fragment/atom command: expected '{}', got '{}'", USAGE, arg[iarg]);
    if (strcmp(arg[iarg + 1], "yes") == 0)
      single_own_id = true;
    else if (strcmp(arg[iarg + 1], "no") == 0)
      single_own_id = false;
    else
      error->all(FLERR, "Compute ice/fragment/atom: single must be yes or no, got '{}'", arg[iarg + 1]);
  }
  if (atom->molecular != 1)
    error->all(FLERR, "Compute ice/fragment/atom requires an atom style with bonds (e.g. atom_style bond)");
  peratom_flag = 1;
  size_peratom_cols = 0;
  comm_forward = comm_reverse = IceLattice::FragmentLabels::COMM_SIZE;
}

void ComputeIceFragmentAtom::init()
{
  if (atom->tag_enable == 0) error->all(FLERR, "Compute ice/fragment/atom requires atom IDs");
}

void ComputeIceFragmentAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  labels.label(groupbit, group->dynamic[igroup] != 0);
  vector_atom = labels.ids();
  if (!single_own_id)
    for (int i = 0; i < atom->nlocal; i++)
      if (labels.degree(i) == 0) vector_atom[i] = 0.0;
}

int ComputeIceFragmentAtom::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  return labels.pack_forward_comm(n, list, buf);
}

void ComputeIceFragmentAtom::unpack_forward_comm(int n, int first, double *buf)
{
  labels.unpack_forward_comm(n, first, buf);
}

int ComputeIceFragmentAtom::pack_reverse_comm(int n, int first, double *buf)
{
  return labels.pack_reverse_comm(n, first, buf);
}

void ComputeIceFragmentAtom::unpack_reverse_comm(int n, int *list, double *buf)
{
  labels.unpack_reverse_comm(n, list, buf);
}

double ComputeIceFragmentAtom::memory_usage()
{
  return labels.memory_usage();
}
