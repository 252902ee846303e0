/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   Contacts between nodes that are not bonded (fragments, rubble), after
   Sayed & Timco (1998): each node is a disk (2-D) or sphere (3-D); two nodes
   closer than the contact distance d (the sum of their radii) overlap by
   delta = d - r and push each other apart along the line of centres with

     F_n = kn delta - C v_n                  (spring + dashpot, v_n < 0 approaching)

   and Coulomb friction acts through a tangential spring on the tangential
   displacement xi since the contact began (neighbour history, FixNeighHistory):

     F_t = -kt xi,   |F_t| <= mu |F_n|       (slip: xi cut back to the limit)

   Forces act at the centres: no rotation. Energy (eng_vdwl): the normal and
   tangential spring energies; pvector: the energy dissipated by the normal
   dashpot [0] and by friction slip [1], cumulative on this rank.
------------------------------------------------------------------------- */

#include "pair_ice_contact.h"

#include "ice_compat.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

namespace {

/* LAMMPS's neighbour history (FixNeighHistory), except at write_restart: its
   write_restart() copies the history from the neighbour list into the
   per-atom partner lists again (pre_exchange), but the write_restart command
   has just moved the atoms and rebuilt the ghost atoms, so that the list no
   longer matches them: a contact with a ghost atom lost its history or got
   another's (LAMMPS 29 Sep 2021 and 4 Feb 2025; see lammps/lammps#3022).
   Between runs the partner lists are current (post_run made the copy); only
   a restart file written during a run (the restart command) needs it.
   Its global restart record carries the pair style's dissipated energies
   (pvector), summed over the ranks. */

class FixIceContactHistory : public FixNeighHistory {
 public:
  FixIceContactHistory(LAMMPS *lmp, int narg, char **arg) : FixNeighHistory(lmp, narg, arg)
  {
    restored[0] = restored[1] = 0.0;
  }
  void write_restart(FILE *fp) override
  {
    if (update->whichflag != 0) pre_exchange();
    double mine[2] = {0.0, 0.0}, all[2];
    if (pair && pair->pvector) mine[0] = pair->pvector[0], mine[1] = pair->pvector[1];
    MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
    if (comm->me == 0) {
      int size = 2 * sizeof(double);
      fwrite(&size, sizeof(int), 1, fp);
      fwrite(all, sizeof(double), 2, fp);
    }
  }
  void restart(char *buf) override
  {
    auto list = (double *) buf;
    restored[0] = list[0];
    restored[1] = list[1];
    has_restored = true;
  }
  double restored[2];    // the dissipated energies of the restart file (all ranks)
  bool has_restored = false;
};

Fix *create_history(LAMMPS *lmp, int narg, char **arg)
{
  return new FixIceContactHistory(lmp, narg, arg);
}

const char *const HISTORY_STYLE = "ICE_CONTACT_HISTORY";

}    // namespace

// history of each contact (FixNeighHistory): the tangential spring xi (x, y, z),
// and v_n n of the last step (its dashpot force / -C), for the dissipation.
// Both change sign with the order of the pair, as FixNeighHistory assumes.
static constexpr int NHISTORY = 6;
static constexpr int VN = 3;

