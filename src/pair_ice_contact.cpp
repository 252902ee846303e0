/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Contacts between nodes that are not bonded (fragments, rubble), after
   Sayed & Timco (1998), with the contact law of ice_contact.h (spring,
   dashpot, Coulomb friction through a tangential spring) on the overlap of
   the two nodes' disks (2-D) or spheres (3-D), delta = d - r, d the sum of
   their radii. The tangential springs live in the neighbour history
   (fix ICE_CONTACT_HISTORY). Energy (eng_vdwl): the normal and tangential
   spring energies; pvector: the energy dissipated by the normal dashpot [0]
   and by friction slip [1], cumulative on this rank.
------------------------------------------------------------------------- */

#include "pair_ice_contact.h"

#include "ice_compat.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_ice_contact_history.h"
#include "ice_args.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;


using IceLattice::NHISTORY;

PairIceContact::PairIceContact(LAMMPS *lmp) :
    Pair(lmp), contact(nullptr), dt(0.0), fix_history(nullptr)
{
  if (lmp->citeme) lmp->citeme->add(IceLattice::CITE_SAYED_TIMCO);
  single_enable = 1;
  restartinfo = 1;
  nondefault_history_transfer = 0;    // xi of (j,i) = -xi of (i,j): the default

  single_extra = 4;
  svector = new double[single_extra];

  nextra = 2;
  pvector = new double[nextra];
  dissipated[0] = dissipated[1] = 0.0;
  pvector[0] = pvector[1] = 0.0;

  // a placeholder for the contact history created at the first init_style,
  // so that its place among the fixes is where the pair style was defined
  // (as LAMMPS's granular pair styles do). A fixed ID, so that read_restart
  // finds the tangential springs again whichever pair styles were defined
  // before; numbered only beside another ice/contact (pair_style hybrid).
  history_id = "ICE_CONTACT_HISTORY";
  if (modify->find_fix(history_id) >= 0 || modify->find_fix(history_id + "_DUMMY") >= 0)
    history_id += std::to_string(instance_me);
  modify->add_fix(history_id + "_DUMMY all DUMMY");
}

PairIceContact::~PairIceContact()
{
  if (copymode) return;
  delete[] svector;
  delete[] pvector;
  pvector = nullptr;
  if (modify->find_fix(history_id) >= 0) modify->delete_fix(history_id);
  if (modify->find_fix(history_id + "_DUMMY") >= 0) modify->delete_fix(history_id + "_DUMMY");
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(contact);
  }
}

/* ---------------------------------------------------------------------- */

void PairIceContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  // a new step: the tangential springs move on and energy is dissipated; the
  // force computation at the setup of a run repeats the current step
  // (an energy minimization has no time and no velocities: nothing advances or damps)
  const bool minimizing = update->whichflag == 2;
  const bool advance = !update->setupflag && !minimizing;

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  int **firsttouch = fix_history->firstflag;
  double **firsthistory = fix_history->firstvalue;

  double dis_damp = 0.0, dis_slip = 0.0;

  const IceLattice::ContactStep step = minimizing ? IceLattice::ContactStep::STATIC
      : advance                                    ? IceLattice::ContactStep::ADVANCE
                                                   : IceLattice::ContactStep::REPEAT;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xtmp = x[i][0], ytmp = x[i][1], ztmp = x[i][2];
    const Contact *ci = contact[type[i]];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];

    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor_lj = special_lj[sbmask(j)];
      j &= NEIGHMASK;
      const Contact &c = ci[type[j]];

      const double delx = xtmp - x[j][0];
      const double dely = ytmp - x[j][1];
      const double delz = ztmp - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      // velocity of i relative to j
      const double vr[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};

      // a pair across two ranks with newton off is computed on both: half each
      const double share = (newton_pair || j < nlocal) ? 1.0 : 0.5;

      // apart (or a bonded pair): no force; a contact that has just opened
      // forgets its history, after the last step's share of the dissipation
      if (rsq >= c.dsq || factor_lj == 0.0) {
        if (touch[jj]) {
          double damp_part, slip_part;
          IceLattice::contact_release(c.law, &allhistory[NHISTORY * jj], vr, dt, step, damp_part, slip_part);
          dis_damp += share * damp_part;
          dis_slip += share * slip_part;
          touch[jj] = 0;
        }
        continue;
      }

      // unit normal from j to i, overlap
      const double r = sqrt(rsq);
      if (r == 0.0) continue;    // coincident nodes: no direction, no force
      const double rinv = 1.0 / r;
      const double n[3] = {delx * rinv, dely * rinv, delz * rinv};
      const bool history = c.law.keeps_history();
      double *h = history ? &allhistory[NHISTORY * jj] : nullptr;
      const IceLattice::ContactForce cf =
          IceLattice::contact_force(c.law, c.d - r, n, vr, h, touch[jj] != 0, dt, step);
      if (history) touch[jj] = 1;
      dis_damp += share * cf.dissipated_damp;
      dis_slip += share * cf.dissipated_slip;

      f[i][0] += cf.f[0];
      f[i][1] += cf.f[1];
      f[i][2] += cf.f[2];
      if (newton_pair || j < nlocal) {
        f[j][0] -= cf.f[0];
        f[j][1] -= cf.f[1];
        f[j][2] -= cf.f[2];
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, eflag ? cf.spring_energy : 0.0, 0.0, cf.f[0], cf.f[1],
                     cf.f[2], delx, dely, delz);
    }
  }

  dissipated[0] += dis_damp;
  dissipated[1] += dis_slip;
  pvector[0] = dissipated[0];
  pvector[1] = dissipated[1];

  if (vflag_fdotr) virial_fdotr_compute();
}

