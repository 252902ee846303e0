/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   fix ID group ice/field property P dist D value corr L seed S [kernel K] [grid DX]

   P: ft | k; D: weibull M | lognormal COV | normal COV; L >= 0; S > 0 (integer);
   K: gaussian (default) | exponential; DX: grid spacing (default L/8, at most L/4).
   Every bond with both atoms in the group gets the factor f (unit mean) of
   the field at its mid-point, at the first setup that sees the bond; the
   bond styles multiply its Ft or k by f. Global vector: [1] mean, [2]
   standard deviation, [3] minimum, [4] maximum of f over the bonds it set.
------------------------------------------------------------------------- */

#include "fix_ice_field.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_ice_bond_state.h"
#include "force.h"
#include "group.h"
#include "ice_args.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>
#include <unistd.h>

using namespace LAMMPS_NS;
using namespace FixConst;
using Store = FixIceBondState;

static constexpr const char *USAGE =
    "fix ID group ice/field property ft|k dist weibull M|lognormal COV|normal COV corr L seed S "
    "[kernel gaussian|exponential] [grid DX]";

FixIceField::FixIceField(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), which(-1), grid_fixed(false)
{
  if (atom->molecular != 1)
    error->all(FLERR, "Fix ice/field requires an atom style with bonds (e.g. atom_style bond)");
  if (update->first_update)
    error->all(FLERR, "Fix ice/field must be defined before the first run: the factors belong to the "
                      "bonds' reference configuration");
  const IceLattice::ArgParser args(lmp, "Fix ice/field");
  bool have_dist = false, have_corr = false, have_seed = false;
  int iarg = 3;
  while (iarg < narg) {
    const std::string key(arg[iarg]);
    const int need = (key == "dist") ? 2 : 1;
    if (iarg + need >= narg)
      error->all(FLERR, "Fix ice/field: keyword {} needs {} value(s) (expected '{}')", key, need, USAGE);
    const char *val = arg[iarg + 1];
    if (key == "property") {
      if (strcmp(val, "ft") == 0) which = Store::FACTOR_FT;
      else if (strcmp(val, "k") == 0) which = Store::FACTOR_K;
      else error->all(FLERR, "Fix ice/field: property must be ft or k, got '{}'", val);
    } else if (key == "dist") {
      const std::string d(val);
      if (d == "weibull") {
        spec.marginal = IceLattice::Marginal::WEIBULL;
        spec.value = args.number("Weibull modulus M", arg[iarg + 2], args.POSITIVE);
      } else if (d == "lognormal") {
        spec.marginal = IceLattice::Marginal::LOGNORMAL;
        spec.value = args.number("lognormal COV", arg[iarg + 2], args.POSITIVE);
      } else if (d == "normal") {
        spec.marginal = IceLattice::Marginal::NORMAL;
        spec.value = args.number("normal COV", arg[iarg + 2], args.NONNEG);
      } else {
        error->all(FLERR, "Fix ice/field: dist must be weibull, lognormal or normal, got '{}'", d);
      }
      have_dist = true;
    } else if (key == "corr") {
      spec.corr = args.number("corr (correlation length)", val, args.NONNEG);
      have_corr = true;
    } else if (key == "seed") {
      const double sd = args.number("seed", val, args.POSITIVE);
      if (sd != std::floor(sd) || sd > 9.0e15)
        error->all(FLERR, "Fix ice/field: seed must be a whole number > 0, got {}", val);
      spec.seed = (std::uint64_t) sd;
      have_seed = true;
    } else if (key == "kernel") {
      if (strcmp(val, "gaussian") == 0) spec.kernel = IceLattice::Kernel::GAUSSIAN;
      else if (strcmp(val, "exponential") == 0) spec.kernel = IceLattice::Kernel::EXPONENTIAL;
      else error->all(FLERR, "Fix ice/field: kernel must be gaussian or exponential, got '{}'", val);
    } else if (key == "grid") {
      spec.dx = args.number("grid DX", val, args.POSITIVE);
    } else {
      error->all(FLERR, "Fix ice/field: unknown keyword '{}' (expected '{}')", key, USAGE);
    }
    iarg += 1 + need;
  }
  if (which < 0 || !have_dist || !have_corr || !have_seed)
    error->all(FLERR, "Illegal fix ice/field command: property, dist, corr and seed are required ('{}')", USAGE);
  if (spec.corr > 0.0 && spec.dx > 0.25 * spec.corr * (1.0 + 1e-12))
    error->all(FLERR, "Fix ice/field: grid {} is coarser than corr/4 = {}: the grid must resolve the correlation",
               spec.dx, 0.25 * spec.corr);
  for (int k = 0; k < 4; k++) stats[k] = 0.0;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0;
}