PairIceContact::PairIceContact(LAMMPS *lmp) :
    Pair(lmp), contact(nullptr), dt(0.0), fix_history(nullptr)
{
  single_enable = 1;
  restartinfo = 1;
  nondefault_history_transfer = 0;    // xi of (j,i) = -xi of (i,j): the default

  single_extra = 4;
  svector = new double[single_extra];

  nextra = 2;
  pvector = new double[nextra];
  dissipated[0] = dissipated[1] = 0.0;
  pvector[0] = pvector[1] = 0.0;

  // a placeholder for the FixNeighHistory created at the first init_style,
  // so that its place among the fixes is where the pair style was defined
  // (as LAMMPS's granular pair styles do). A fixed ID, so that read_restart
  // finds the tangential springs again whichever pair styles were defined
  // before; numbered only beside another ice/contact (pair_style hybrid).
  (*modify->fix_map)[HISTORY_STYLE] = &create_history;    // internal, like NEIGH_HISTORY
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

      // a pair across two ranks with newton off is computed on both: half each
      const double share = (newton_pair || j < nlocal) ? 1.0 : 0.5;

      // apart (or a bonded pair): no force; a contact that has just opened
      // forgets its history, after the last step's share of the dissipation
      if (rsq >= c.dsq || factor_lj == 0.0) {
        if (touch[jj]) {
          double *h = &allhistory[NHISTORY * jj];
          if (advance) {
            const double dx = (v[i][0] - v[j][0]) * dt;
            const double dy = (v[i][1] - v[j][1]) * dt;
            const double dz = (v[i][2] - v[j][2]) * dt;
            // the dashpot force of the last step over this step's displacement
            dis_damp += share * 0.5 * c.damp * (h[VN] * dx + h[VN + 1] * dy + h[VN + 2] * dz);
            // the tangential spring released: its energy and its last force's work
            dis_slip += share * 0.5 * c.kt *
                (h[0] * h[0] + h[1] * h[1] + h[2] * h[2] + h[0] * dx + h[1] * dy + h[2] * dz);
          }
          touch[jj] = 0;
          for (int k = 0; k < NHISTORY; k++) h[k] = 0.0;
        }
        continue;
      }

      // unit normal n from j to i, overlap
      const double r = sqrt(rsq);
      if (r == 0.0) continue;    // coincident nodes: no direction, no force
      const double rinv = 1.0 / r;
      const double nx = delx * rinv, ny = dely * rinv, nz = delz * rinv;
      const double delta = c.d - r;

      // velocity of i relative to j and its normal part (< 0: approaching)
      const double vrx = v[i][0] - v[j][0];
      const double vry = v[i][1] - v[j][1];
      const double vrz = v[i][2] - v[j][2];
      const bool memory = c.kt > 0.0 || c.damp > 0.0;    // the contact keeps a history
      double *h = memory ? &allhistory[NHISTORY * jj] : nullptr;
      double vn = vrx * nx + vry * ny + vrz * nz;
      // the setup of a run repeats the forces of the current step: with the v_n
      // of that step (velocity-Verlet's half-step velocity), not the full-step one
      if (minimizing)
        vn = 0.0;
      else if (!advance && memory && touch[jj])
        vn = h[VN] * nx + h[VN + 1] * ny + h[VN + 2] * nz;

      // normal force on i: spring + dashpot
      const double fn = c.kn * delta - c.damp * vn;
      double fx = fn * nx, fy = fn * ny, fz = fn * nz;

      // dissipation of a step (velocity-Verlet: the mean of the forces at its two
      // ends over its displacement): the dashpot's, and the friction's below
      double etan = 0.0;
      if (memory) {
        touch[jj] = 1;
        // relative displacement of this step: the velocities are those of half a step ago
        const double dx = vrx * dt, dy = vry * dt, dz = vrz * dt;
        if (advance) {
          dis_damp += share * 0.5 * c.damp * (vn * vn * dt + h[VN] * dx + h[VN + 1] * dy + h[VN + 2] * dz);
          h[VN] = vn * nx;
          h[VN + 1] = vn * ny;
          h[VN + 2] = vn * nz;
        }

        // friction: tangential spring xi, Coulomb limit mu |F_n|
        if (c.kt > 0.0) {
          double *xi = h;
          double sx = 0.0, sy = 0.0, sz = 0.0;    // tangential displacement of this step
          if (advance) {
            // the contact turned: rotate xi into the new tangent plane, length kept
            const double xin = xi[0] * nx + xi[1] * ny + xi[2] * nz;
            if (xin != 0.0) {
              const double len2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
              xi[0] -= xin * nx;
              xi[1] -= xin * ny;
              xi[2] -= xin * nz;
              const double prj2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
              const double keep = (prj2 > 0.0) ? sqrt(len2 / prj2) : 0.0;
              xi[0] *= keep;
              xi[1] *= keep;
              xi[2] *= keep;
            }
            // stretch by the tangential relative displacement of this step
            sx = dx - vn * nx * dt;
            sy = dy - vn * ny * dt;
            sz = dz - vn * nz * dt;
            xi[0] += sx;
            xi[1] += sy;
            xi[2] += sz;
          }
          double ftx = -c.kt * xi[0], fty = -c.kt * xi[1], ftz = -c.kt * xi[2];
          const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
          const double ftmax = c.mu * fabs(fn);
          if (ft2 > ftmax * ftmax) {
            // slip: the force is the Coulomb limit, the spring is cut back to it
            const double scale = ftmax / sqrt(ft2);
            ftx *= scale;
            fty *= scale;
            ftz *= scale;
            if (advance) {
              // T = xi before the cut, s = scale: the work of the mean force over
              // the step minus the change of the spring energy,
              // kt/2 (1 - s) ((1 + s) |T|^2 - T.S)
              const double t2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
              const double ts = xi[0] * sx + xi[1] * sy + xi[2] * sz;
              dis_slip += share * 0.5 * c.kt * (1.0 - scale) * ((1.0 + scale) * t2 - ts);
              xi[0] *= scale;
              xi[1] *= scale;
              xi[2] *= scale;
            }
          }
          fx += ftx;
          fy += fty;
          fz += ftz;
          if (eflag) etan = 0.5 * c.kt * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
        }
      }

      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
      if (newton_pair || j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
      }
      if (evflag) {
        const double evdwl = eflag ? 0.5 * c.kn * delta * delta + etan : 0.0;
        ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fx, fy, fz, delx, dely, delz);
      }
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
    for (int j = 0; j <= n; j++) contact[i][j] = Contact{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
}