/* ---------------------------------------------------------------------- */

void PairIceContact::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(contact, n + 1, n + 1, "pair:contact");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) contact[i][j] = Contact();
}

/* the syntax of pair_coeff: the contact law's grammar (ice_contact.h) and the
   contact distance */

static const std::string PAIR_COEFF_USAGE =
    std::string("pair_coeff I J ") + IceLattice::ContactLawParser::GRAMMAR + " d D";

/* pair_style ice/contact (no arguments) */

void PairIceContact::settings(int narg, char **arg)
{
  if (narg != 0)
    error->all(FLERR,
               "Illegal pair_style ice/contact command: it takes no arguments, got {} ('{}'); "
               "the coefficients are set by '{}'",
               narg, arg[0], PAIR_COEFF_USAGE);
}

/* pair_coeff I J kn K [damp C] [mu MU] [kt KT] [limit_damping] d D */

void PairIceContact::coeff(int narg, char **arg)
{
  if (narg < 2)
    error->all(FLERR, "Incorrect args for pair coefficients: pair style ice/contact expects '{}'", PAIR_COEFF_USAGE);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const IceLattice::ArgParser args(lmp, "Pair_coeff ice/contact");
  IceLattice::ContactLawParser law(lmp, args, PAIR_COEFF_USAGE);
  Contact c;
  bool d_given = false;
  for (int iarg = 2; iarg < narg;) {
    if (const int next = law.parse(narg, arg, iarg)) {
      iarg = next;
      continue;
    }
    if (strcmp(arg[iarg], "d") == 0) {
      IceLattice::ContactLawParser::need_values(args, narg, arg, iarg, 1);
      c.d = args.number(fmt::format("d (contact distance, {})", IceLattice::unit(lmp, "distance")), arg[iarg + 1],
                        args.POSITIVE);
      d_given = true;
      iarg += 2;
    } else if (utils::is_double(arg[iarg])) {
      args.fail(fmt::format("expected a keyword, got the number '{}': the coefficients are keywords, "
                            "'{}' (the positional form 'kn C mu kt d' of earlier versions is written "
                            "'kn <kn> damp <C> mu <mu> kt <kt> d <d>')",
                            arg[iarg], PAIR_COEFF_USAGE));
    } else {
      args.fail(fmt::format("unknown keyword '{}' (expected '{}')", arg[iarg], PAIR_COEFF_USAGE));
    }
  }
  c.law = law.coefficients();
  if (!d_given)
    args.fail(fmt::format("the contact distance 'd D' (the sum of the two radii, {}) is required, it has no "
                          "default: expected '{}'",
                          IceLattice::unit(lmp, "distance"), PAIR_COEFF_USAGE));
  c.dsq = c.d * c.d;

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      contact[i][j] = contact[j][i] = c;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, "Incorrect args for pair coefficients: pair_coeff {} {} of ice/contact sets no type pair",
               arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the contact springs against the time step, for the lightest pair of each
   pair of types: velocity Verlet on a spring kn between two masses is stable
   for dt < 2 sqrt(m_eff / kn), the dashpot for C dt / m_eff < 2; a warning
   names the pair of types
------------------------------------------------------------------------- */

void PairIceContact::check_time_step()
{
  const int n = atom->ntypes;
  std::vector<double> mtype(n + 1, HUGE_VAL);
  if (atom->rmass) {
    double mlocal = HUGE_VAL, mmin = HUGE_VAL;
    for (int i = 0; i < atom->nlocal; i++) mlocal = MIN(mlocal, atom->rmass[i]);
    MPI_Allreduce(&mlocal, &mmin, 1, MPI_DOUBLE, MPI_MIN, world);
    for (int t = 1; t <= n; t++) mtype[t] = mmin;
  } else {
    for (int t = 1; t <= n; t++) mtype[t] = atom->mass[t];
  }
  const double dtn = update->dt;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (!setflag[i][j] || !(mtype[i] < HUGE_VAL) || !(mtype[j] < HUGE_VAL)) continue;
      const Contact &c = contact[i][j];
      const double meff = mtype[i] * mtype[j] / (mtype[i] + mtype[j]) / force->ftm2v;
      if (!(meff > 0.0)) continue;
      const double dtcrit = (c.law.kn > 0.0) ? 2.0 * sqrt(meff) / sqrt(c.law.kn) : HUGE_VAL;
      const double damp = c.law.damp * dtn / meff;
      if ((dtn > dtcrit || damp >= 2.0) && comm->me == 0)
        error->warning(FLERR,
                       "Pair style ice/contact: types {} {}: timestep {:.4g} against the contact's critical "
                       "time step 2 sqrt(m_eff/kn) = {:.4g} and damping C dt / m_eff = {:.3g} (must be < 2): "
                       "the contact is unstable; reduce the timestep, kn or C",
                       i, j, dtn, dtcrit, damp);
    }
}

