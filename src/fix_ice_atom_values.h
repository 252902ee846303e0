/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ice/atom/values,FixIceAtomValues);
// clang-format on
#else

#ifndef LMP_FIX_ICE_ATOM_VALUES_H
#define LMP_FIX_ICE_ATOM_VALUES_H

#include "fix.h"
#include "ice_atom_quantity.h"

#include <memory>
#include <vector>

namespace LAMMPS_NS {

// The per-atom quantities of the IceLattice bond loop (IceLattice::AtomQuantity),
// internal, made by the first style or compute that asks for one. Each atom has a
// row of every quantity's columns twice: `step`, the quantity from the bond forces of
// the last force computation, and `input`, the one the force laws of that computation
// read (owned and ghost atoms). A computation for a new step takes the last `step` as
// its `input`; a second one for the same step (the setup of a following run) reads the
// same `input` again, so it repeats the step. The rows migrate with the atoms and go
// into restart files.
class FixIceAtomValues : public Fix {
 public:
  static constexpr const char *ID = "ICE_ATOM_VALUES";
  FixIceAtomValues(class LAMMPS *, int, char **);
  ~FixIceAtomValues() override;
  int setmask() override { return 0; }

  // the instance of this LAMMPS, or nullptr
  static FixIceAtomValues *find(class LAMMPS *lmp);
  // keep quantity q (made if there is none, kept once per name); returns its offset
  static int keep(class LAMMPS *lmp, std::unique_ptr<IceLattice::AtomQuantity> q);
  bool empty() const { return quantities.empty(); }
  void init() override;

  // the bond loop: before it (newstep: a new step), for each bond, after it
  void begin_loop();
  void tally(const IceLattice::BondView &b, double r0, const double *f1, bool local1, bool local2)
  {
    double *q1 = local1 ? rows[b.i1] : nullptr, *q2 = local2 ? rows[b.i2] : nullptr;
    for (std::size_t k = 0; k < quantities.size(); k++)
      quantities[k]->tally(b, r0, f1, q1 ? q1 + offsets[k] : nullptr, q2 ? q2 + offsets[k] : nullptr);
  }
  void end_loop();

  // atom i's values of the quantity at `offset`: from the last force computation, and
  // what the force laws of that computation read (owned and ghost atoms)
  const double *step(int i, int offset) const { return rows[i] + offset; }
  const double *input(int i, int offset) const { return rows[i] + width + offset; }

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override { return 2 + 2 * width; }
  int maxsize_restart() override { return 2 + 2 * width; }
  double memory_usage() override;

 private:
  std::vector<std::unique_ptr<IceLattice::AtomQuantity>> quantities;
  std::vector<int> offsets;
  int width;       // the columns of all quantities; a row holds 2 x width
  double **rows;
  int nmax_rows;
  bigint laststep;
  // rows read from a restart file before the quantities were asked for again (the fix
  // is made, and reads its atoms, before its quantities are added): the width they
  // were written with, and the rows of local atoms 0, 1, ...; applied once the
  // quantities have that width again, before the first force computation
  int pending_width;
  std::vector<double> pending;
  void relayout(int newwidth);
};

}    // namespace LAMMPS_NS

#endif
#endif
