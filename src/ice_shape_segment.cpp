/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   fix ice/indenter segment x1 y1 x2 y2: a rigid straight segment in the
   xy plane (2-D; in 3-D a vertical wall, unbounded in z). The closest
   point of the segment gives the distance, so that it acts like a capsule
   with rounded ends.
------------------------------------------------------------------------- */

#include "ice_args.h"
#include "ice_shape.h"

#include "utils.h"

#include <cmath>

namespace IceLattice {

namespace {

class Segment : public Shape {
 public:
  Segment(const ArgParser &args, char **arg);
  double overlap(const double *xi, const double *d, double radius, double *n) const override;

 private:
  double a0[2], b0[2];    // the end points at the start (before any move)
};

Segment::Segment(const ArgParser &args, char **arg)
{
  a0[0] = args.number("x1", arg[0]);
  a0[1] = args.number("y1", arg[1]);
  b0[0] = args.number("x2", arg[2]);
  b0[1] = args.number("y2", arg[3]);
  const double ex = b0[0] - a0[0], ey = b0[1] - a0[1];
  if (!std::isfinite(ex * ex + ey * ey))
    args.fail(fmt::format("the segment ({},{})-({},{}) is too long: its squared length overflows a double "
                          "(give a length below about 1e150)",
                          arg[0], arg[1], arg[2], arg[3]));
  if (std::hypot(ex, ey) <= 0.0)
    args.fail(fmt::format("the segment ({},{})-({},{}) has zero length", arg[0], arg[1], arg[2], arg[3]));
}

double Segment::overlap(const double *xi, const double *d, double radius, double *n) const
{
  const double a[2] = {a0[0] + d[0], a0[1] + d[1]};
  const double ex = b0[0] - a0[0], ey = b0[1] - a0[1];
  // closest point of the segment
  double s = ((xi[0] - a[0]) * ex + (xi[1] - a[1]) * ey) / (ex * ex + ey * ey);
  s = (s < 0.0) ? 0.0 : ((s > 1.0) ? 1.0 : s);
  const double dx = xi[0] - (a[0] + s * ex);
  const double dy = xi[1] - (a[1] + s * ey);
  const double d2 = dx * dx + dy * dy;
  if (d2 >= radius * radius) return 0.0;    // no contact (most nodes): no square root
  const double dist = sqrt(d2);
  n[2] = 0.0;    // the normal from the segment to the node
  if (dist > 0.0) {
    n[0] = dx / dist;
    n[1] = dy / dist;
  } else {    // on the segment: its left normal
    const double len = sqrt(ex * ex + ey * ey);
    n[0] = -ey / len;
    n[1] = ex / len;
  }
  return radius - dist;
}

std::unique_ptr<Shape> create(const ArgParser &args, char **arg)
{
  return std::make_unique<Segment>(args, arg);
}

}    // namespace

extern const ShapeType SHAPE_SEGMENT = {"segment", "x1 y1 x2 y2", 2, create};

}    // namespace IceLattice