int FixIceField::setmask()
{
  return POST_NEIGHBOR;    // for setup_post_neighbor: it acts at the setup of a run only
}

void FixIceField::init()
{
  Store *store = Store::require(lmp, "Fix ice/field");
  if (!store->owned_by().factor[which])
    error->all(FLERR, "Fix ice/field: bond style {} takes no per-bond factor of {}", store->owned_by().style,
               which == Store::FACTOR_FT ? "ft" : "k");
  for (int k = 0; k < modify->nfix; k++) {
    auto other = dynamic_cast<FixIceField *>(modify->fix[k]);
    if (other && other != this && other->which == which)
      error->all(FLERR, "Fix ice/field: fixes {} and {} both set property {}", other->id, id,
                 which == Store::FACTOR_FT ? "ft" : "k");
  }
  if (modify->find_fix(Store::ID) > modify->find_fix(id))
    error->all(FLERR, "Fix ice/field: define it after the bond_style command (the per-bond state must come first)");
  store->enable_factors();
}

/* at each setup: the bonds not seen yet get their factor */

void FixIceField::setup_post_neighbor()
{
  assign();
  take_stats();
}

void FixIceField::assign()
{
  Store *store = FixIceBondState::find(lmp);
  const int idx = store->factor_index(which);
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  double **x = atom->x;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  const int dim = domain->dimension;

  // the bonds of the group whose factor is not set yet
  std::vector<int> todo;
  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0], i2 = bondlist[n][1];
    if (!(mask[i1] & groupbit) || !(mask[i2] & groupbit)) continue;
    const double *v = store->find(i1, tag[i2]);    // the first atom of an entry is local
    if (v && v[idx] == 0.0) todo.push_back(n);
  }
  bigint nmine = (bigint) todo.size(), nall = 0;
  MPI_Allreduce(&nmine, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nall == 0) {
    bigint nb = 0, nball = 0;
    for (int n = 0; n < nbondlist; n++)
      if ((mask[bondlist[n][0]] & groupbit) && (mask[bondlist[n][1]] & groupbit)) nb++;
    MPI_Allreduce(&nb, &nball, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (nball == 0)
      error->all(FLERR, "Fix ice/field {}: group {} has no bonds with both atoms in it", id, group->names[igroup]);
    return;
  }

  // the grid: over the group's atoms at the first setup (one period in periodic dimensions)
  if (spec.corr > 0.0 && !field.built()) {
    if (!grid_fixed) {
      double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}, period[3] = {0, 0, 0};
      bool periodic[3] = {false, false, false};
      double mine_lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, mine_hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
      for (int i = 0; i < atom->nlocal; i++)
        if (mask[i] & groupbit)
          for (int d = 0; d < 3; d++) {
            mine_lo[d] = MIN(mine_lo[d], x[i][d]);
            mine_hi[d] = MAX(mine_hi[d], x[i][d]);
          }
      MPI_Allreduce(mine_lo, lo, 3, MPI_DOUBLE, MPI_MIN, world);
      MPI_Allreduce(mine_hi, hi, 3, MPI_DOUBLE, MPI_MAX, world);
      for (int d = 0; d < dim; d++) {
        periodic[d] = domain->periodicity[d];
        period[d] = domain->prd[d];
        if (periodic[d]) lo[d] = domain->boxlo[d];
      }
      const IceLattice::RandomField::Grid grid = IceLattice::RandomField::plan(spec, dim, lo, hi, periodic, period);
      const double bytes = grid.bytes();
      const double phys = (double) sysconf(_SC_PHYS_PAGES) * (double) sysconf(_SC_PAGE_SIZE);
      const double points = (double) grid.nfft[0] * grid.nfft[1] * grid.nfft[2];
      if (points > 2.0e9 || (phys > 0.0 && bytes > 0.5 * phys))
        error->all(FLERR,
                   "Fix ice/field {}: the field's grid ({} x {} x {} points with padding, spacing {}) "
                   "needs {:.3g} GB on every rank, more than half of this machine's {:.3g} GB: use a "
                   "coarser grid (keyword grid, at most corr/4)",
                   id, grid.nfft[0], grid.nfft[1], grid.nfft[2], grid.dx[0], bytes / 1e9, phys / 1e9);
      field_grid = grid;
      grid_fixed = true;
    }
    const double t0 = MPI_Wtime();
    const double neg = field.build(spec, field_grid);
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "Fix ice/field {}: Gaussian field on {} x {} x {} points (transform {} x {} x {}), "
                     "spacing {:.4g}, in {:.3g} s; negative spectral mass of the embedding {:.2e}\n",
                     id, field_grid.n[0], field_grid.n[1], dim == 3 ? field_grid.n[2] : 1, field_grid.nfft[0],
                     field_grid.nfft[1], dim == 3 ? field_grid.nfft[2] : 1, field_grid.dx[0], MPI_Wtime() - t0, neg);
    if (neg > 1.0e-3 && comm->me == 0)
      error->warning(FLERR,
                     "Fix ice/field {}: the embedding's spectrum is {:.2g} negative (clipped): the "
                     "field's correlation is approximate; a periodic box side shorter than about 6 "
                     "correlation lengths does this",
                     id, neg);
  }

  for (const int n : todo) {
    const int i1 = bondlist[n][0], i2 = bondlist[n][1];
    // the mid-point, in the box (the two ranks of a bond across a boundary agree)
    double mid[3];
    for (int d = 0; d < 3; d++) mid[d] = 0.5 * (x[i1][d] + x[i2][d]);
    domain->remap(mid);
    // corr 0: independent values, from the seed and the mid-point alone (atom IDs
    // depend on how the atoms were made, the positions do not)
    const double g = (spec.corr > 0.0) ? field.sample(mid) : IceLattice::hashed_normal(spec.seed, mid);
    store->set(n, idx, spec.factor(g));
  }
  field.release();    // made again only if a later setup finds new bonds
}

