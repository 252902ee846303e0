/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   The one list of IceLattice styles, used by lmp_ice, the Python
   registration and the plugin.
------------------------------------------------------------------------- */

#ifndef ICELATTICE_STYLES_H
#define ICELATTICE_STYLES_H

#include "bond_ice_brittle.h"
#include "bond_ice_coulomb.h"
#include "bond_ice_softening.h"
#include "bond_ice_viscoelastic.h"
#include "compute_ice_bond_local.h"
#include "compute_ice_cracks.h"
#include "compute_ice_cracks_atom.h"
#include "compute_ice_energy.h"
#include "compute_ice_fragment_atom.h"
#include "compute_ice_fragments.h"
#include "compute_ice_stress_atom.h"
#include "fix_ice_atom_values.h"
#include "fix_ice_bond_state.h"
#include "fix_ice_buoyancy.h"
#include "fix_ice_clear.h"
#include "fix_ice_contact_history.h"
#include "fix_ice_drive.h"
#include "fix_ice_field.h"
#include "fix_ice_handover.h"
#include "fix_ice_indenter.h"
#include "fix_ice_water.h"
#include "pair_ice_contact.h"

#include "pair.h"

// ICE_BOND / ICE_PAIR / ICE_FIX / ICE_COMPUTE (style name, class, one-line description)
#define ICELATTICE_STYLES                                                                 \
  ICE_BOND("ice/brittle", LAMMPS_NS::BondIceBrittle, "brittle spring-dashpot ice element") \
  ICE_BOND("ice/coulomb", LAMMPS_NS::BondIceCoulomb,                                      \
           "element failing on the stress at the bond: tension cut-off, Coulomb envelope, crushing") \
  ICE_BOND("ice/softening", LAMMPS_NS::BondIceSoftening,                                  \
           "brittle element with a softening branch of given work of fracture")            \
  ICE_BOND("ice/viscoelastic", LAMMPS_NS::BondIceViscoelastic,                              \
           "spring in series with a Glen's-law dashpot")                                     \
  ICE_PAIR("ice/contact", LAMMPS_NS::PairIceContact, "contacts of unbonded nodes: spring, dashpot, friction") \
  ICE_FIX("ice/bond/state", LAMMPS_NS::FixIceBondState, "per-bond state of ice bonds")     \
  ICE_FIX("ice/handover", LAMMPS_NS::FixIceHandover, "hand-over of broken bonds to contacts") \
  ICE_FIX("ice/atom/values", LAMMPS_NS::FixIceAtomValues, "per-atom quantities from the bond forces") \
  ICE_FIX("ICE_CONTACT_HISTORY", LAMMPS_NS::FixIceContactHistory, "contact history of pair ice/contact") \
  ICE_FIX("ice/indenter", LAMMPS_NS::FixIceIndenter, "rigid segment pushing ice nodes")     \
  ICE_FIX("ice/drive", LAMMPS_NS::FixIceDrive, "driven boundary with reaction force")      \
  ICE_FIX("ice/buoyancy", LAMMPS_NS::FixIceBuoyancy, "buoyancy and drag below a water line") \
  ICE_FIX("ice/water", LAMMPS_NS::FixIceWater, "water drag on a plan-view sheet")         \
  ICE_FIX("ice/clear", LAMMPS_NS::FixIceClear, "crushed ice leaves the model at a structure") \
  ICE_FIX("ice/field", LAMMPS_NS::FixIceField, "random-field factors of bond strength or stiffness") \
  ICE_COMPUTE("ice/cracks", LAMMPS_NS::ComputeIceCracks, "broken bonds and crack length")      \
  ICE_COMPUTE("ice/cracks/atom", LAMMPS_NS::ComputeIceCracksAtom, "broken bonds per atom")    \
  ICE_COMPUTE("ice/energy", LAMMPS_NS::ComputeIceEnergy, "energy dissipated by ice bonds")       \
  ICE_COMPUTE("ice/stress/atom", LAMMPS_NS::ComputeIceStressAtom, "stress at each node from its bonds") \
  ICE_COMPUTE("ice/bond/local", LAMMPS_NS::ComputeIceBondLocal, "per-bond strength, stiffness, r0, state") \
  ICE_COMPUTE("ice/fragment/atom", LAMMPS_NS::ComputeIceFragmentAtom, "fragment ID of each node from the intact bonds") \
  ICE_COMPUTE("ice/fragments", LAMMPS_NS::ComputeIceFragments, "fragment counts, sizes and size distribution")

template <class T> LAMMPS_NS::Bond *icelattice_bond_creator(LAMMPS_NS::LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> LAMMPS_NS::Pair *icelattice_pair_creator(LAMMPS_NS::LAMMPS *lmp)
{
  return new T(lmp);
}
template <class T> LAMMPS_NS::Fix *icelattice_fix_creator(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}
template <class T>
LAMMPS_NS::Compute *icelattice_compute_creator(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

#endif
