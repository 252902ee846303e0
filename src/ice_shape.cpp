/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   The list of the structure shapes of fix ice/indenter (ice_shape.h).
------------------------------------------------------------------------- */

#include "ice_shape.h"

#include <sstream>

namespace IceLattice {

// the shapes, in the order of the usage message; a new shape is one line here
static const ShapeType *const SHAPES[] = {
    &SHAPE_SEGMENT,
    &SHAPE_PLANE,
    &SHAPE_CONE,
};

int ShapeType::nargs() const
{
  std::istringstream words(args);
  std::string word;
  int n = 0;
  while (words >> word) n++;
  return n;
}

const ShapeType *find_shape(const std::string &name)
{
  for (const ShapeType *s : SHAPES)
    if (name == s->name) return s;
  return nullptr;
}

std::string shape_usage()
{
  std::string usage;
  for (const ShapeType *s : SHAPES) usage += std::string(usage.empty() ? "" : " | ") + s->name + " " + s->args;
  return usage;
}

}    // namespace IceLattice
