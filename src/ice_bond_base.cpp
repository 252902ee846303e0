/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "ice_bond_base.h"

#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "thermo.h"
#include "update.h"

#include <cmath>

#include <cstring>
#include <string>

using namespace LAMMPS_NS;

// a broken or intact element whose spring is stretched or compressed by more than
// BLOWUP r0 + BLOWUP_ABS: no ice element survives that, the run has gone unstable
static constexpr double BLOWUP = 10.0, BLOWUP_ABS = 1e-6;
// ... or part faster than BLOWUP_SPEED r0 sqrt(k/m) (1000 x the element's speed scale)
static constexpr double BLOWUP_SPEED = 1000.0;

IceBondBase::IceBondBase(LAMMPS *lmp, const char *style, const std::vector<std::string> &own) :
    Bond(lmp), style_name(style), own_values(own), nvalues_needed(FixIceBondState::OWN + (int) own.size()),
    store(nullptr),
    handover(nullptr), check_stretch(false), needs_ghost_velocity(false), laststep(-1),
    lastdt(0.0), handover_factor(FixIceHandover::FACTOR_DEFAULT)
{
  writedata = 1;
  if (lmp->citeme) lmp->citeme->add(IceLattice::CITE_SAYED_TIMCO);
  // the per-bond store exists from the bond style on, once there is a box (a fix needs
  // one), so that f_ICE_BOND_STATE works before the first run
  if (domain->box_exist) make_store();
}

// the store of this input, made if there is none; a later bond style of the same
// input keeps it, and its damage. The style owns it: it declares its values and factors
void IceBondBase::make_store()
{
  const int ifix = modify->find_fix(FixIceBondState::ID);
  if (ifix >= 0 && strcmp(modify->fix[ifix]->style, "ice/bond/state") != 0)
    error->all(FLERR, "Bond style {}: fix ID {} is reserved for the IceLattice per-bond store",
               style_name, FixIceBondState::ID);
  if (ifix >= 0) {
    store = static_cast<FixIceBondState *>(modify->fix[ifix]);
  } else {
    store = static_cast<FixIceBondState *>(
        modify->add_fix(fmt::format("{} all ice/bond/state {}", FixIceBondState::ID, nvalues_needed)));
    store->set_made_by(style_name);
  }
  FixIceBondState::Owner o;
  o.bond = this;
  o.style = style_name;
  o.values = own_values;
  o.factor[FixIceBondState::FACTOR_FT] = applies_factor[FixIceBondState::FACTOR_FT];
  o.factor[FixIceBondState::FACTOR_K] = applies_factor[FixIceBondState::FACTOR_K];
  o.failed_in_shear = [this](const double *v) { return failed_in_shear(v); };
  store->set_owner(o);
}

IceBondBase::~IceBondBase()
{
  if (store && modify->find_fix(FixIceBondState::ID) >= 0) store->release_owner(this);
  if (allocated) memory->destroy(setflag);
  for (double *a : coeff_arrays) memory->destroy(a);
}

/* bond_style ice/... [handover F] [keywords of the style] */

void IceBondBase::settings(int narg, char **arg)
{
  // a bond_style command without a keyword restores its default
  handover_factor = FixIceHandover::FACTOR_DEFAULT;
  broken_types = IceLattice::BrokenTypes();
  reset_keywords();
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Illegal bond_style {} command: keyword {} needs a value (allowed: {})",
                 style_name, arg[iarg], allowed());
    if (strcmp(arg[iarg], "broken") == 0) {
      iarg += broken_types.parse(lmp, style_name, narg - iarg, arg + iarg) - 2;
    } else if (strcmp(arg[iarg], "handover") == 0) {
      const double f = IceLattice::ArgParser(lmp, fmt::format("Bond_style {}", style_name))
                           .number("handover (a multiple of the rest length r0)", arg[iarg + 1]);
      if (f < 1.0)
        error->all(FLERR, "Bond_style {}: handover must be a finite multiple of the rest length r0, >= 1, got {}",
                   style_name, arg[iarg + 1]);
      handover_factor = f;
    } else if (!parse_keyword(arg[iarg], arg[iarg + 1])) {
      error->all(FLERR, "Illegal bond_style {} command: unknown keyword '{}' (allowed: {})", style_name,
                 arg[iarg], allowed());
    }
  }
}