void PairIceContact::init_style()
{
  // a bonded pair must never get a bond force and a contact force at once
  if (atom->molecular != Atom::ATOMIC &&
      (force->special_lj[1] != 0.0 || force->special_lj[2] != 1.0 || force->special_lj[3] != 1.0))
    error->all(FLERR,
               "Pair style ice/contact requires 'special_bonds lj 0.0 1.0 1.0' (got lj {} {} {}): "
               "bonded (1-2) pairs must be excluded from the contacts, 1-3 and 1-4 pairs are "
               "ordinary contacts",
               force->special_lj[1], force->special_lj[2], force->special_lj[3]);
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair style ice/contact needs the velocities of ghost atoms: add 'comm_modify vel yes'");
  if (atom->tag_enable == 0) error->all(FLERR, "Pair style ice/contact requires atom IDs");
  if (offset_flag)
    error->all(FLERR, "Pair style ice/contact: pair_modify shift does not apply (a contact has no "
                      "energy beyond its contact distance)");
  check_time_step();

  IceLattice::request_history_list(neighbor, this, instance_me);
  dt = update->dt;

  // at the first init, the FixNeighHistory that keeps the tangential springs
  // takes the place of the placeholder
  if (modify->find_fix(history_id) < 0) {
    modify->replace_fix(history_id + "_DUMMY",
                        fmt::format("{} all {} {}", history_id, FixIceContactHistory::STYLE, NHISTORY), 1);
  }
  const int ifix = modify->find_fix(history_id);
  auto history_fix = (ifix >= 0) ? dynamic_cast<FixIceContactHistory *>(modify->fix[ifix]) : nullptr;
  if (!history_fix)
    error->all(FLERR, "Pair style ice/contact: its fix {} (style {}) is missing", history_id,
               FixIceContactHistory::STYLE);
  fix_history = history_fix;
  fix_history->pair = this;
  // the dissipation so far, from a restart file: counted once, on rank 0
  if (history_fix->has_restored) {
    history_fix->has_restored = false;
    dissipated[0] = (comm->me == 0) ? history_fix->restored[0] : 0.0;
    dissipated[1] = (comm->me == 0) ? history_fix->restored[1] : 0.0;
    pvector[0] = dissipated[0];
    pvector[1] = dissipated[1];
  }
  // the list is not a granular (size) list: keep every neighbour's history,
  // and leave the special bits of the neighbour list alone
  fix_history->use_bit_flag = 0;
}

