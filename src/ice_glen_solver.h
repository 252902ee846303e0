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
   Warm start (n = 3): given the rate w of the bond's previous step, Newton's
   method w <- (2 w^3 + q)/(3 w^2 + p) (a ratio of positive terms: no
   cancellation) usually converges in one iteration; it is accepted when its
   residual shows that the next change would be below 1e-10 w; otherwise
   (at most 6 iterations) the closed form above is used.
------------------------------------------------------------------------- */

#ifndef ICE_GLEN_SOLVER_H
#define ICE_GLEN_SOLVER_H

#include <cmath>

namespace IceLattice {

struct MaxwellStep {
  double dv;       // viscous elongation at the end of the step
  double force;    // force of the element at the end of the step (tension > 0)
  double w;        // the dashpot's |rate|^(1/n) in the step (a warm start for the next)
};

// One element's constants for a time step dt; step() advances one element.
struct MaxwellGlen {
  double k, B, n, dt;
  double p, dtinv;    // n = 3: p = B/(k dt); 1/dt

  MaxwellGlen(double k_, double B_, double n_, double dt_) :
      k(k_), B(B_), n(n_), dt(dt_), p(dt_ > 0.0 ? B_ / (k_ * dt_) : 0.0),
      dtinv(dt_ > 0.0 ? 1.0 / dt_ : 0.0)
  {
  }

#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  inline MaxwellStep step(double delta, double dv_old, double wguess = 0.0) const
  {
    const double e = delta - dv_old;
    if (e == 0.0 || dt <= 0.0) return {dv_old, k * e, 0.0};
    const double ae = std::fabs(e);
    const double s = (e > 0.0) ? 1.0 : -1.0;
    double w = -1.0;    // dashpot rate^(1/n) at the end of the step
    if (n == 3.0) {
      const double q = ae * dtinv;
      if (wguess > 0.0) {
        // Newton from the previous step's rate; accept an iterate once its
        // residual shows that the next change would be below 1e-10 w:
        // |g(w)| <= 1e-10 w g'(w) (no extra division)
        double wk = wguess;
        for (int iter = 0; iter < 6; iter++) {
          const double w2 = wk * wk;
          wk = (2.0 * w2 * wk + q) / (3.0 * w2 + p);
          const double wk2 = wk * wk;
          if (std::fabs((wk2 + p) * wk - q) <= 1e-10 * wk * (3.0 * wk2 + p)) {
            w = wk;
            break;
          }
        }
      }
      if (w < 0.0) {    // closed form
        const double A = std::cbrt(0.5 * q + std::sqrt(0.25 * q * q + p * p * p / 27.0));
        const double C = p / (3.0 * A);
        w = q / (A * A + A * C + C * C);
      }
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
    return {dv_old + s * ((u < ae) ? u : ae), s * B * w, w};
  }
};

inline MaxwellStep maxwell_glen_step(double k, double B, double n, double dt, double delta,
                                     double dv_old, double wguess = 0.0)
{
  return MaxwellGlen(k, B, n, dt).step(delta, dv_old, wguess);
}

}    // namespace IceLattice

#endif
