/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_ICE_RANDOM_FIELD_H
#define LMP_ICE_RANDOM_FIELD_H

#include <cstdint>
#include <string>
#include <vector>

namespace IceLattice {

enum class Marginal { WEIBULL, LOGNORMAL, NORMAL };
enum class Kernel { GAUSSIAN, EXPONENTIAL };

struct FieldSpec {
  Marginal marginal = Marginal::LOGNORMAL;
  double value = 0.0;    // Weibull modulus m, or the coefficient of variation
  double corr = 0.0;     // correlation length L (0: independent values)
  Kernel kernel = Kernel::GAUSSIAN;
  std::uint64_t seed = 1;
  double dx = 0.0;       // grid spacing (0: L/8)

  // correlation of the Gaussian field at separation r: exp(-(r/L)^2) or exp(-r/L)
  double rho(double r) const;
  // the factor of unit mean with the requested marginal, from a standard normal g
  double factor(double g) const;
};

// a standard normal value from the seed and a position alone (corr 0: the bond's
// mid-point; the same bits give the same value on every rank)
double hashed_normal(std::uint64_t seed, const double x[3]);
// the standard normal distribution and its inverse
double normal_cdf(double z);
double normal_quantile(double p);

// A stationary Gaussian random field of unit variance and correlation spec.rho on a
// regular grid, by circulant embedding (the spectral method, FFTW real-to-complex
// transforms): the grid covers [lo, hi] in each non-periodic dimension, padded so that
// the embedding's wrap-around correlation is below rho(3L) (Gaussian kernel) or
// rho(8L) (exponential), and exactly one period in a periodic dimension (the field is
// then periodic). The white noise comes from the seed point by point in grid order, so
// the field is the same on every MPI rank that builds it.
class RandomField {
 public:
  struct Grid {
    int dim = 2;
    int n[3] = {1, 1, 1};         // points kept (the region)
    int nfft[3] = {1, 1, 1};      // points of the transform (region + padding)
    double lo[3] = {0, 0, 0}, dx[3] = {1, 1, 1};
    bool periodic[3] = {false, false, false};
    double bytes() const;         // memory the transforms need
  };
  // the grid for these bounds (distance units); period[d] used where periodic[d]
  static Grid plan(const FieldSpec &spec, int dim, const double lo[3], const double hi[3],
                   const bool periodic[3], const double period[3]);
  // make the field on the grid; returns the embedding's negative spectral mass
  // (clipped; 0 for an exact embedding)
  double build(const FieldSpec &spec, const Grid &grid);
  bool built() const { return !values.empty(); }
  void release() { std::vector<double>().swap(values); }
  // the field at x (multilinear interpolation, scaled to unit variance)
  double sample(const double x[3]) const;

 private:
  FieldSpec spec;
  Grid g;
  std::vector<double> values;    // n[0] x n[1] x n[2], last index fastest
};

}    // namespace IceLattice

#endif
