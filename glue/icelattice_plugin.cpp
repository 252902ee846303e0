/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Entry point for LAMMPS's `plugin load icelatticeplugin.so` (PLUGIN package).
------------------------------------------------------------------------- */

#include "icelattice.h"
#include "icelattice_styles.h"

#include "lammpsplugin.h"
#include "version.h"

using namespace LAMMPS_NS;

template <class T> static void *plugin_bond(void *lmp)
{
  return (void *) icelattice_bond_creator<T>((LAMMPS *) lmp);
}
template <class T> static void *plugin_pair(void *lmp)
{
  return (void *) icelattice_pair_creator<T>((LAMMPS *) lmp);
}
template <class T> static void *plugin_fix(void *lmp, int narg, char **arg)
{
  return (void *) icelattice_fix_creator<T>((LAMMPS *) lmp, narg, arg);
}
template <class T> static void *plugin_compute(void *lmp, int narg, char **arg)
{
  return (void *) icelattice_compute_creator<T>((LAMMPS *) lmp, narg, arg);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "IceLattice developers";
  plugin.handle = handle;
#define ICE_STYLE(kind, sname, sinfo) \
  plugin.style = kind;                \
  plugin.name = sname;                \
  plugin.info = "IceLattice " ICELATTICE_VERSION ": " sinfo;
#define ICE_BOND(name, Class, info)              \
  ICE_STYLE("bond", name, info)                  \
  plugin.creator.v1 = (lammpsplugin_factory1 *) &plugin_bond<Class>; \
  (*reg)(&plugin, lmp);
#define ICE_PAIR(name, Class, info)              \
  ICE_STYLE("pair", name, info)                  \
  plugin.creator.v1 = (lammpsplugin_factory1 *) &plugin_pair<Class>; \
  (*reg)(&plugin, lmp);
#define ICE_FIX(name, Class, info)               \
  ICE_STYLE("fix", name, info)                   \
  plugin.creator.v2 = (lammpsplugin_factory2 *) &plugin_fix<Class>; \
  (*reg)(&plugin, lmp);
#define ICE_COMPUTE(name, Class, info)           \
  ICE_STYLE("compute", name, info)               \
  plugin.creator.v2 = (lammpsplugin_factory2 *) &plugin_compute<Class>; \
  (*reg)(&plugin, lmp);
  ICELATTICE_STYLES
}
