// Direct test of the implicit Maxwell-Glen step (src/ice_glen_solver.h) over the whole
// range users will try: B 1e2..1e12, k 1e5..1e12, dt 1e-7..1 s, elongation increments
// of either sign from 1e-12 to 1 m and zero, n = 3 (cubic) and other n (Newton).
// Reference: bisection in long double on k(|e| - u) = B (u/dt)^(1/n), written here
// independently of the solver.
#include "ice_glen_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using IceLattice::maxwell_glen_step;

static long double reference_force(long double k, long double B, long double n, long double dt,
                                   long double e)
{
  // root u in [0, |e|] of g(u) = k(|e| - u) - B (u/dt)^(1/n), then F = sgn(e) k (|e| - u)
  const long double ae = fabsl(e);
  long double lo = 0.0L, hi = ae;
  for (int i = 0; i < 400; i++) {
    const long double mid = 0.5L * (lo + hi);
    const long double g = k * (ae - mid) - B * powl(mid / dt, 1.0L / n);
    if (g > 0.0L)
      lo = mid;
    else
      hi = mid;
  }
  const long double u = 0.5L * (lo + hi);
  // the force from the side that is better conditioned at this root
  const long double fs = k * (ae - u), fd = B * powl(u / dt, 1.0L / n);
  const long double f = (u < 0.5L * ae) ? fs : fd;
  return (e > 0) ? f : -f;
}

static std::vector<double> decades(double lo, double hi)
{
  std::vector<double> v;
  for (double x = lo; x <= hi * 1.0001; x *= 10.0) v.push_back(x);
  return v;
}

TEST(GlenSolver, MatchesReferenceOverTheWholeRange)
{
  const std::vector<double> ns = {3.0, 1.0, 2.0, 4.0, 0.5};
  const std::vector<double> es = {1e-12, 3e-9, 1e-6, 2e-4, 0.05, 1.0};
  int cases = 0;
  double worst = 0.0, worst_warm = 0.0;
  for (double n : ns)
    for (double B : decades(1e2, 1e12))
      for (double k : decades(1e5, 1e12))
        for (double dt : decades(1e-7, 1.0))
          for (double e : es)
            for (double sgn : {1.0, -1.0}) {
              const double dv_old = 0.37 * e;    // an arbitrary earlier viscous part
              const double delta = dv_old + sgn * e;
              const auto st = maxwell_glen_step(k, B, n, dt, delta, dv_old);
              ASSERT_TRUE(std::isfinite(st.force) && std::isfinite(st.dv))
                  << "n " << n << " B " << B << " k " << k << " dt " << dt << " e " << e;
              const long double fref = reference_force(k, B, n, dt, (long double) (delta - dv_old));
              const double rel = std::fabs((double) ((st.force - fref) / fref));
              worst = std::max(worst, rel);
              ASSERT_LT(rel, 1e-9) << "n " << n << " B " << B << " k " << k << " dt " << dt
                                   << " e " << sgn * e << " F " << st.force << " ref " << (double) fref;
              // the viscous part moves toward delta, never past it
              ASSERT_GE(sgn * (st.dv - dv_old), 0.0);
              ASSERT_LE(sgn * (st.dv - dv_old), e * (1 + 1e-15));
              // warm starts (n = 3): near, far above and far below the root, and of the
              // wrong sign (the rate reversed since the last step)
              if (n == 3.0)
                for (double g : {1.0 + 1e-6, 1.3, 0.7, 1e3, 1e-3, 1e12, -1.0, -1e-3, -1e3}) {
                  const auto sw = maxwell_glen_step(k, B, n, dt, delta, dv_old, st.w * g);
                  const double relw = std::fabs((double) ((sw.force - fref) / fref));
                  worst_warm = std::max(worst_warm, relw);
                  ASSERT_LT(relw, 1e-9) << "warm start x" << g << ": n " << n << " B " << B << " k " << k
                                        << " dt " << dt << " e " << sgn * e;
                }
              cases++;
            }
  std::printf("%d cases, worst relative force error %.3e (closed form), %.3e (warm-started Newton)\n",
              cases, worst, worst_warm);
}

TEST(GlenSolver, ZeroIncrementAndZeroRate)
{
  for (double n : {3.0, 2.0}) {
    const auto st = maxwell_glen_step(1e9, 1.9e7, n, 1e-3, 0.25, 0.25);
    EXPECT_EQ(st.force, 0.0);
    EXPECT_EQ(st.dv, 0.25);
  }
}

TEST(GlenSolver, Limits)
{
  // stiff dashpot: the step is elastic, F = k e
  auto st = maxwell_glen_step(1e9, 1e12, 3.0, 1e-7, 1e-6, 0.0);
  EXPECT_NEAR(st.force, 1e3, 1e3 * 1e-6);
  // weak dashpot: the spring relaxes within the step, F = B (e/dt)^(1/3)
  st = maxwell_glen_step(1e12, 1e2, 3.0, 1.0, 1e-3, 0.0);
  EXPECT_NEAR(st.force, 1e2 * std::cbrt(1e-3), 1e-6 * 1e2 * std::cbrt(1e-3));
  // linear dashpot, exact: F = k e B / (k dt + B)
  st = maxwell_glen_step(2e6, 3e5, 1.0, 0.1, 0.02, 0.0);
  EXPECT_NEAR(st.force, 2e6 * 0.02 * 3e5 / (2e6 * 0.1 + 3e5), 1e-9);
}