/* pair_style ice/contact (no arguments) */

void PairIceContact::settings(int narg, char **arg)
{
  if (narg != 0)
    error->all(FLERR,
               "Illegal pair_style ice/contact command: it takes no arguments, got {} ('{}'); "
               "the coefficients are set by 'pair_coeff I J kn C mu kt d'",
               narg, arg[0]);
}

static double coeff_value(LAMMPS *lmp, const char *what, const char *arg, bool positive)
{
  char *end = nullptr;
  const double v = strtod(arg, &end);
  if (!end || end == arg || *end != '\0' || !std::isfinite(v))
    lmp->error->all(FLERR, "Pair_coeff ice/contact: {} must be a number, got '{}'", what, arg);
  if (positive && v <= 0.0)
    lmp->error->all(FLERR, "Pair_coeff ice/contact: {} must be > 0, got {}", what, arg);
  if (!positive && v < 0.0)
    lmp->error->all(FLERR, "Pair_coeff ice/contact: {} must be >= 0, got {}", what, arg);
  return v;
}

/* pair_coeff I J kn C mu kt d */

void PairIceContact::coeff(int narg, char **arg)
{
  if (narg != 7)
    error->all(FLERR,
               "Incorrect args for pair coefficients: pair style ice/contact expects "
               "'pair_coeff I J kn C mu kt d', got {} argument(s)",
               narg);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  Contact c;
  c.kn = coeff_value(lmp, "kn (normal spring, N/m)", arg[2], false);
  c.damp = coeff_value(lmp, "C (normal dashpot, N s/m)", arg[3], false);
  c.mu = coeff_value(lmp, "mu (friction coefficient)", arg[4], false);
  c.kt = coeff_value(lmp, "kt (tangential spring, N/m)", arg[5], false);
  c.d = coeff_value(lmp, "d (contact distance, m)", arg[6], true);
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

  IceLattice::request_history_list(neighbor, this, instance_me);
  dt = update->dt;

  // at the first init, the FixNeighHistory that keeps the tangential springs
  // takes the place of the placeholder
  if (modify->find_fix(history_id) < 0) {
    modify->replace_fix(history_id + "_DUMMY",
                        fmt::format("{} all {} {}", history_id, HISTORY_STYLE, NHISTORY), 1);
  }
  const int ifix = modify->find_fix(history_id);
  if (ifix < 0 || strcmp(modify->fix[ifix]->style, HISTORY_STYLE) != 0)
    error->all(FLERR, "Pair style ice/contact: its fix {} (style {}) is missing", history_id,
               HISTORY_STYLE);
  auto history_fix = (FixIceContactHistory *) modify->fix[ifix];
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
               "mixed: give 'pair_coeff {} {} kn C mu kt d')",
               i, j, i, j);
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
  const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
  const double fn = c.kn * delta - c.damp * vn;
  fforce = fn / r;

  double xi2 = 0.0;
  double sign = 1.0;
  const double *xi = (c.kt > 0.0) ? find_history(i, j, sign) : nullptr;
  if (xi) xi2 = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
  const double ft = MIN(c.kt * sqrt(xi2), c.mu * fabs(fn));

  svector[0] = fn;
  svector[1] = ft;
  svector[2] = delta;
  svector[3] = sqrt(xi2);
  return 0.5 * c.kn * delta * delta + 0.5 * c.kt * xi2;
}
