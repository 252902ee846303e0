/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "ice_args.h"

#include "error.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>

using namespace LAMMPS_NS;

namespace IceLattice {

const char CITE_SAYED_TIMCO[] =
    "IceLattice: the lattice model of ice failure of Sayed and Timco (1998)\n\n"
    "@TechReport{SayedTimco1998,\n"
    " author = {M. Sayed and G. W. Timco},\n"
    " title = {A Lattice Model of Ice Failure},\n"
    " institution = {National Research Council Canada, Canadian Hydraulics Centre},\n"
    " type = {Technical Report},\n"
    " number = {HYD-TR-035 (PERD/CHC Report 9-77)},\n"
    " year = 1998\n"
    "}\n\n";

void ArgParser::fail(const std::string &message) const
{
  lmp->error->all(FLERR, command + ": " + message);
}

double ArgParser::number(const std::string &what, const char *arg, Range range) const
{
  return read(what, arg, range, false);
}

double ArgParser::number_or_inf(const std::string &what, const char *arg, Range range) const
{
  return read(what, arg, range, true);
}

double ArgParser::read(const std::string &what, const char *arg, Range range, bool inf_allowed) const
{
  const std::string text = arg ? arg : "";
  if (inf_allowed && (text == "inf" || text == "INF" || text == "Inf" || text == "infinity"))
    return std::numeric_limits<double>::infinity();
  const char *alternative = inf_allowed ? " or 'inf'" : "";
  if (!utils::is_double(text)) fail(fmt::format("{} must be a number{}, got '{}'", what, alternative, text));
  // strtod, not utils::numeric: newer LAMMPS versions stop on an out-of-range number
  // with a message that does not name the argument
  const double value = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(value))
    fail(fmt::format("{} must be a number within the range of double precision{}, got '{}'", what,
                     alternative, text));
  if (range == NONNEG && value < 0.0) fail(fmt::format("{} must be >= 0, got {}", what, text));
  if (range == POSITIVE && value <= 0.0) fail(fmt::format("{} must be > 0, got {}", what, text));
  return value;
}

std::string unit(LAMMPS *lmp, const std::string &quantity)
{
  static const std::map<std::string, std::string> si = {
      {"stiffness", "N/m"}, {"damping", "N s/m"}, {"distance", "m"}, {"time", "s"}};
  if (lmp->update->unit_style && std::string(lmp->update->unit_style) == "si") {
    const auto it = si.find(quantity);
    if (it != si.end()) return it->second;
  }
  return quantity + " units";
}

}    // namespace IceLattice
