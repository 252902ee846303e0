/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "ice_bond_base.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_ice_bond_state.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "output.h"
#include "thermo.h"
#include "update.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

using namespace LAMMPS_NS;

IceBondBase::IceBondBase(LAMMPS *lmp) :
    Bond(lmp), state(nullptr), tally_energy(0), style_name("ice"), nvalues_needed(NVALUES),
    needs_ghost_velocity(false),
    laststep(-1), lastdt(0.0), handover_factor(FixIceBondState::HANDOVER_DEFAULT)
{
}

/* bond_style ice/... [handover F] [keywords of the style] */

void IceBondBase::settings(int narg, char **arg)
{
  // a bond_style command without a keyword restores its default
  handover_factor = FixIceBondState::HANDOVER_DEFAULT;
  reset_keywords();
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal bond_style {} command: keyword {} needs a value (allowed: {})",
                 style_name, arg[iarg], allowed_keywords());
    if (strcmp(arg[iarg], "handover") == 0) {
      const double f = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(f >= 1.0) || std::isinf(f))
        error->all(FLERR,
                   "Bond_style {}: handover must be a finite multiple of the rest length r0, >= 1, got {}",
                   style_name, arg[iarg + 1]);
      handover_factor = f;
    } else if (!parse_keyword(arg[iarg], arg[iarg + 1])) {
      error->all(FLERR, "Illegal bond_style {} command: unknown keyword '{}' (allowed: {})", style_name,
                 arg[iarg], allowed_keywords());
    }
  }
}

void IceBondBase::write_restart_settings(FILE *fp)
{
  fwrite(&handover_factor, sizeof(double), 1, fp);
}

void IceBondBase::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &handover_factor, sizeof(double), 1, fp, nullptr, error);
  MPI_Bcast(&handover_factor, 1, MPI_DOUBLE, 0, world);
}

FixIceBondState *IceBondBase::find_state(Modify *modify)
{
  const int ifix = modify->find_fix(STATE_FIX_ID);
  return (ifix >= 0) ? dynamic_cast<FixIceBondState *>(modify->fix[ifix]) : nullptr;
}

double IceBondBase::step_dt(bool &newstep)
{
  // the setup of a run repeats the last step computed, whatever its step number
  // (reset_timestep may have changed it); the very first setup advances by 0
  newstep = !update->setupflag && update->ntimestep != laststep;
  if (newstep) lastdt = update->dt;
  laststep = update->ntimestep;
  return lastdt;
}

void IceBondBase::write_step(FILE *fp)
{
  fwrite(&laststep, sizeof(bigint), 1, fp);
  fwrite(&lastdt, sizeof(double), 1, fp);
}

void IceBondBase::read_step(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &laststep, sizeof(bigint), 1, fp, nullptr, error);
    utils::sfread(FLERR, &lastdt, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&laststep, 1, MPI_LMP_BIGINT, 0, world);
  MPI_Bcast(&lastdt, 1, MPI_DOUBLE, 0, world);
}

IceBondBase::~IceBondBase() = default;

void IceBondBase::init_style()
{
  if (atom->molecular != 1)
    error->all(FLERR, "Bond style {} requires an atom style with bonds (e.g. atom_style bond)",
               style_name);
  // the per-bond state is indexed by the whole bond list; bond_style hybrid hands each
  // sub-style a list of its own
  if (utils::strmatch(force->bond_style, "^hybrid"))
    error->all(FLERR,
               "Bond style {} cannot be a sub-style of bond_style hybrid: use it for all bond "
               "types (types differ by their coefficients)",
               style_name);
  if (needs_ghost_velocity && !comm->ghost_velocity)
    error->all(FLERR,
               "Bond style {} with a dashpot (b > 0) needs the velocities of ghost atoms: "
               "add 'comm_modify vel yes' to the input",
               style_name);

  // Without contacts, a broken bond stays in the bond lists (it carries compression
  // if its atoms meet again), also when its atoms drift apart beyond the ghost-atom
  // cutoff: such a bond carries no force, so LAMMPS may drop it from the bond list
  // of a step instead of stopping with "Bond atoms missing". With pair ice/contact,
  // such bonds are removed at the hand-over before they get that far, so a missing
  // bond atom stays an error.
  Pair *contact = force->pair ? force->pair_match("ice/contact", 0) : nullptr;
  if (!contact && output->thermo && output->thermo->lostbond == Thermo::ERROR) {
    output->thermo->lostbond = Thermo::IGNORE;
    if (comm->me == 0)
      utils::logmesg(lmp, "Bond style {}: thermo_modify lost/bond set to ignore: broken bonds "
                          "whose atoms drift beyond the ghost cutoff carry no force\n",
                     style_name);
  }

  report_time_step();

  // the per-bond state holds only what this style needs (a brittle lattice pays
  // no memory for viscous values)
  if (modify->find_fix(STATE_FIX_ID) < 0)
    modify->add_fix(fmt::format("{} all ice/bond/state {}", STATE_FIX_ID, nvalues_needed));
  state = find_state(modify);
  if (!state)
    error->all(FLERR, "Bond style {}: fix ID {} is reserved for the IceLattice per-bond state",
               style_name, STATE_FIX_ID);
  if (state->nvalues < nvalues_needed)
    error->all(FLERR,
               "Bond style {} needs {} values per bond, but the per-bond state (fix {}) was "
               "created with {} by an earlier bond style of this input: switching from "
               "ice/brittle to ice/viscoelastic between runs is not supported (write a "
               "restart file and read it in a new input)",
               style_name, nvalues_needed, STATE_FIX_ID, state->nvalues);

  // with contacts between fragments, broken bonds whose atoms separate are handed over
  state->handover = contact ? 1 : 0;
  state->handover_factor = handover_factor;
  state->contact_cutsq = contact ? force->pair->cutsq : nullptr;
}

