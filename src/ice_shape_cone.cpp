/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   fix ice/indenter cone x y z1 r1 z2 r2: a rigid solid truncated cone
   around the vertical line through (x, y), radius r1 at z1 and r2 at z2
   (3-D); nodes are kept outside its side and both end faces.
------------------------------------------------------------------------- */

#include "ice_args.h"
#include "ice_shape.h"

#include "utils.h"

#include <cmath>

namespace IceLattice {

namespace {

class Cone : public Shape {
 public:
  Cone(const ArgParser &args, char **arg);
  double overlap(const double *xi, const double *d, double radius, double *n) const override;

 private:
  double x0, y0;              // the axis at the start (before any move)
  double z1, r1, z2, r2;      // z1 < z2
};

Cone::Cone(const ArgParser &args, char **arg)
{
  x0 = args.number("cone axis x", arg[0]);
  y0 = args.number("cone axis y", arg[1]);
  z1 = args.number("z1", arg[2]);
  r1 = args.number("r1", arg[3]);
  z2 = args.number("z2", arg[4]);
  r2 = args.number("r2", arg[5]);
  if (r1 < 0.0 || r2 < 0.0)
    args.fail(fmt::format("the cone's radii must be >= 0 (r1 = {}, r2 = {})", arg[3], arg[5]));
  if (r1 == 0.0 && r2 == 0.0) args.fail("the cone has r1 = r2 = 0: it is a line, not a structure");
  if (!(z1 < z2)) args.fail(fmt::format("the cone needs z1 < z2 (got z1 = {}, z2 = {})", arg[2], arg[4]));
}

// in the meridian half-plane (rho, z) of the node the solid's section is the trapezoid
// (0,z1)-(r1,z1)-(r2,z2)-(0,z2); the nearest point of its bottom, side and top edges
// gives the distance (outside) or the depth (inside) and the normal
double Cone::overlap(const double *xi, const double *d, double radius, double *n) const
{
  const double dx = xi[0] - x0 - d[0], dy = xi[1] - y0 - d[1];
  const double z = xi[2] - d[2];
  const double rho = sqrt(dx * dx + dy * dy);
  // quick reject: beyond the bounding cylinder by R
  const double rmax = (r1 > r2) ? r1 : r2;
  if (rho >= rmax + radius || z <= z1 - radius || z >= z2 + radius) return 0.0;
  // the three edges, each from P to Q, with the outward normal of the solid
  const double len = sqrt((r2 - r1) * (r2 - r1) + (z2 - z1) * (z2 - z1));
  const double edges[3][6] = {
      {0.0, z1, r1, z1, 0.0, -1.0},                           // bottom
      {r1, z1, r2, z2, (z2 - z1) / len, -(r2 - r1) / len},    // side
      {r2, z2, 0.0, z2, 0.0, 1.0}};                           // top
  const bool inside_z = (z > z1 && z < z2);
  const double rside = r1 + (r2 - r1) * (z - z1) / (z2 - z1);
  const bool inside = inside_z && rho < rside;
  double best = 1e300, nr = 0.0, nz = 0.0;
  for (const auto &e : edges) {
    const double ex = e[2] - e[0], ez = e[3] - e[1];
    const double l2 = ex * ex + ez * ez;
    if (l2 <= 0.0) continue;    // a radius 0: no cap there
    double t = ((rho - e[0]) * ex + (z - e[1]) * ez) / l2;
    t = (t < 0.0) ? 0.0 : ((t > 1.0) ? 1.0 : t);
    const double qr = e[0] + t * ex, qz = e[1] + t * ez;
    const double dist = sqrt((rho - qr) * (rho - qr) + (z - qz) * (z - qz));
    if (dist < best) {
      best = dist;
      if (!inside && dist > 0.0) {
        nr = (rho - qr) / dist;
        nz = (z - qz) / dist;
      } else {
        nr = e[4];
        nz = e[5];
      }
    }
  }
  const double delta = inside ? radius + best : radius - best;
  if (delta <= 0.0) return 0.0;
  // back to 3-D: rho's direction, or x on the axis
  const double ux = (rho > 0.0) ? dx / rho : 1.0, uy = (rho > 0.0) ? dy / rho : 0.0;
  n[0] = nr * ux;
  n[1] = nr * uy;
  n[2] = nz;
  return delta;
}

std::unique_ptr<Shape> create(const ArgParser &args, char **arg)
{
  return std::make_unique<Cone>(args, arg);
}

}    // namespace

extern const ShapeType SHAPE_CONE = {"cone", "x y z1 r1 z2 r2", 3, create};

}    // namespace IceLattice
