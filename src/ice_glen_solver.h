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
   method w <- (2 w^3 + q)/(3 w^2 + p), on the signed rate and q = e/dt (the
   cubic is odd, so no branch on the sign; while w and q agree in sign, a
   ratio of terms of one sign: no cancellation), usually converges in one
   iteration. step() accepts an iterate when its residual shows that the
   next change would be below 1e-10 |w|; otherwise (at most 6 iterations,
   e.g. after the rate reversed) the closed form above is used. The force
   loop calls step_warm() first: one Newton step, accepted on a cheaper test
   with a tolerance of its own (bond_style keyword tol, 1e-6 by default; see
   there), and step() only where that is not accepted.
------------------------------------------------------------------------- */

#ifndef ICE_GLEN_SOLVER_H
#define ICE_GLEN_SOLVER_H

#include <cmath>

namespace IceLattice {

struct MaxwellStep {
  double dv;       // viscous elongation at the end of the step
  double force;    // force of the element at the end of the step (tension > 0)
  double w;        // the dashpot's rate^(1/n) in the step, signed (a warm start for the next)
};

// One element's constants for a time step dt; step() advances one element.
struct MaxwellGlen {
  // default accuracy of step_warm(): the rate to 1e-6 of max(|w0|, |w|), far
  // below the error of the backward-Euler step itself (first order in dt)
  static constexpr double TOL_DEFAULT = 1e-6;

  double k, B, n, dt;
  double p, dtinv;    // n = 3: p = B/(k dt); 1/dt
  double w0sq_max;      // n = 3 and dt > 0: 0.9e8 p, step_warm()'s limit on w0^2; else -1
  double tol_d2;      // n = 3 and dt > 0: tol p / 3, step_warm()'s limit on d^2; else -1
  double p_fast;      // n = 3 and dt > 0: p; else 1 (step_warm() then never accepts)

  MaxwellGlen(double k_, double B_, double n_, double dt_, double tol = TOL_DEFAULT) :
      k(k_), B(B_), n(n_), dt(dt_), p(dt_ > 0.0 ? B_ / (k_ * dt_) : 0.0),
      dtinv(dt_ > 0.0 ? 1.0 / dt_ : 0.0), w0sq_max((n_ == 3.0 && dt_ > 0.0) ? 0.9e8 * p : -1.0),
      tol_d2((n_ == 3.0 && dt_ > 0.0) ? tol * p / 3.0 : -1.0),
      p_fast((n_ == 3.0 && dt_ > 0.0) ? p : 1.0)
  {
  }

  // The common case, kept small for the force loop: n = 3, one Newton step
  // from the rate of the bond's previous step, w0. Returns false, with out
  // untouched, when that step is not accepted; the caller then calls
  // step_cold(). Error bound: for the cubic, g(w) = (2 w0 + w) d^2 exactly
  // at the iterate w = w0 + d, and g' >= p everywhere, so |w - w_root| <=
  // |2 w0 + w| d^2 / p; with s = max(|w0|, |w|), |2 w0 + w| <= 3 s, so
  // d^2 <= tol p / 3 puts the rate within tol s of the root: one comparison,
  // whose threshold is a constant of the bond type, waits on the iterate
  // (relative to |w| itself while the rate keeps its sign; a rate that
  // reverses is resolved to tol of its previous size). Only while
  // w0^2 <= 0.9e8 p (then w^2 < 1e8 p: the dashpot takes at most 1 - 1e-8
  // of e, so dv stays between dv_old and delta, to within the tolerance of
  // the rate, without a clamp); a weaker dashpot
  // (3 w^2 >> p) or a larger change of the rate goes to step_cold(). With
  // tol = 1e-6 and the paper's sea ice (k = 1 GN/m, B = 19 MN s^(1/3) m^(-1/3),
  // dt = 1.78e-4 s: p = 107) a bond is accepted while its spring stretches
  // at less than p^1.5 sqrt(tol/3) = 0.64 m/s (d = that rate / g'(w0): the
  // relative velocity of its atoms less the dashpot's creep rate).
#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  inline bool step_warm(double delta, double dv_old, double w0, MaxwellStep &out) const
  {
    const double w02 = w0 * w0;
    const double dginv = 1.0 / (3.0 * w02 + p_fast);    // 1/g'(w0): needs w0 only, starts early
    const double thr = (w02 <= w0sq_max) ? tol_d2 : -1.0;
    const double e = delta - dv_old;
    const double q = e * dtinv;
    const double w = (2.0 * w02 * w0 + q) * dginv;
    const double d = w - w0;
    if (!(d * d <= thr)) return false;
    out = {dv_old + (dt * w) * (w * w), B * w, w};
    return true;
  }

  // everything else, out of line so that the force loop stays small
#if defined(__GNUC__)
  __attribute__((noinline))
#endif
  MaxwellStep step_cold(double delta, double dv_old, double wguess) const
  {
    return step(delta, dv_old, wguess);
  }

#if defined(__GNUC__)
  __attribute__((always_inline))
#endif
  inline MaxwellStep step(double delta, double dv_old, double wguess = 0.0) const
  {
    const double e = delta - dv_old;
    if (e == 0.0 || dt <= 0.0) return {dv_old, k * e, 0.0};
    if (n == 3.0) {
      // signed: w^3 + p w - q = 0 is odd in (w, q), so w has the sign of q = e/dt
      const double q = e * dtinv;
      double w = wguess;
      bool done = false;
      if (w != 0.0) {
        // Newton from the previous step's rate; accept an iterate once its
        // residual shows that the next change would be below 1e-10 |w|:
        // |g(w)| <= 1e-10 |w| g'(w) (no extra division)
        for (int iter = 0; iter < 6; iter++) {
          const double w2 = w * w;
          w = (2.0 * w2 * w + q) / (3.0 * w2 + p);
          const double wn2 = w * w;
          if (std::fabs((wn2 + p) * w - q) <= 1e-10 * std::fabs(w) * (3.0 * wn2 + p)) {
            done = true;
            break;
          }
        }
      }
      if (!done) {    // closed form, on |q|
        const double aq = std::fabs(q);
        const double A = std::cbrt(0.5 * aq + std::sqrt(0.25 * aq * aq + p * p * p / 27.0));
        const double C = p / (3.0 * A);
        w = std::copysign(aq / (A * A + A * C + C * C), q);
      }
      // the viscous increment dt w^3 has the sign of e and stays below |e|
      const double y = dt * w * w * w;
      return {dv_old + ((std::fabs(y) < std::fabs(e)) ? y : e), B * w, w};
    }
    const double ae = std::fabs(e);
    const double s = (e > 0.0) ? 1.0 : -1.0;
    double w;    // |dashpot rate|^(1/n) at the end of the step
    if (n == 1.0) {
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
    const double u = dt * std::pow(w, n);
    return {dv_old + s * ((u < ae) ? u : ae), s * B * w, s * w};
  }
};

inline MaxwellStep maxwell_glen_step(double k, double B, double n, double dt, double delta,
                                     double dv_old, double wguess = 0.0)
{
  return MaxwellGlen(k, B, n, dt).step(delta, dv_old, wguess);
}

}    // namespace IceLattice

#endif