void IceBondBase::write_restart_settings(FILE *fp)
{
  fwrite(&handover_factor, sizeof(double), 1, fp);
  fwrite(&broken_types.first, sizeof(int), 1, fp);
}

void IceBondBase::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &handover_factor, sizeof(double), 1, fp, nullptr, error);
  if (comm->me == 0) utils::sfread(FLERR, &broken_types.first, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&handover_factor, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&broken_types.first, 1, MPI_INT, 0, world);
  // read_restart makes the bond style before it reads the atoms: the store made by the
  // constructor is made again at init, when the atoms' stored values are there
  if (store) store->mark_made_before_restart_atoms();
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

void IceBondBase::init_style()
{
  check_atom_style();
  broken_types.check_types(lmp, style_name);
  check_not_hybrid();
  check_ghost_velocity();
  Pair *contact = find_contacts();
  ignore_lost_broken_bonds(contact);
  report_time_step();
  refuse_minimize_with_breaking();
  take_store();
  connect_handover(contact);
}

void IceBondBase::check_atom_style()
{
  if (atom->molecular != 1)
    error->all(FLERR, "Bond style {} requires an atom style with bonds (e.g. atom_style bond)",
               style_name);
}

// the store is indexed by the whole bond list; bond_style hybrid hands each sub-style
// a list of its own
void IceBondBase::check_not_hybrid()
{
  if (utils::strmatch(force->bond_style, "^hybrid"))
    error->all(FLERR,
               "Bond style {} cannot be a sub-style of bond_style hybrid: use it for all bond "
               "types (types differ by their coefficients)",
               style_name);
}

void IceBondBase::check_ghost_velocity()
{
  if (needs_ghost_velocity && !comm->ghost_velocity)
    error->all(FLERR,
               "Bond style {} with a dashpot (b > 0) needs the velocities of ghost atoms: "
               "add 'comm_modify vel yes' to the input",
               style_name);
}

Pair *IceBondBase::find_contacts()
{
  return force->pair ? force->pair_match("ice/contact", 0) : nullptr;
}

// Without contacts, a broken bond stays in the bond lists (it carries compression if
// its atoms meet again), also when its atoms drift apart beyond the ghost-atom
// cutoff: such a bond carries no force, so LAMMPS may drop it from the bond list of a
// step instead of stopping with "Bond atoms missing". With pair ice/contact, such
// bonds are handed over before they get that far, so a missing bond atom stays an error.
void IceBondBase::ignore_lost_broken_bonds(Pair *contact)
{
  if (!contact && output->thermo && output->thermo->lostbond == Thermo::ERROR) {
    output->thermo->lostbond = Thermo::IGNORE;
    if (comm->me == 0)
      utils::logmesg(lmp, "Bond style {}: thermo_modify lost/bond set to ignore: broken bonds "
                          "whose atoms drift beyond the ghost cutoff carry no force\n",
                     style_name);
  }
}

// minimization: its line searches take trial steps, and a bond broken in one stays
// broken; refuse it where bonds can break
void IceBondBase::refuse_minimize_with_breaking()
{
  if (update->whichflag != 2) return;
  int dim = 0;
  auto *ft = static_cast<double *>(extract("Ft", dim));
  for (int t = 1; ft && t <= atom->nbondtypes; t++)
    if (std::isfinite(ft[t]))
      error->all(FLERR,
                 "Bond style {}: minimize with breakable bonds (bond type {} has Ft = {}) is not "
                 "supported: the line search's trial steps would break bonds for good. Minimize "
                 "with Ft inf, or relax with damped dynamics (run with fix viscous)",
                 style_name, t, ft[t]);
}

