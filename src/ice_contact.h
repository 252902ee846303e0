/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_ICE_CONTACT_H
#define LMP_ICE_CONTACT_H

#include "ice_args.h"

#include <string>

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
// 0: a contact pushes, never pulls, and the contact ends when F_n reaches 0. Coulomb
// friction acts through a tangential spring on the tangential displacement xi since
// the contact began:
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

// the default tangential stiffness, kt = 0.5 kn
constexpr double KT_PER_KN_DEFAULT = 0.5;

// The one grammar, ranges and defaults of the contact law's coefficients, for
// pair_coeff of pair ice/contact and for fix ice/indenter (as LAMMPS's pair granular
// and fix wall/gran share one sub-model parser):
//
//   kn K [damp C] [mu MU] [kt KT] [limit_damping]       (keywords, in any order)
//
//   kn K            normal spring, K > 0; required
//   damp C          normal dashpot, C >= 0; default 0
//   mu MU           Coulomb friction coefficient, MU >= 0; default 0 (no friction)
//   kt KT           tangential spring, KT >= 0; default 0.5 K; used only with MU > 0
//                   (without friction the contact has no tangential spring)
//   limit_damping   clip F_n at 0 (default: not clipped)
//
// The geometry is not part of the law: a command reads its own keywords (the pair's
// contact distance d, the indenter's radius and move) in the same loop,
//
//   ContactLawParser law(lmp, args, usage);
//   for (int iarg = first; iarg < narg;) {
//     if (const int next = law.parse(narg, arg, iarg)) { iarg = next; continue; }
//     ... the command's own keywords; otherwise an error naming the word and the usage
//   }
//   const ContactCoeff c = law.coefficients();    // the defaults; an error without kn
//
// Errors name the command (ArgParser's), the coefficient and its range, e.g.
// "Fix ice/indenter: mu (friction coefficient) must be >= 0, got -0.1".
class ContactLawParser {
 public:
  static const char GRAMMAR[];    // "kn K [damp C] [mu MU] [kt KT] [limit_damping]"
  // usage: the command's whole syntax, for the message when kn is missing
  ContactLawParser(LAMMPS_NS::LAMMPS *lmp, const ArgParser &args, std::string usage);
  // arg[iarg] is one of the law's keywords: it is read with its value and the index of
  // the next word is returned; 0 when it is not one of them
  int parse(int narg, char **arg, int iarg);
  // the coefficients read, with the defaults
  ContactCoeff coefficients() const;
  // the keyword arg[iarg] needs n values after it: an error naming it otherwise
  static void need_values(const ArgParser &args, int narg, char **arg, int iarg, int n);

 private:
  LAMMPS_NS::LAMMPS *lmp;
  ArgParser args;
  std::string usage;
  ContactCoeff law;
  bool kn_given = false;
  double kt = -1.0;    // < 0: not given
};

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
