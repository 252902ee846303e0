/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef ICE_SOFTENING_BRANCH_H
#define ICE_SOFTENING_BRANCH_H

namespace IceLattice {

// The linear softening branch of an element that is elastic (k) up to the stretch u_t at
// its strength f_t = k u_t, then softens linearly to zero force at u_f; unloading and
// reloading from the largest stretch reached follow the secant to the origin
// (ice/softening, and ice/coulomb after it fails in tension).

// Energy dissipated by an element whose largest stretch is u (u_t < u <= u_f): the
// area under the loading curve up to u minus the energy the secant would give back.
inline double damage_energy(double u, double ut, double uf, double ft)
{
  if (u <= ut) return 0.0;
  const double fu = ft * (uf - u) / (uf - ut);
  return 0.5 * ft * ut + 0.5 * (ft + fu) * (u - ut) - 0.5 * fu * u;
}

// The spring's force at stretch u below the end of the branch (u < u_f) for the largest
// stretch um reached so far: elastic, on the softening branch, or on the secant
inline double spring_force(double u, double um, double ut, double uf, double k, double ft)
{
  if (u > ut && u >= um) return ft * (uf - u) / (uf - ut);                // softening
  if (um > ut && u > 0.0) return ft * (uf - um) / ((uf - ut) * um) * u;    // secant
  return k * u;    // elastic, or a damaged element in compression: the full spring
}

}    // namespace IceLattice

#endif
