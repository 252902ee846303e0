/* ----------------------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later

   compute ID group ice/bond/local value1 value2 ...
   values: batom1 batom2 ft k r0 broken
   Local vector (one value) or array, one row per bond with both atoms in
   the group, listed once (by the atom that holds it with newton_bond on,
   by the lower tag with newton_bond off); for dump local.
------------------------------------------------------------------------- */

#include "compute_ice_bond_local.h"

#include "atom.h"
#include "bond.h"
#include "error.h"
#include "fix_ice_bond_state.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using Store = FixIceBondState;

ComputeIceBondLocal::ComputeIceBondLocal(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), vlocal(nullptr), alocal(nullptr)
{
  if (narg < 4)
    error->all(FLERR, "Illegal compute ice/bond/local command: expected values (batom1 batom2 ft k r0 broken)");
  if (atom->molecular != 1)
    error->all(FLERR, "Compute ice/bond/local requires an atom style with bonds (e.g. atom_style bond)");
  for (int iarg = 3; iarg < narg; iarg++) {
    const std::string v(arg[iarg]);
    if (v == "batom1") values.push_back(BATOM1);
    else if (v == "batom2") values.push_back(BATOM2);
    else if (v == "ft") values.push_back(FT);
    else if (v == "k") values.push_back(K);
    else if (v == "r0") values.push_back(R0);
    else if (v == "broken") values.push_back(BROKEN);
    else
      error->all(FLERR, "Compute ice/bond/local: unknown value '{}' (allowed: batom1 batom2 ft k r0 broken)", v);
  }
  local_flag = 1;
  size_local_cols = (values.size() == 1) ? 0 : (int) values.size();
}

ComputeIceBondLocal::~ComputeIceBondLocal()
{
  memory->destroy(vlocal);
  memory->destroy(alocal);
}

void ComputeIceBondLocal::init()
{
  FixIceBondState::require(lmp, "Compute ice/bond/local");
}

void ComputeIceBondLocal::compute_local()
{
  invoked_local = update->ntimestep;
  Store *store = FixIceBondState::find(lmp);
  int dim = 0;
  auto *kt = static_cast<double *>(force->bond->extract("k", dim));
  auto *ftt = static_cast<double *>(force->bond->extract("Ft", dim));
  tagint *tag = atom->tag;
  int *mask = atom->mask;
  int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;
  const int newton_bond = force->newton_bond;
  const int ncol = (int) values.size();

  for (int pass = 0; pass < 2; pass++) {
    int row = 0;
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      for (int m = 0; m < num_bond[i]; m++) {
        const tagint jtag = bond_atom[i][m];
        if (!newton_bond && tag[i] > jtag) continue;
        const int j = atom->map(jtag);
        if (j >= 0 && !(mask[j] & groupbit)) continue;
        if (pass == 0) {
          row++;
          continue;
        }
        const int type = bond_type[i][m];
        const double *v = store ? store->find(i, jtag) : nullptr;
        const double ff = v ? store->factor(v, Store::FACTOR_FT) : 1.0;
        const double kf = v ? store->factor(v, Store::FACTOR_K) : 1.0;
        double *out = (ncol == 1) ? &vlocal[row] : alocal[row];
        for (int c = 0; c < ncol; c++) {
          double val = 0.0;
          switch (values[c]) {
            case BATOM1: val = (double) tag[i]; break;
            case BATOM2: val = (double) jtag; break;
            case FT: val = (type > 0 && ftt) ? ftt[type] * ff : 0.0; break;    // inf stays inf
            case K: val = (type > 0 && kt) ? kt[type] * kf : 0.0; break;
            case R0: val = v ? v[Store::R0] : 0.0; break;
            case BROKEN: val = (v && v[Store::STATUS] >= Store::BROKEN) ? 1.0 : 0.0; break;
          }
          out[c] = val;
        }
        row++;
      }
    }
    if (pass == 0) {
      size_local_rows = row;
      if (row > nmax) {
        nmax = row;
        if (ncol == 1) {
          memory->destroy(vlocal);
          memory->create(vlocal, nmax, "ice/bond/local:vector");
        } else {
          memory->destroy(alocal);
          memory->create(alocal, nmax, ncol, "ice/bond/local:array");
        }
      }
      vector_local = vlocal;
      array_local = alocal;
    }
  }
}

double ComputeIceBondLocal::memory_usage()
{
  return (double) nmax * values.size() * sizeof(double);
}
