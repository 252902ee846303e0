/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_ICE_ARGS_H
#define LMP_ICE_ARGS_H

#include <string>

namespace LAMMPS_NS {
class LAMMPS;
}

namespace IceLattice {

// The arguments of one command, read with LAMMPS's utils::numeric; an error names
// the command, the argument and the allowed range:
//   ArgParser args(lmp, "Bond_coeff ice/brittle");
//   k = args.number("k", arg[1], ArgParser::NONNEG);
//     -> "Bond_coeff ice/brittle: k must be >= 0, got -1e9"
class ArgParser {
 public:
  enum Range { ANY, NONNEG, POSITIVE };
  ArgParser(LAMMPS_NS::LAMMPS *lmp, std::string command) : lmp(lmp), command(std::move(command)) {}
  // a finite number in the range
  double number(const std::string &what, const char *arg, Range range = ANY) const;
  // the same, or infinity for 'inf' (an unbreakable element, no limit)
  double number_or_inf(const std::string &what, const char *arg, Range range = NONNEG) const;
  [[noreturn]] void fail(const std::string &message) const;

 private:
  LAMMPS_NS::LAMMPS *lmp;
  std::string command;
  double read(const std::string &what, const char *arg, Range range, bool inf_allowed) const;
};

// the citation entry of the styles (LAMMPS's citeme, printed once per run)
extern const char CITE_SAYED_TIMCO[];

// the unit of a quantity in the run's units ("N" for force in units si), for messages
std::string unit(LAMMPS_NS::LAMMPS *lmp, const std::string &quantity);

}    // namespace IceLattice

#endif
