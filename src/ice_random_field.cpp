/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Stationary Gaussian random fields by circulant embedding (FFTW3), and
   the marginal transforms of fix ice/field.
------------------------------------------------------------------------- */

#include "ice_random_field.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace IceLattice;

namespace {

constexpr double SQRT2 = 1.4142135623730951;
constexpr double TWO_PI = 6.283185307179586;

std::uint64_t splitmix(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

double unit_open(std::uint64_t x)    // (0, 1)
{
  return ((double) (x >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

// the next size >= n with no prime factor above 5 (fast transforms)
int fft_size(int n)
{
  for (int m = std::max(n, 1);; m++) {
    int r = m;
    for (int p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

}    // namespace

double FieldSpec::rho(double r) const
{
  if (corr <= 0.0) return (r == 0.0) ? 1.0 : 0.0;
  const double s = r / corr;
  return (kernel == Kernel::GAUSSIAN) ? std::exp(-s * s) : std::exp(-s);
}

double IceLattice::normal_cdf(double z)
{
  return 0.5 * std::erfc(-z / SQRT2);
}

// Acklam's rational approximation, then one Halley step on erfc
double IceLattice::normal_quantile(double p)
{
  if (p <= 0.0) return -HUGE_VAL;
  if (p >= 1.0) return HUGE_VAL;
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  double x;
  if (p < 0.02425) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - 0.02425) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log(1.0 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double e = normal_cdf(x) - p;
  const double u = e * std::sqrt(TWO_PI) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double FieldSpec::factor(double g) const
{
  switch (marginal) {
    case Marginal::LOGNORMAL: {
      const double s2 = std::log(1.0 + value * value);
      return std::exp(std::sqrt(s2) * g - 0.5 * s2);
    }
    case Marginal::WEIBULL: {
      // F(f) = 1 - exp(-(f/lambda)^m) at probability Phi(g); 1 - Phi(g) = Phi(-g) keeps
      // the upper tail accurate; lambda = 1/Gamma(1 + 1/m) gives unit mean
      const double q = normal_cdf(-g);
      return std::pow(-std::log(q), 1.0 / value) / std::tgamma(1.0 + 1.0 / value);
    }
    case Marginal::NORMAL: {
      if (value == 0.0) return 1.0;
      // 1 + c z truncated at > 0 (z > a = -1/c), by the inverse of the truncated
      // distribution, divided by its mean
      const double a = -1.0 / value;
      const double pa = normal_cdf(a);
      const double z = normal_quantile(pa + normal_cdf(g) * (1.0 - pa));
      const double mean = 1.0 + value * std::exp(-0.5 * a * a) / std::sqrt(TWO_PI) / (1.0 - pa);
      return std::max(1.0 + value * z, 1e-300) / mean;
    }
  }
  return 1.0;
}

double IceLattice::hashed_normal(std::uint64_t seed, const double x[3])
{
  std::uint64_t bits[3];
  std::memcpy(bits, x, sizeof(bits));
  const std::uint64_t h = splitmix(splitmix(splitmix(splitmix(seed) ^ bits[0]) ^ bits[1]) ^ bits[2]);
  const double u1 = unit_open(splitmix(h)), u2 = unit_open(splitmix(h ^ 0xD1B54A32D192ED03ULL));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(TWO_PI * u2);
}

double RandomField::Grid::bytes() const
{
  const double n = (double) nfft[0] * nfft[1] * nfft[2];
  const double last = (dim == 2) ? nfft[1] : nfft[2];
  const double half = n / last * (std::floor(last / 2) + 1);
  // the real array, the complex spectrum, the eigenvalues, the region's values
  return 8.0 * n + 16.0 * half + 8.0 * half + 8.0 * (double) n;
}

RandomField::Grid RandomField::plan(const FieldSpec &spec, int dim, const double lo[3], const double hi[3],
                                    const bool periodic[3], const double period[3])
{
  Grid g;
  g.dim = dim;
  const double dx = (spec.dx > 0.0) ? spec.dx : 0.125 * spec.corr;
  const double padl = (spec.kernel == Kernel::GAUSSIAN) ? 3.0 : 8.0;
  for (int d = 0; d < dim; d++) {
    g.periodic[d] = periodic[d];
    if (periodic[d]) {
      g.n[d] = std::max(1, (int) std::ceil(period[d] / dx - 1e-9));
      g.dx[d] = period[d] / g.n[d];
      g.lo[d] = lo[d];
      g.nfft[d] = g.n[d];
    } else {
      g.dx[d] = dx;
      g.lo[d] = lo[d] - dx;
      g.n[d] = (int) std::ceil((hi[d] - lo[d]) / dx) + 3;
      g.nfft[d] = fft_size(g.n[d] + (int) std::ceil(padl * spec.corr / dx) + 1);
    }
  }
  return g;
}

double RandomField::build(const FieldSpec &s, const Grid &grid)
{
  spec = s;
  g = grid;
  const int N0 = g.nfft[0], N1 = g.nfft[1], N2 = (g.dim == 3) ? g.nfft[2] : 1;
  const int last = (g.dim == 3) ? N2 : N1;
  const std::size_t ntot = (std::size_t) N0 * N1 * N2;
  const std::size_t nhalf = ntot / last * (last / 2 + 1);
  double *real = fftw_alloc_real(ntot);
  fftw_complex *spec_c = fftw_alloc_complex(nhalf);
  int nn[3] = {N0, N1, N2};
  fftw_plan fwd = fftw_plan_dft_r2c(g.dim, nn, real, spec_c, FFTW_ESTIMATE);
  fftw_plan bwd = fftw_plan_dft_c2r(g.dim, nn, spec_c, real, FFTW_ESTIMATE);

  // the correlation on the periodic transform grid, and its spectrum (eigenvalues of
  // the circulant covariance)
  for (int i = 0; i < N0; i++)
    for (int j = 0; j < N1; j++)
      for (int k = 0; k < N2; k++) {
        const double a = std::min(i, N0 - i) * g.dx[0], b = std::min(j, N1 - j) * g.dx[1];
        const double c = (g.dim == 3) ? std::min(k, N2 - k) * g.dx[2] : 0.0;
        real[((std::size_t) i * N1 + j) * N2 + k] = spec.rho(std::sqrt(a * a + b * b + c * c));
      }
  fftw_execute(fwd);
  std::vector<double> root(nhalf);
  double negative = 0.0, total = 0.0;
  for (std::size_t m = 0; m < nhalf; m++) {
    const double lam = spec_c[m][0];
    total += std::fabs(lam);
    if (lam < 0.0) negative -= lam;
    root[m] = (lam > 0.0) ? std::sqrt(lam) : 0.0;
  }

  // white noise, point by point in grid order from the seed alone
  std::mt19937_64 rng(splitmix(spec.seed));
  for (std::size_t m = 0; m < ntot; m += 2) {
    const double u1 = unit_open(rng()), u2 = unit_open(rng());
    const double r = std::sqrt(-2.0 * std::log(u1));
    real[m] = r * std::cos(TWO_PI * u2);
    if (m + 1 < ntot) real[m + 1] = r * std::sin(TWO_PI * u2);
  }
  fftw_execute(fwd);
  for (std::size_t m = 0; m < nhalf; m++) {
    spec_c[m][0] *= root[m];
    spec_c[m][1] *= root[m];
  }
  fftw_execute(bwd);

  // keep the region, unnormalised transforms: divide by the number of points
  values.assign((std::size_t) g.n[0] * g.n[1] * (g.dim == 3 ? g.n[2] : 1), 0.0);
  const int n2 = (g.dim == 3) ? g.n[2] : 1;
  for (int i = 0; i < g.n[0]; i++)
    for (int j = 0; j < g.n[1]; j++)
      for (int k = 0; k < n2; k++)
        values[((std::size_t) i * g.n[1] + j) * n2 + k] = real[((std::size_t) i * N1 + j) * N2 + k] / (double) ntot;

  fftw_destroy_plan(fwd);
  fftw_destroy_plan(bwd);
  fftw_free(real);
  fftw_free(spec_c);
  return (total > 0.0) ? negative / total : 0.0;
}

double RandomField::sample(const double x[3]) const
{
  const int dim = g.dim;
  const int n2 = (dim == 3) ? g.n[2] : 1;
  int i0[3] = {0, 0, 0}, i1[3] = {0, 0, 0};
  double w[3] = {0.0, 0.0, 0.0};
  for (int d = 0; d < dim; d++) {
    double t = (x[d] - g.lo[d]) / g.dx[d];
    if (g.periodic[d]) {
      t = std::fmod(t, (double) g.n[d]);
      if (t < 0.0) t += g.n[d];
    } else {
      t = std::min(std::max(t, 0.0), (double) g.n[d] - 1.000001);
    }
    const int a = std::min((int) std::floor(t), g.n[d] - 1);
    w[d] = t - a;
    i0[d] = a;
    i1[d] = g.periodic[d] ? (a + 1) % g.n[d] : std::min(a + 1, g.n[d] - 1);
  }
  // the corners and their weights
  double val[8], wt[8], pos[8][3];
  int nc = 0;
  for (int cx = 0; cx < 2; cx++)
    for (int cy = 0; cy < 2; cy++)
      for (int cz = 0; cz < (dim == 3 ? 2 : 1); cz++) {
        const int ii = cx ? i1[0] : i0[0], jj = cy ? i1[1] : i0[1], kk = (dim == 3 && cz) ? i1[2] : i0[2];
        wt[nc] = (cx ? w[0] : 1.0 - w[0]) * (cy ? w[1] : 1.0 - w[1]) * (dim == 3 ? (cz ? w[2] : 1.0 - w[2]) : 1.0);
        val[nc] = values[((std::size_t) ii * g.n[1] + jj) * n2 + kk];
        pos[nc][0] = cx * g.dx[0];
        pos[nc][1] = cy * g.dx[1];
        pos[nc][2] = cz * g.dx[2];
        nc++;
      }
  // the interpolated value has variance sum_ab w_a w_b rho(|x_a - x_b|) < 1: scale it
  // back to unit variance, so that every sample is a standard normal
  double v = 0.0, var = 0.0;
  for (int a = 0; a < nc; a++) {
    v += wt[a] * val[a];
    for (int b = 0; b < nc; b++) {
      const double dx = pos[a][0] - pos[b][0], dy = pos[a][1] - pos[b][1], dz = pos[a][2] - pos[b][2];
      var += wt[a] * wt[b] * spec.rho(std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  }
  return (var > 0.0) ? v / std::sqrt(var) : v;
}
