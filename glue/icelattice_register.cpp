/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Registration of the styles, for lmp_ice and for Python.
------------------------------------------------------------------------- */

#include "icelattice.h"
#include "icelattice_styles.h"

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <mpi.h>

#include <climits>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

using namespace LAMMPS_NS;

void icelattice_register(LAMMPS *lmp)
{
#define ICE_BOND(name, Class, info) (*lmp->force->bond_map)[name] = &icelattice_bond_creator<Class>;
#define ICE_PAIR(name, Class, info) (*lmp->force->pair_map)[name] = &icelattice_pair_creator<Class>;
#define ICE_FIX(name, Class, info) (*lmp->modify->fix_map)[name] = &icelattice_fix_creator<Class>;
#define ICE_COMPUTE(name, Class, info) \
  (*lmp->modify->compute_map)[name] = &icelattice_compute_creator<Class>;
  ICELATTICE_STYLES
#undef ICE_BOND
#undef ICE_PAIR
#undef ICE_FIX
#undef ICE_COMPUTE
}

extern "C" void icelattice_register_handle(void *lmp)
{
  icelattice_register(static_cast<LAMMPS *>(lmp));
}

// the folder of the material sets: share/icelattice/potentials beside the bin/ of this
// executable (an installed lmp_ice), else the source tree's potentials/ (build/lmp_ice)
static std::string potentials_dir()
{
#if defined(ICELATTICE_REL_POTENTIALS) && defined(ICELATTICE_SOURCE_POTENTIALS)
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n > 0) {
    std::string dir(exe, n);
    dir = dir.substr(0, dir.find_last_of('/'));
    const std::string installed = dir + "/" + ICELATTICE_REL_POTENTIALS;
    struct stat st;
    char real[PATH_MAX];
    if (stat(installed.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
      return realpath(installed.c_str(), real) ? std::string(real) : installed;
  }
  return ICELATTICE_SOURCE_POTENTIALS;
#else
  return "potentials";
#endif
}

int icelattice_main(int argc, char **argv, void (*also)(LAMMPS *))
{
  MPI_Init(&argc, &argv);
  auto lmp = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  icelattice_register(lmp);
  if (also) also(lmp);
  // decks include material sets as ${ICELATTICE_POTENTIALS}/sea_ice.brittle; -var
  // ICELATTICE_POTENTIALS DIR on the command line takes precedence (an index variable)
  lmp->input->one("variable ICELATTICE_POTENTIALS index \"" + potentials_dir() + "\"");
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
