/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   lmp_ice only: LAMMPS's `clear` command rebuilds Force and Modify, which
   drops the styles lmp_ice registered. lmp_ice therefore provides the
   Input::clear() that liblammps calls (the executable's definition takes
   precedence over the shared library's at dynamic link time): it does what
   LAMMPS's does (destroy, create, post_create) and then registers the
   IceLattice styles again. Built only against LAMMPS versions whose clear is
   exactly that (checked by CMake); tests/test_clear.py checks it works.
------------------------------------------------------------------------- */

#include "icelattice.h"

#include "error.h"
#include "input.h"
#include "lammps.h"

using namespace LAMMPS_NS;

void Input::clear()
{
  if (narg > 0) error->all(FLERR, "Illegal clear command: it takes no arguments");
  lmp->destroy();
  lmp->create();
  lmp->post_create();
  icelattice_register(lmp);
}
