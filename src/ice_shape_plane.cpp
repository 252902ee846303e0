/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   fix ice/indenter plane x y z nx ny nz: the rigid half-space behind the
   plane through (x, y, z) with the normal (nx, ny, nz) towards the ice
   (3-D).
------------------------------------------------------------------------- */

#include "ice_args.h"
#include "ice_shape.h"

#include "utils.h"

#include <cmath>

namespace IceLattice {

namespace {

class Plane : public Shape {
 public:
  Plane(const ArgParser &args, char **arg);
  double overlap(const double *xi, const double *d, double radius, double *n) const override;

 private:
  double p0[3];    // a point of the plane at the start (before any move)
  double pn[3];    // the unit normal, towards the ice
};

Plane::Plane(const ArgParser &args, char **arg)
{
  for (int d = 0; d < 3; d++) {
    p0[d] = args.number("plane point", arg[d]);
    pn[d] = args.number("plane normal", arg[3 + d]);
  }
  const double len = sqrt(pn[0] * pn[0] + pn[1] * pn[1] + pn[2] * pn[2]);
  if (!(len > 0.0) || !std::isfinite(len))
    args.fail(fmt::format("the plane's normal ({} {} {}) must be a finite non-zero vector", arg[3], arg[4], arg[5]));
  for (double &c : pn) c /= len;
}

// the signed distance of the node's centre along the normal; a node that has passed
// the plane is pushed back along the normal
double Plane::overlap(const double *xi, const double *d, double radius, double *n) const
{
  const double dist = (xi[0] - p0[0] - d[0]) * pn[0] + (xi[1] - p0[1] - d[1]) * pn[1] +
      (xi[2] - p0[2] - d[2]) * pn[2];
  if (dist >= radius) return 0.0;
  for (int k = 0; k < 3; k++) n[k] = pn[k];
  return radius - dist;
}

std::unique_ptr<Shape> create(const ArgParser &args, char **arg)
{
  return std::make_unique<Plane>(args, arg);
}

}    // namespace

extern const ShapeType SHAPE_PLANE = {"plane", "x y z nx ny nz", 3, create};

}    // namespace IceLattice
