/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_ICE_SHAPE_H
#define LMP_ICE_SHAPE_H

#include <memory>
#include <string>

namespace IceLattice {

class ArgParser;

// The shape of a rigid structure of fix ice/indenter (as fix wall/gran/region asks a
// Region for surface()). Made from its numbers on the fix command, it gives for a node
// (a disk or sphere of radius R, centre x) the overlap delta = R - d with the structure
// moved by `moved` (d: the distance from the node's centre to the structure, negative
// once the centre is inside it) and the unit normal n from the structure to the node.
// The fix applies the contact law (ice_contact.h) with them, the same for every shape.
class Shape {
 public:
  virtual ~Shape() = default;
  // delta > 0: the node touches the structure, and n is set; <= 0: no contact
  virtual double overlap(const double *x, const double *moved, double radius, double *n) const = 0;
};

// One kind of shape: its keyword on the fix command, its numbers, and how it is made.
// Each shape is a class in its own ice_shape_<name>.cpp that defines its ShapeType;
// the list of them is in ice_shape.cpp (one line per shape).
struct ShapeType {
  const char *name;    // the keyword: "segment"
  const char *args;    // its numbers, for the usage and their count: "x1 y1 x2 y2"
  // 2: a shape in the xy plane (in a 3-D run a vertical wall, unbounded in z);
  // 3: a 3-D shape, it needs dimension 3
  int dimension;
  // the shape from its numbers arg[0 .. nargs()-1]; a bad number stops with an error
  // naming it (through args)
  std::unique_ptr<Shape> (*create)(const ArgParser &args, char **arg);

  int nargs() const;
};

extern const ShapeType SHAPE_SEGMENT, SHAPE_PLANE, SHAPE_CONE;

// the shape of this keyword; nullptr if there is none
const ShapeType *find_shape(const std::string &name);
// every shape with its numbers: "segment x1 y1 x2 y2 | plane x y z nx ny nz | ..."
std::string shape_usage();

}    // namespace IceLattice

#endif