// the store: made again after read_restart (it then reads the atoms' values); if
// another command deleted it (unfix), the damage and rest lengths it held are gone
void IceBondBase::take_store()
{
  const int ifix = modify->find_fix(FixIceBondState::ID);
  if (store && ifix < 0 && initialized)
    error->all(FLERR,
               "Bond style {}: its per-bond state (fix {}) was deleted, and with it the bonds' "
               "rest lengths and damage: do not unfix {} (write a restart file to keep the state)",
               style_name, FixIceBondState::ID, FixIceBondState::ID);
  store = (ifix >= 0) ? static_cast<FixIceBondState *>(modify->fix[ifix]) : nullptr;
  const bool restarted = store && store->awaits_restart_atoms();
  if (restarted) {
    const std::string made_by = store->made_by();
    modify->add_fix(fmt::format("{} all ice/bond/state {}", FixIceBondState::ID,
                                MAX(store->values_per_bond(), nvalues_needed)));
    store = static_cast<FixIceBondState *>(modify->fix[modify->find_fix(FixIceBondState::ID)]);
    store->set_made_by(made_by.c_str());
  }
  make_store();
  // a store made by an earlier bond style of this input keeps that style's values:
  // (checked at the first init of this style only: a restart of the other style read
  // in a new input may continue with this one)
  const int have = store->values_per_bond();
  if ((!restarted && !initialized && have > nvalues_needed) || have < nvalues_needed)
    error->all(FLERR,
               "Bond style {} needs {} values per bond, but the per-bond state (fix {}) was "
               "created with {} by an earlier bond style of this input: switching from {} to {} "
               "between runs is not supported (it would drop the history of creep or damage; "
               "write a restart file and read it in a new input)",
               style_name, nvalues_needed, FixIceBondState::ID, have, store->made_by(), style_name);
  initialized = true;
}

// with contacts between fragments, broken bonds whose atoms separate are handed over
void IceBondBase::connect_handover(Pair *contact)
{
  const int ihandover = modify->find_fix(FixIceHandover::ID);
  if (contact) {
    if (ihandover < 0) modify->add_fix(fmt::format("{} all ice/handover", FixIceHandover::ID));
    Fix *fix = modify->fix[modify->find_fix(FixIceHandover::ID)];
    if (strcmp(fix->style, "ice/handover") != 0)
      error->all(FLERR, "Bond style {}: fix ID {} is reserved for the hand-over to contacts", style_name,
                 FixIceHandover::ID);
    handover = static_cast<FixIceHandover *>(fix);
    handover->configure(store, handover_factor, force->pair->cutsq);
  } else {
    if (ihandover >= 0) modify->delete_fix(FixIceHandover::ID);
    handover = nullptr;
  }
}

/* ----------------------------------------------------------------------
   at each neighbour-list build: an intact bond whose partner is beyond the
   ghost cutoff (LAMMPS would drop it from the bond list silently, with
   lost/bond ignore), and a spring stretched beyond any elastic ice element:
   the run has gone unstable; stop with the likely cause, not with NaN
------------------------------------------------------------------------- */

