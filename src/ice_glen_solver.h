/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Implicit step of a Maxwell element: a linear spring k in series with a
   Glen's-law dashpot F = B (d delta_v/dt)^(1/n). Given the total elongation
   at the end of the step, delta, and the viscous part at its start, dv_old,
   find dv_new such that the spring and the dashpot carry the same force:
       k (delta - dv_new) = B sgn(y) |y/dt|^(1/n),   y = dv_new - dv_old.
   With e = delta - dv_old, y has the sign of e and u = |y| is the one root
   in [0, |e|] of  k (|e| - u) = B (u/dt)^(1/n)  (left side falls, right side
   rises). In the dashpot's rate w = (u/dt)^(1/n):
       k dt w^n + B w - k |e| = 0.
   n = 3: the depressed cubic w^3 + p w - q = 0 (p = B/(k dt) > 0, q = |e|/dt)
   has one real root, w = A - C with A = cbrt(q/2 + sqrt(q^2/4 + p^3/27)),
   A C = p/3; it is evaluated as w = q / (A^2 + A C + C^2), a sum of positive
   terms, so that no cancellation occurs when p >> q (stiff dashpot). Other
   n: Newton's method on the convex (n >= 1) or concave (n < 1) g(w),
   safeguarded by bisection on the bracket [0, w_max].
   The force is returned from the dashpot side, F = sgn(e) B w, which keeps
   full relative precision also when the dashpot is weak (u close to |e|).
------------------------------------------------------------------------- */

#ifndef ICE_GLEN_SOLVER_H
#define ICE_GLEN_SOLVER_H

#include <cmath>

namespace IceLattice {

struct MaxwellStep {
  double dv;       // viscous elongation at the end of the step
  double force;    // force of the element at the end of the step (tension > 0)
};

inline MaxwellStep maxwell_glen_step(double k, double B, double n, double dt, double delta,
                                     double dv_old)
{
  const double e = delta - dv_old;
  if (e == 0.0 || dt <= 0.0) return {dv_old, k * e};
  const double ae = std::fabs(e);
  const double s = (e > 0.0) ? 1.0 : -1.0;
  double w;    // dashpot rate^(1/n) at the end of the step
  if (n == 3.0) {
    const double p = B / (k * dt);
    const double q = ae / dt;
    const double A = std::cbrt(0.5 * q + std::sqrt(0.25 * q * q + p * p * p / 27.0));
    const double C = p / (3.0 * A);
    w = q / (A * A + A * C + C * C);
  } else if (n == 1.0) {
    w = k * ae / (k * dt + B);    // linear dashpot: exact
  } else {
    // bracket: g(0) = -k|e| < 0; g(w) >= 0 at w = min((|e|/dt)^(1/n), k|e|/B)
    double lo = 0.0;
    double hi = std::fmin(std::pow(ae / dt, 1.0 / n), k * ae / B);
    w = hi;
    for (int iter = 0; iter < 200; iter++) {
      const double wn = std::pow(w, n);
      const double g = k * dt * wn + B * w - k * ae;
      if (g > 0.0)
        hi = w;
      else
        lo = w;
      const double dg = k * dt * n * wn / w + B;
      double next = w - g / dg;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);    // safeguard
      if (std::fabs(next - w) <= 1e-15 * w || hi - lo <= 1e-15 * hi) {
        w = next;
        break;
      }
      w = next;
    }
  }
  const double u = (n == 3.0) ? dt * w * w * w : dt * std::pow(w, n);
  return {dv_old + s * std::fmin(u, ae), s * B * w};
}

}    // namespace IceLattice

#endif