/* no mixing: the coefficients of each pair of types are given */

double PairIceContact::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR,
               "Pair style ice/contact: no pair_coeff for atom types {} {} (the coefficients are not "
               "mixed: give 'pair_coeff {} {} {} d D')",
               i, j, i, j, IceLattice::ContactLawParser::GRAMMAR);
  contact[j][i] = contact[i][j];
  return contact[i][j].d;
}

/* ---------------------------------------------------------------------- */

void PairIceContact::write_restart(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) fwrite(&contact[i][j], sizeof(Contact), 1, fp);
    }
}

void PairIceContact::read_restart(FILE *fp)
{
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (me == 0) utils::sfread(FLERR, &contact[i][j], sizeof(Contact), 1, fp, nullptr, error);
        MPI_Bcast(&contact[i][j], sizeof(Contact), MPI_BYTE, 0, world);
        contact[j][i] = contact[i][j];
      }
    }
}

void PairIceContact::reset_dt()
{
  dt = update->dt;
}

/* ----------------------------------------------------------------------
   the history of the contact of i and j, as i sees it (sign -1: stored with
   j, as j sees it); nullptr when the pair is not in contact. By atom ID: the
   caller's j may be another periodic image than the one in this pair's list.
------------------------------------------------------------------------- */

double *PairIceContact::find_history(int i, int j, double &sign)
{
  if (!list || !fix_history || !fix_history->firstvalue) return nullptr;
  const tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  for (int pass = 0; pass < 2; pass++) {
    int a = pass ? j : i;
    if (pass && a >= nlocal && atom->map_style) a = atom->map(tag[j]);    // the owned one
    const tagint b = pass ? tag[i] : tag[j];
    if (a < 0 || a >= nlocal) continue;
    const int *jlist = list->firstneigh[a];
    const int jnum = list->numneigh[a];
    for (int jj = 0; jj < jnum; jj++)
      if (tag[jlist[jj] & NEIGHMASK] == b) {
        sign = pass ? -1.0 : 1.0;
        return fix_history->firstflag[a][jj] ? &fix_history->firstvalue[a][NHISTORY * jj] : nullptr;
      }
  }
  return nullptr;
}

/* ----------------------------------------------------------------------
   one pair: fforce = F_n / r (the normal force), returns the spring energy;
   svector: [0] F_n, [1] |F_t|, [2] overlap delta, [3] |xi|
------------------------------------------------------------------------- */

double PairIceContact::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/,
                              double factor_lj, double &fforce)
{
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  fforce = 0.0;
  const Contact &c = contact[itype][jtype];
  // bonded pairs (special weight 0) never get a contact force, as in compute()
  if (rsq >= c.dsq || rsq == 0.0 || factor_lj == 0.0) return 0.0;

  double **x = atom->x;
  double **v = atom->v;
  const double r = sqrt(rsq);
  double n[3], vr[3];
  for (int k = 0; k < 3; k++) {
    n[k] = (x[i][k] - x[j][k]) / r;
    vr[k] = v[i][k] - v[j][k];
  }
  const double delta = c.d - r;
  // the law with a copy of the stored history, so that nothing moves on
  double h[NHISTORY] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double sign = 1.0;
  const double *stored = (c.law.kt > 0.0) ? find_history(i, j, sign) : nullptr;
  if (stored)
    for (int k = 0; k < NHISTORY; k++) h[k] = sign * stored[k];
  const IceLattice::ContactForce cf = IceLattice::contact_force(
      c.law, delta, n, vr, c.law.keeps_history() ? h : nullptr, false, dt, IceLattice::ContactStep::REPEAT);
  fforce = cf.fn / r;
  const double xi2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];

  svector[0] = cf.fn;
  double ft2 = 0.0;    // the tangential part of the force
  for (int k = 0; k < 3; k++) ft2 += (cf.f[k] - cf.fn * n[k]) * (cf.f[k] - cf.fn * n[k]);
  svector[1] = sqrt(ft2);
  svector[2] = delta;
  svector[3] = sqrt(xi2);
  return cf.spring_energy;
}