void IceBondBase::check_bonds()
{
  tagint *tag = atom->tag;
  int *num_bond = atom->num_bond;
  tagint **bond_atom = atom->bond_atom;
  int **bond_type = atom->bond_type;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < num_bond[i]; m++) {
      if (bond_type[i][m] <= 0 || atom->map(bond_atom[i][m]) >= 0) continue;
      const double *v = store->find(i, bond_atom[i][m]);
      const bool broken = v && v[FixIceBondState::STATUS] >= FixIceBondState::BROKEN;
      // the cause (an atom that left the box, or the ghost cutoff) is named in compute()
      if (!broken || handover) missing.note(tag[i], bond_atom[i][m], broken);
    }

  if (!check_stretch) return;
  const int nbondlist = neighbor->nbondlist;
  int **bondlist = neighbor->bondlist;
  double **x = atom->x;
  const double *r0 = store->r0_list();
  const unsigned char *status = store->status_list();
  // ice/viscoelastic: the spring's own stretch, its viscous elongation (creep) taken off
  const int nextra = store->extra_per_bond();
  const int nlocal = atom->nlocal;
  double **v = atom->v;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type;
  const double *extra = (nextra > 0 && stretch_has_creep) ? store->values_list() : nullptr;
  for (int n = 0; n < nbondlist; n++) {
    if (status[n] != FixIceBondState::INTACT || bondlist[n][2] <= 0) continue;
    const int i1 = bondlist[n][0], i2 = bondlist[n][1];
    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double r = sqrt(delx * delx + dely * dely + delz * delz);
    const double stretch = fabs(r - r0[n] - (extra ? extra[nextra * n] : 0.0));
    // the atoms part at a speed no ice lattice reaches: BLOWUP_SPEED times the speed
    // scale r0 sqrt(k/m) of the element (local pairs: ghost velocities may be absent).
    // Creep, however large, stays below it; an unstable integration does not
    if (i2 < nlocal && r0[n] > 0.0) {
      const double m1 = rmass ? rmass[i1] : mass[type[i1]], m2 = rmass ? rmass[i2] : mass[type[i2]];
      const double scale = r0[n] * sqrt(stiffness(bondlist[n][2]) * force->ftm2v / MIN(m1, m2));
      const double dvx = v[i1][0] - v[i2][0], dvy = v[i1][1] - v[i2][1], dvz = v[i1][2] - v[i2][2];
      const double speed = sqrt(dvx * dvx + dvy * dvy + dvz * dvz);
      if (!(speed <= BLOWUP_SPEED * scale))
        error->one(FLERR,
                   "Bond style {}: the atoms of intact bond {}-{} part at {:.4g} (velocity units), "
                   "{:.3g} times the element's speed scale r0 sqrt(k/m) = {:.4g}, at step {}: the run "
                   "has gone unstable. The likely cause is a time step above the critical one (see the "
                   "bond style's 'critical time step' line at setup): reduce the timestep",
                   style_name, tag[i1], tag[i2], speed, speed / scale, scale, update->ntimestep);
    }
    if (!(stretch <= BLOWUP * r0[n] + BLOWUP_ABS))
      error->one(FLERR,
                 "Bond style {}: intact bond {}-{} is {} long, its spring stretched by {:.3g} "
                 "times its rest length, at step {}: the run has gone unstable. The likely cause is a "
                 "time step above the critical one (see the bond style's 'critical time step' line "
                 "at setup): reduce the timestep, or raise the node masses or lower the stiffness",
                 style_name, tag[i1], tag[i2], r, stretch / MAX(r0[n], 1e-300), update->ntimestep);
  }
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
  // max(bonded neighbours / m), kept apart from kmax so that a huge k does not overflow
  double local = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    if (m > 0.0) local = MAX(local, atom->nspecial[i][0] / m);
  }
  double worst = 0.0;
  MPI_Allreduce(&local, &worst, 1, MPI_DOUBLE, MPI_MAX, world);
  if (worst <= 0.0) return;
  // acceleration = force / mass x ftm2v (1 in units si)
  const double dtcrit = 2.0 / (sqrt(2.0 * worst * force->ftm2v) * sqrt(kmax));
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

double *IceBondBase::bond_values(int i, int j) const
{
  if (!store) return nullptr;
  double *s = store->find(i, atom->tag[j]);
  if (!s) s = store->find(j, atom->tag[i]);
  return s;
}

void IceBondBase::hand_over(const int *entries, int count)
{
  const int *const *bondlist = neighbor->bondlist;
  double **x = atom->x;
  for (int k = 0; k < count; k++) {
    const int n = entries[k];
    const int i1 = bondlist[n][0], i2 = bondlist[n][1];
    // the same length as the bond loop's
    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double r = sqrt(delx * delx + dely * dely + delz * delz);
    handover->consider(n, r * r, atom->type[i1], atom->type[i2]);
  }
}