/* ----------------------------------------------------------------------
   critical time step of velocity-Verlet for the stiffest node: omega^2 <=
   2 max_i(sum_j k_ij)/m_i, dt_crit = 2/omega (a safe bound; the regular
   triangular lattice's exact limit is sqrt(2) higher). sum_j k_ij is bounded
   by (bonded neighbours of i) x (largest k). Printed at each run's setup; a
   warning when the time step exceeds it.
------------------------------------------------------------------------- */

void IceBondBase::report_time_step()
{
  double kmax = 0.0;
  for (int t = 1; t <= atom->nbondtypes; t++) kmax = MAX(kmax, stiffness(t));
  if (kmax <= 0.0 || !atom->nspecial) return;
  double local = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    if (m > 0.0) local = MAX(local, atom->nspecial[i][0] * kmax / m);
  }
  double worst = 0.0;
  MPI_Allreduce(&local, &worst, 1, MPI_DOUBLE, MPI_MAX, world);
  if (worst <= 0.0) return;
  // acceleration = force / mass x ftm2v (1 in units si)
  const double dtcrit = 2.0 / sqrt(2.0 * worst * force->ftm2v);
  const double ratio = update->dt / dtcrit;
  if (comm->me == 0) {
    utils::logmesg(lmp, "Bond style {}: critical time step (safe bound 2/sqrt(2 max(sum k)/m)) = {:.4g}; "
                        "timestep {:.4g} = {:.3f} of it (time units of the run)\n", style_name, dtcrit, update->dt, ratio);
    if (ratio > 1.0)
      error->warning(FLERR, "Bond style {}: timestep {:.4g} exceeds the critical time step bound {:.4g} "
                            "of the stiffest node: the run may blow up (reduce the timestep, or raise the masses)",
                     style_name, update->dt, dtcrit);
  }
}

double *IceBondBase::bond_state(int i, int j) const
{
  if (!state) return nullptr;
  double *s = state->find(i, atom->tag[j]);
  if (!s) s = state->find(j, atom->tag[i]);
  return s;
}

void IceBondBase::check_type_range(const char *typestr, int &ilo, int &ihi)
{
  const std::string t(typestr);
  if (!t.empty() && t.find_first_not_of("0123456789") == std::string::npos) {
    const long type = strtol(typestr, nullptr, 10);
    if (type < 1 || type > atom->nbondtypes)
      error->all(FLERR, "Bond_coeff {}: bond type {} does not exist (the box has bond types 1-{})",
                 style_name, typestr, atom->nbondtypes);
  }
  utils::bounds(FLERR, typestr, 1, atom->nbondtypes, ilo, ihi, error);
}

static bool parse_double(const char *arg, double &value)
{
  if (!arg || !*arg) return false;
  char *end = nullptr;
  value = strtod(arg, &end);
  return end && *end == '\0' && !std::isnan(value);
}

double IceBondBase::parse_nonneg(const char *what, const char *arg)
{
  double value;
  if (!parse_double(arg, value) || std::isinf(value))
    error->all(FLERR, "Bond_coeff {}: {} must be a number, got '{}'", style_name, what, arg);
  if (value < 0.0)
    error->all(FLERR, "Bond_coeff {}: {} must be >= 0, got {}", style_name, what, arg);
  return value;
}

double IceBondBase::parse_positive(const char *what, const char *arg)
{
  double value;
  if (!parse_double(arg, value) || std::isinf(value))
    error->all(FLERR, "Bond_coeff {}: {} must be a number, got '{}'", style_name, what, arg);
  if (value <= 0.0)
    error->all(FLERR, "Bond_coeff {}: {} must be > 0, got {}", style_name, what, arg);
  return value;
}

double IceBondBase::parse_strength(const char *arg)
{
  const std::string s(arg);
  if (s == "inf" || s == "INF" || s == "Inf" || s == "infinity")
    return std::numeric_limits<double>::infinity();
  double value;
  if (!parse_double(arg, value))
    error->all(FLERR, "Bond_coeff {}: Ft must be a number (N) or 'inf', got '{}'", style_name, arg);
  if (value < 0.0)
    error->all(FLERR, "Bond_coeff {}: Ft must be >= 0 or 'inf', got {}", style_name, arg);
  return value;
}

void IceBondBase::bad_count(int narg, int nwant, const char *form)
{
  if (narg != nwant)
    error->all(FLERR, "Illegal bond_coeff command for bond style {}: expected '{}', got {} argument(s)",
               style_name, form, narg);
}
