/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   The contact law (ice_contact.h). Dissipation of a step follows
   velocity-Verlet: the mean of the forces at its two ends over its
   displacement. The grammar of its coefficients (ContactLawParser), one
   for pair_coeff ice/contact and fix ice/indenter.
------------------------------------------------------------------------- */

#include "ice_contact.h"

#include "utils.h"

#include <cmath>
#include <cstring>

namespace IceLattice {

const char ContactLawParser::GRAMMAR[] = "kn K [damp C] [mu MU] [kt KT] [limit_damping]";

ContactLawParser::ContactLawParser(LAMMPS_NS::LAMMPS *lmp, const ArgParser &args, std::string usage) :
    lmp(lmp), args(args), usage(std::move(usage))
{
}

void ContactLawParser::need_values(const ArgParser &args, int narg, char **arg, int iarg, int n)
{
  if (iarg + n >= narg) args.fail(fmt::format("keyword {} needs {} value(s)", arg[iarg], n));
}

int ContactLawParser::parse(int narg, char **arg, int iarg)
{
  const char *key = arg[iarg];
  if (strcmp(key, "limit_damping") == 0) {
    law.limit_damping = true;
    return iarg + 1;
  }
  double *value = nullptr;
  std::string what;
  ArgParser::Range range = ArgParser::NONNEG;
  if (strcmp(key, "kn") == 0) {
    value = &law.kn;
    what = fmt::format("kn (normal spring, {})", unit(lmp, "stiffness"));
    range = ArgParser::POSITIVE;
    kn_given = true;
  } else if (strcmp(key, "damp") == 0) {
    value = &law.damp;
    what = fmt::format("damp (normal dashpot, {})", unit(lmp, "damping"));
  } else if (strcmp(key, "mu") == 0) {
    value = &law.mu;
    what = "mu (friction coefficient)";
  } else if (strcmp(key, "kt") == 0) {
    value = &kt;
    what = fmt::format("kt (tangential spring, {})", unit(lmp, "stiffness"));
  } else {
    return 0;
  }
  need_values(args, narg, arg, iarg, 1);
  *value = args.number(what, arg[iarg + 1], range);
  return iarg + 2;
}

ContactCoeff ContactLawParser::coefficients() const
{
  if (!kn_given)
    args.fail(fmt::format("the contact law needs its normal spring 'kn K': expected '{}'", usage));
  ContactCoeff c = law;
  // the tangential spring acts only with friction
  const double k = (kt < 0.0) ? KT_PER_KN_DEFAULT * law.kn : kt;
  c.kt = (law.mu > 0.0) ? k : 0.0;
  return c;
}

ContactForce contact_force(const ContactCoeff &c, double delta, const double n[3], const double vr[3],
                           double *h, bool touching, double dt, ContactStep step)
{
  ContactForce out;
  const bool advance = step == ContactStep::ADVANCE;
  double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
  // the setup of a run repeats the force of the current step: with the v_n of that
  // step (velocity-Verlet's half-step velocity), not the full-step one
  if (step == ContactStep::STATIC)
    vn = 0.0;
  else if (!advance && h && touching)
    vn = h[HISTORY_VN] * n[0] + h[HISTORY_VN + 1] * n[1] + h[HISTORY_VN + 2] * n[2];

  // normal force: spring + dashpot
  double fn = c.kn * delta - c.damp * vn;
  if (c.limit_damping && fn < 0.0) fn = 0.0;
  out.fn = fn;
  out.f[0] = fn * n[0];
  out.f[1] = fn * n[1];
  out.f[2] = fn * n[2];
  out.spring_energy = 0.5 * c.kn * delta * delta;
  if (!h) return out;

  // relative displacement of this step: the velocities are those of half a step ago
  const double dx = vr[0] * dt, dy = vr[1] * dt, dz = vr[2] * dt;
  double *const hv = h + HISTORY_VN;
  if (advance) {
    out.dissipated_damp = 0.5 * c.damp * (vn * vn * dt + hv[0] * dx + hv[1] * dy + hv[2] * dz);
    hv[0] = vn * n[0];
    hv[1] = vn * n[1];
    hv[2] = vn * n[2];
  }
  if (c.kt <= 0.0) return out;

  // friction: tangential spring xi, Coulomb limit mu |F_n|
  double *const xi = h;
  double sx = 0.0, sy = 0.0, sz = 0.0;    // tangential displacement of this step
  if (advance) {
    // the contact turned: rotate xi into the new tangent plane, length kept
    const double xin = xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2];
    if (xin != 0.0) {
      const double len2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
      xi[0] -= xin * n[0];
      xi[1] -= xin * n[1];
      xi[2] -= xin * n[2];
      const double prj2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
      const double keep = (prj2 > 0.0) ? sqrt(len2 / prj2) : 0.0;
      xi[0] *= keep;
      xi[1] *= keep;
      xi[2] *= keep;
    }
    sx = dx - vn * n[0] * dt;
    sy = dy - vn * n[1] * dt;
    sz = dz - vn * n[2] * dt;
    xi[0] += sx;
    xi[1] += sy;
    xi[2] += sz;
  }
  double ftx = -c.kt * xi[0], fty = -c.kt * xi[1], ftz = -c.kt * xi[2];
  const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
  const double ftmax = c.mu * fabs(fn);
  if (ft2 > ftmax * ftmax) {
    // slip: the force is the Coulomb limit, the spring is cut back to it
    const double scale = ftmax / sqrt(ft2);
    ftx *= scale;
    fty *= scale;
    ftz *= scale;
    if (advance) {
      // T = xi before the cut, s = scale: the work of the mean force over the step
      // minus the change of the spring energy, kt/2 (1 - s) ((1 + s) |T|^2 - T.S)
      const double t2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
      const double ts = xi[0] * sx + xi[1] * sy + xi[2] * sz;
      out.dissipated_slip = 0.5 * c.kt * (1.0 - scale) * ((1.0 + scale) * t2 - ts);
      xi[0] *= scale;
      xi[1] *= scale;
      xi[2] *= scale;
    }
  }
  out.f[0] += ftx;
  out.f[1] += fty;
  out.f[2] += ftz;
  out.spring_energy += 0.5 * c.kt * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
  return out;
}

void contact_release(const ContactCoeff &c, double *h, const double vr[3], double dt, ContactStep step,
                     double &dissipated_damp, double &dissipated_slip)
{
  dissipated_damp = dissipated_slip = 0.0;
  if (!h) return;
  if (step == ContactStep::ADVANCE) {
    const double dx = vr[0] * dt, dy = vr[1] * dt, dz = vr[2] * dt;
    const double *hv = h + HISTORY_VN;
    // the dashpot force of the last step over this step's displacement
    dissipated_damp = 0.5 * c.damp * (hv[0] * dx + hv[1] * dy + hv[2] * dz);
    // the tangential spring released: its energy and its last force's work
    dissipated_slip = 0.5 * c.kt * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2] + h[0] * dx + h[1] * dy + h[2] * dz);
  }
  for (int k = 0; k < NHISTORY; k++) h[k] = 0.0;
}

}    // namespace IceLattice