/* mean, standard deviation, min, max of f over the bonds it set (each bond once) */

void FixIceField::take_stats()
{
  Store *store = FixIceBondState::find(lmp);
  const int idx = store->factor_index(which);
  tagint *tag = atom->tag;
  int *num_bond = atom->num_bond;
  tagint **bond_atom = atom->bond_atom;
  const int newton_bond = force->newton_bond;
  double sum[2] = {0.0, 0.0}, n = 0.0, lo = HUGE_VAL, hi = -HUGE_VAL;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < num_bond[i]; m++) {
      if (!newton_bond && tag[i] > bond_atom[i][m]) continue;
      const double *v = store->find(i, bond_atom[i][m]);
      if (!v || v[idx] == 0.0) continue;
      const double f = v[idx];
      sum[0] += f;
      sum[1] += f * f;
      n += 1.0;
      lo = MIN(lo, f);
      hi = MAX(hi, f);
    }
  double mine[3] = {sum[0], sum[1], n}, all[3];
  MPI_Allreduce(mine, all, 3, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&lo, &stats[2], 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&hi, &stats[3], 1, MPI_DOUBLE, MPI_MAX, world);
  if (all[2] > 0.0) {
    stats[0] = all[0] / all[2];
    stats[1] = (all[2] > 1.0) ? sqrt(MAX(0.0, (all[1] - all[0] * all[0] / all[2]) / (all[2] - 1.0))) : 0.0;
  }
  if (comm->me == 0)
    utils::logmesg(lmp, "Fix ice/field {}: {:.0f} bonds, factor of {}: mean {:.6g}, standard deviation {:.6g}, "
                        "min {:.6g}, max {:.6g}\n",
                   id, all[2], which == Store::FACTOR_FT ? "Ft" : "k", stats[0], stats[1], stats[2], stats[3]);
}

double FixIceField::compute_vector(int n)
{
  return stats[n];
}