// a bond turned off, or not seen yet (at rest): no force
double IceBondBase::single(int type, double rsq, int i, int j, double &fforce)
{
  fforce = 0.0;
  if (type <= 0) return 0.0;
  const double *s = bond_values(i, j);
  if (!s || s[FixIceBondState::STATUS] == FixIceBondState::UNSET) return 0.0;
  const double r = sqrt(rsq);
  const double *const xi = atom->x[i], *const xj = atom->x[j];
  const double *const vi = atom->v[i], *const vj = atom->v[j];
  double rdot = 0.0;
  if (r > 0.0)
    rdot = ((xi[0] - xj[0]) * (vi[0] - vj[0]) + (xi[1] - xj[1]) * (vi[1] - vj[1]) +
            (xi[2] - xj[2]) * (vi[2] - vj[2])) / r;
  double energy = 0.0;
  const double fs = single_force(type, r, rdot, s, energy);
  fforce = (r > 0.0) ? -fs / r : 0.0;
  return energy;
}

void IceBondBase::check_type_range(const char *typestr, int &ilo, int &ihi)
{
  const std::string t(typestr);
  if (utils::is_integer(t)) {
    const int type = utils::inumeric(FLERR, t.c_str(), false, lmp);
    if (type < 1 || type > atom->nbondtypes)
      error->all(FLERR, "Bond_coeff {}: bond type {} does not exist (the box has bond types 1-{})",
                 style_name, typestr, atom->nbondtypes);
  }
  utils::bounds(FLERR, typestr, 1, atom->nbondtypes, ilo, ihi, error);
}

void IceBondBase::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  atom_values = FixIceAtomValues::find(lmp);
  if (atom_values && atom_values->empty()) atom_values = nullptr;
  if (atom_values) atom_values->begin_loop();
  if (broken_types.on()) {    // broken type N: the broken types' coefficients (fix adapt), data-file bonds
    broken_types.copy_coeffs(lmp, coeff_arrays, setflag);
    if (neighbor->ago == 0) broken_types.mark_broken(lmp, store);
  }
  if (neighbor->nbondlist > 0) compute_bonds();
  broken_types.retype(lmp, store);    // the bonds that broke in this step get their broken type
  if (neighbor->ago == 0) missing.report(lmp, style_name);    // all ranks: a partner check_bonds missed
  if (atom_values) atom_values->end_loop();
}

void IceBondBase::ev_tally_vector(int i1, int i2, int nlocal, int newton_bond, double ebond,
                                  const double *f1, const double *del)
{
  // as ev_tally(): the whole bond on a rank that owns both atoms (or with newton_bond),
  // half of it on each rank that owns one (a bond-list entry has a local atom)
  const bool on1 = newton_bond || i1 < nlocal, on2 = newton_bond || i2 < nlocal;
  const double share = (on1 && on2) ? 1.0 : 0.5;
  if (eflag_either) {
    if (eflag_global) energy += share * ebond;
    if (eflag_atom) {
      if (on1) eatom[i1] += 0.5 * ebond;
      if (on2) eatom[i2] += 0.5 * ebond;
    }
  }
  if (vflag_either) {
    const double v[6] = {del[0] * f1[0], del[1] * f1[1], del[2] * f1[2],
                         del[0] * f1[1], del[0] * f1[2], del[1] * f1[2]};
    if (vflag_global)
      for (int k = 0; k < 6; k++) virial[k] += share * v[k];
    if (vflag_atom)
      for (int k = 0; k < 6; k++) {
        if (on1) vatom[i1][k] += 0.5 * v[k];
        if (on2) vatom[i2][k] += 0.5 * v[k];
      }
  }
}

bool IceBondBase::any_positive(const double *column) const
{
  for (int i = 1; i <= atom->nbondtypes; i++)
    if (setflag[i] && column[i] > 0.0) return true;
  return false;
}