// The force loop's path: step_warm() (one Newton step from the last step's rate,
// accepted on its own test) and step_cold() where that is not accepted. Over the whole
// range, for warm starts near, far from and of the wrong sign of the root, and for
// tolerances 1e-12 .. 1e-4: the rate is within tol max(|w0|, |w|) of the reference
// (plus round-off), the force is finite, dv moves toward delta, and in a slowly
// changing step (the common case) the warm step is accepted.
TEST(GlenSolver, WarmStepKeepsItsTolerance)
{
  const std::vector<double> es = {1e-12, 3e-9, 1e-6, 2e-4, 0.05, 1.0};
  long accepted = 0, tried = 0, accepted_near = 0, tried_near = 0;
  double worst = 0.0;    // error of the rate in units of tol max(|w0|, |w|)
  for (double tol : {1e-12, 1e-9, 1e-6, 1e-4})
    for (double B : decades(1e2, 1e12))
      for (double k : decades(1e5, 1e12))
        for (double dt : decades(1e-7, 1.0))
          for (double e : es)
            for (double sgn : {1.0, -1.0}) {
              const IceLattice::MaxwellGlen g(k, B, 3.0, dt, tol);
              const double dv_old = 0.37 * e;
              const double delta = dv_old + sgn * e;
              const long double fref = reference_force(k, B, 3.0, dt, (long double) (delta - dv_old));
              const double wref = (double) (fref / B);
              for (double x : {1.0 + 1e-7, 1.0 + 1e-3, 1.3, 0.7, 1e3, 1e-3, 0.0, -1.0, -1e-3, -1e3}) {
                const double w0 = wref * x;
                IceLattice::MaxwellStep st;
                const bool warm = g.step_warm(delta, dv_old, w0, st);
                if (!warm) st = g.step_cold(delta, dv_old, w0);
                tried++;
                accepted += warm;
                if (x == 1.0 + 1e-7) {
                  tried_near++;
                  accepted_near += warm;
                }
                ASSERT_TRUE(std::isfinite(st.force) && std::isfinite(st.dv) && std::isfinite(st.w));
                const double scale = warm ? tol * std::max(std::fabs(w0), std::fabs(st.w)) : 1e-9 * std::fabs(wref);
                const double err = std::fabs(st.w - wref);
                const double roundoff = 1e-14 * std::fabs(wref);
                ASSERT_LE(err, scale + roundoff)
                    << (warm ? "warm" : "cold") << " tol " << tol << " B " << B << " k " << k << " dt "
                    << dt << " e " << sgn * e << " w0/w " << x << " w " << st.w << " ref " << wref;
                if (warm && scale > 0.0) worst = std::max(worst, err / scale);
                EXPECT_DOUBLE_EQ(st.force, B * st.w);
                // dv moves toward delta (by at most e, up to the tolerance of the rate)
                ASSERT_GE(sgn * (st.dv - dv_old), 0.0);
                const double slack = 3.0 * dt * std::pow(scale + std::fabs(wref), 2) * (scale + roundoff);
                ASSERT_LE(sgn * (st.dv - dv_old), e * (1 + 1e-15) + slack);
              }
            }
  std::printf("warm step accepted in %ld of %ld cases (%ld of %ld with w0 = w (1 + 1e-7)); "
              "worst error %.3f of its bound\n",
              accepted, tried, accepted_near, tried_near, worst);
  // a near warm start is accepted wherever the rate is of a size the test can see
  EXPECT_GT(accepted_near, tried_near / 2);
}

TEST(GlenSolver, WarmStepDeclinesWhatItCannotDo)
{
  IceLattice::MaxwellStep st{0.0, 0.0, 0.0};
  // n other than 3, and dt = 0: always the general solver
  EXPECT_FALSE(IceLattice::MaxwellGlen(1e9, 1.9e7, 2.0, 1e-4).step_warm(1e-5, 0.0, 1e-4, st));
  EXPECT_FALSE(IceLattice::MaxwellGlen(1e9, 1.9e7, 3.0, 0.0).step_warm(1e-5, 0.0, 1e-4, st));
  // a dashpot far weaker than the spring at this rate (w^2 > 1e8 p)
  const IceLattice::MaxwellGlen weak(1e12, 1e2, 3.0, 1.0);    // p = 1e-10
  EXPECT_FALSE(weak.step_warm(1e-3, 0.0, 0.1, st));
  // zero rate and zero elongation: accepted, and exact
  const IceLattice::MaxwellGlen g(1e9, 1.9e7, 3.0, 1e-4);
  ASSERT_TRUE(g.step_warm(0.25, 0.25, 0.0, st));
  EXPECT_EQ(st.force, 0.0);
  EXPECT_EQ(st.dv, 0.25);
}
