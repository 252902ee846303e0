/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_ICE_CONTACT_H
#define LMP_ICE_CONTACT_H

namespace IceLattice {

// The one contact law of IceLattice, for contacts between nodes (pair ice/contact)
// and between a node and a rigid structure (fix ice/indenter). A node is a disk (2-D)
// or sphere (3-D); where it overlaps the other body by delta it is pushed along the
// unit normal n (pointing from the other body to the node) with
//
//   F_n = kn delta - C v_n          (v_n = v_r . n, < 0 approaching)
//
// By default the dashpot force is not clipped: F_n may turn attractive in the last
// part of a fast separation, so that the restitution coefficient of a collision is the
// analytic one of the linear spring-dashpot, e = exp(-pi zeta / sqrt(1 - zeta^2)),
// zeta = C / (2 sqrt(kn m_eff)), as in LAMMPS's GRANULAR hooke models: a user picks C
// from e. With limit_damping (GRANULAR's keyword of the same name) F_n is clipped at
// 0: a contact pushes, never pulls, and the contact ends when F_n reaches 0. Coulomb friction acts through a tangential spring on the tangential
// displacement xi since the contact began:
//
//   F_t = -kt xi,   |F_t| <= mu |F_n|   (slip: xi is cut back to the limit)
//
// When the contact turns, xi is rotated into the new tangent plane with its length
// kept (a rigid rotation of the contact does not load the spring, as in GRANULAR).
// Forces act at the centres: no rotation of the nodes.
struct ContactCoeff {
  double kn = 0.0;      // normal spring (force/distance)
  double damp = 0.0;    // normal dashpot C (force/velocity)
  double mu = 0.0;      // Coulomb friction coefficient
  double kt = 0.0;      // tangential spring (force/distance); 0: no tangential force
  bool limit_damping = false;    // clip F_n at 0
  // the contact keeps a history (tangential spring, last step's normal velocity)
  bool keeps_history() const { return kt > 0.0 || damp > 0.0; }
};

// the default tangential stiffness of a structure contact, kt = 0.5 kn (the ratio the
// examples use for node contacts as well)
constexpr double KT_PER_KN_DEFAULT = 0.5;

// History of one contact: [0..2] the tangential spring xi, [3..5] v_n n of the last
// step (for the dissipation, and for repeating that step's force at the setup of a
// following run, when the velocities are no longer the half-step ones the step saw).
// All six change sign with the order of the pair (what FixNeighHistory assumes).
constexpr int NHISTORY = 6;
constexpr int HISTORY_VN = 3;

enum class ContactStep {
  ADVANCE,    // a new time step: the springs move on, energy is dissipated
  REPEAT,     // the force of the current step again (setup of a run)
  STATIC      // energy minimization: no time, no velocities
};

struct ContactForce {
  double fn = 0.0;            // normal force (> 0: repulsive)
  double f[3] = {0, 0, 0};    // force on the node
  double spring_energy = 0.0;    // kn delta^2/2 + kt |xi|^2/2
  // energy dissipated in this step (ADVANCE only), by the normal dashpot and by slip
  double dissipated_damp = 0.0, dissipated_slip = 0.0;
};

// one contact in contact: overlap delta > 0, unit normal n, velocity vr of the node
// relative to the other body, history h (NHISTORY values; nullptr unless
// keeps_history()), touching: the contact existed in the last step
ContactForce contact_force(const ContactCoeff &c, double delta, const double n[3], const double vr[3],
                           double *h, bool touching, double dt, ContactStep step);

// a contact that opened in this step: the dissipation of its last step (ADVANCE),
// then the history is cleared
void contact_release(const ContactCoeff &c, double *h, const double vr[3], double dt, ContactStep step,
                     double &dissipated_damp, double &dissipated_slip);

}    // namespace IceLattice

#endif