/* ----------------------------------------------------------------------
   the per-type coefficients: declared by the style, kept here
------------------------------------------------------------------------- */

void IceBondBase::declare_coeffs(const std::vector<CoeffSpec> &specs)
{
  coeff_specs = specs;
  for (const CoeffSpec &c : coeff_specs) *c.values = nullptr;
}

// the coefficient arrays and setflag, once
void IceBondBase::allocate()
{
  if (allocated) return;
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  for (const CoeffSpec &c : coeff_specs) {
    double *a = nullptr;
    memory->create(a, np1, fmt::format("bond:{}", c.name).c_str());
    for (int i = 0; i < np1; i++) a[i] = 0.0;
    coeff_arrays.push_back(a);
    *c.values = a;
  }
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 0; i < np1; i++) setflag[i] = 0;
}

/* bond_coeff T c1 c2 ... */

void IceBondBase::coeff(int narg, char **arg)
{
  const int ncoeff = static_cast<int>(coeff_specs.size());
  if (narg != ncoeff + 1) {
    std::string form = "bond_coeff T";
    for (const CoeffSpec &c : coeff_specs) form += std::string(" ") + c.name;
    error->all(FLERR, "Illegal bond_coeff command for bond style {}: expected '{}', got {} argument(s)",
               style_name, form, narg);
  }
  allocate();
  make_store();    // the box exists now
  int ilo, ihi;
  check_type_range(arg[0], ilo, ihi);
  const IceLattice::ArgParser args(lmp, fmt::format("Bond_coeff {}", style_name));
  std::vector<double> one(ncoeff);
  for (int c = 0; c < ncoeff; c++) {
    const CoeffSpec &spec = coeff_specs[c];
    one[c] = spec.inf_allowed ? args.number_or_inf(spec.name, arg[c + 1], spec.range)
                              : args.number(spec.name, arg[c + 1], spec.range);
  }
  check_coeff(one.data(), arg);
  for (int i = ilo; i <= ihi; i++) {
    if (broken_types.is_broken(i)) {    // its intact type's values (as write_data writes them), or none
      const int t = broken_types.intact_of(i);
      for (int c = 0; c < ncoeff; c++)
        if (!setflag[t] || (*coeff_specs[c].values)[t] != one[c])
          error->all(FLERR, "Bond_coeff {}: bond type {} is the broken type of type {} (bond_style {} broken type {}): "
                     "it takes type {}'s coefficients; set those with bond_coeff {}",
                     style_name, i, t, style_name, broken_types.first, t, t);
      continue;
    }
    for (int c = 0; c < ncoeff; c++) (*coeff_specs[c].values)[i] = one[c];
    setflag[i] = 1;
  }
  broken_types.copy_coeffs(lmp, coeff_arrays, setflag);
}

void IceBondBase::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  write_style_settings(fp);
  for (const CoeffSpec &c : coeff_specs) fwrite(&(*c.values)[1], sizeof(double), atom->nbondtypes, fp);
}

void IceBondBase::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  read_style_settings(fp);
  allocate();
  for (const CoeffSpec &c : coeff_specs) {
    double *a = *c.values;
    if (comm->me == 0) utils::sfread(FLERR, &a[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    MPI_Bcast(&a[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  }
  for (int i = 1; i <= atom->nbondtypes; i++) setflag[i] = 1;
}

// one line per type, as bond_coeff takes it (infinity as inf)
void IceBondBase::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) {
    fprintf(fp, "%d", i);
    for (const CoeffSpec &c : coeff_specs) fprintf(fp, " %.15g", (*c.values)[i]);
    fprintf(fp, "\n");
  }
}

// the per-type coefficients by name (fix adapt)
void *IceBondBase::extract(const char *str, int &dim)
{
  dim = 1;
  for (const CoeffSpec &c : coeff_specs)
    if (strcmp(str, c.name) == 0) return (void *) *c.values;
  return nullptr;
}
