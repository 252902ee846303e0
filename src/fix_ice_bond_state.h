/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ice/bond/state,FixIceBondState);
// clang-format on
#else

#ifndef LMP_FIX_ICE_BOND_STATE_H
#define LMP_FIX_ICE_BOND_STATE_H

#include "fix.h"

#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// The per-bond store of the IceLattice bond styles: it stores and migrates, nothing else.
//
// Every atom keeps, for each of its bond slots m, a block of 1 + nvalues doubles:
//   [0] tag of the bond partner the block belongs to (0 = empty),
//   [1 .. nvalues] the bond's values (R0, STATUS, then the style's own values),
// and after the blocks NACCUM per-atom accumulators (energies, removed bonds).
// The blocks live with the atoms, so they migrate with them, survive reneighbouring
// and go into restart files. After every neighbour-list build each entry n of
// neighbor->bondlist is mapped to the block of its first atom (and, with newton_bond
// off, of its second atom when that one is local too); set() writes every copy.
// For the force loops the values of each entry are also kept side by side in
// bond-list order (r0_list(), status_list(), values_list()); those lists are written
// back to the blocks before atoms migrate, before a restart is written, when find()
// is asked and after each run. A bond seen for the first time (at the setup of a run)
// gets its current length as rest length.
class FixIceBondState : public Fix {
 public:
  // the values every bond keeps: rest length and status; a bond style's own values
  // (declared by the style, IceBondBase's constructor) follow from OWN on
  enum { R0 = 0, STATUS = 1, OWN = 2 };
  // per-atom accumulators: energy dissipated by dashpots (and by broken elements
  // letting go) and released by breaking; bonds of the atom removed at the hand-over
  // to contacts (count) and their crack length (2-D) or area (3-D), half of each
  // bond's to each of its atoms; of those removed, the ones broken in shear or crushing
  enum { E_DAMP = 0, E_BREAK = 1, N_REMOVED = 2, L_REMOVED = 3, N_REMOVED_SHEAR = 4, NACCUM = 5 };
  // STATUS values; REMOVED: a broken bond handed over to pair ice/contact
  enum { UNSET = 0, INTACT = 1, BROKEN = 2, REMOVED = 3 };
  static constexpr const char *ID = "ICE_BOND_STATE";

  // The store of this LAMMPS instance while an IceLattice bond style is the bond
  // style (it made the store and owns it), else nullptr. require(): the same, or an
  // error naming `who` (the command that needs an IceLattice bond style)
  static FixIceBondState *find(class LAMMPS *lmp);
  static FixIceBondState *require(class LAMMPS *lmp, const char *who);

  // What the owning bond style declares: its name (for messages), the names of its
  // own values per bond, and the per-bond factors (fix ice/field) its law applies
  struct Owner {
    class Bond *bond = nullptr;
    const char *style = "";
    std::vector<std::string> values;
    bool factor[2] = {false, false};    // FACTOR_FT, FACTOR_K
    // a broken bond with these stored values failed in shear or crushing (else in tension)
    std::function<bool(const double *)> failed_in_shear;
  };
  void set_owner(const Owner &o) { owner = o; }
  void release_owner(class Bond *bond)
  {
    if (owner.bond == bond) owner.bond = nullptr;
  }
  const Owner &owned_by() const { return owner; }
  bool broken_in_shear(const double *v) const { return owner.failed_in_shear && owner.failed_in_shear(v); }
  const char *made_by() const { return made_by_style.c_str(); }    // the style that made it
  void set_made_by(const char *style) { made_by_style = style; }

  // dissipated energy is tallied by the bond style only while a compute asks for it
  void request_energy_tally() { tally_requested = true; }
  bool energy_tally_requested() const { return tally_requested; }

  FixIceBondState(class LAMMPS *, int, char **);
  ~FixIceBondState() override;
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void min_pre_exchange() override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  void min_setup(int) override;
  void min_post_neighbor() override;
  void post_run() override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  int values_per_bond() const { return nstyle; }

  // per-bond factors of the strength Ft and of the spring constant k (fix ice/field):
  // two more values per bond after the style's own, made on request
  void enable_factors();
  bool has_factors() const { return factors; }
  int factor_index(int which) const { return nstyle + which; }    // which: FACTOR_FT, FACTOR_K
  enum { FACTOR_FT = 0, FACTOR_K = 1 };
  // factor `which` of the bond with stored values v: 1 without factors or where the
  // field has not reached the bond (a stored 0)
  double factor(const double *v, int which) const { return factors ? factor_of(v[factor_index(which)]) : 1.0; }
  static double factor_of(double stored) { return (stored != 0.0) ? stored : 1.0; }
  // per bond-list entry (nullptr without factors)
  const double *ft_factor_list() const { return ft_factor_by_entry; }
  const double *k_factor_list() const { return k_factor_by_entry; }
  // made while read_restart reads the force fields, before it reads the atoms: the
  // bond style makes the store again at init, and it then reads the atoms' values
  void mark_made_before_restart_atoms() { made_before_restart_atoms = true; }
  bool awaits_restart_atoms() const { return made_before_restart_atoms; }

  // per bond-list entry n, in bond-list order (hoist the pointers out of loops)
  const double *r0_list() const { return r0_by_entry; }
  const unsigned char *status_list() const { return status_by_entry; }
  // the style's own values (from OWN on), extra_per_bond() per entry; a force loop
  // that changed them says so with values_changed(), so that they go back to the blocks
  int extra_per_bond() const { return nextra; }
  double *values_list() const { return extra_by_entry; }
  void values_changed() { extra_dirty = true; }

  // value k of bond-list entry n, in every local copy
  void set(int n, int k, double value)
  {
    blocks[0][first_block[n] + k] = value;
    if (second_block[n] >= 0) blocks[0][second_block[n] + k] = value;
    if (k == R0) r0_by_entry[n] = value;
    if (k == STATUS) status_by_entry[n] = (unsigned char) value;
    if (k >= OWN && k < nstyle && extra_by_entry) extra_by_entry[nextra * n + k - OWN] = value;
    if (factors && k >= nstyle) (k == nstyle ? ft_factor_by_entry : k_factor_by_entry)[n] = value;
  }
  // add to accumulator `which` of the local atoms of bond-list entry n: half to each
  // with newton_bond off, so that the two ranks that compute a bond count it once
  void accumulate(int n, int which, double e)
  {
    if (second_block[n] >= 0 || partner_is_ghost_copy[n]) {
      blocks[0][accum_offset(first_block[n]) + which] += 0.5 * e;
      if (second_block[n] >= 0) blocks[0][accum_offset(second_block[n]) + which] += 0.5 * e;
    } else {
      blocks[0][accum_offset(first_block[n]) + which] += e;
    }
  }
  // the accumulators of local atom i
  double *accumulators(int i) { return blocks[i] + nslot * stride; }
  // the accumulators of the atoms that left the model on this rank (fix ice/clear):
  // the computes add them to those of the atoms, so that no energy or crack is lost
  double *departed() { return departed_sums; }
  void depart(int i)
  {
    for (int k = 0; k < NACCUM; k++) departed_sums[k] += accumulators(i)[k];
  }

  // values of the bond between local atom i and the atom with tag jtag, or nullptr
  double *find(int i, tagint jtag);
  // forget the block of that bond (it left the bond list of atom i)
  void erase(int i, tagint jtag);
  void sync();    // the lists in bond-list order back to the blocks

 private:
  int nstyle;       // values per bond of the bond style (R0, STATUS, its own)
  bool factors;     // two factor values follow them (enable_factors())
  int nvalues;      // values per bond: nstyle (+ 2 with factors)
  int nextra;       // nstyle - 2
  int stride;       // 1 + nvalues
  int nslot;        // bond slots per atom
  int width;        // nslot * stride + NACCUM: one atom's row
  std::vector<double *> accum_rows;    // per atom: its accumulators (array_atom)
  int accum_offset(int off) const { return (off / width) * width + nslot * stride; }
  double **blocks;     // per atom: its row
  int nmax_rows;       // rows allocated
  int maxlist;         // bond-list entries allocated
  int *first_block, *second_block;    // per entry: offset of its value block(s) in blocks[0]
  unsigned char *partner_is_ghost_copy;    // per entry: newton_bond off and second atom a ghost
  double *r0_by_entry;
  unsigned char *status_by_entry;
  double *extra_by_entry;
  double *ft_factor_by_entry, *k_factor_by_entry;
  bool extra_dirty;    // extra_by_entry holds values the blocks do not have yet
  bool made_before_restart_atoms;
  double departed_sums[NACCUM];
  Owner owner;
  std::string made_by_style;
  bool tally_requested;

  int attach(int i, int m, tagint jtag);
  void relayout(int want_slots, int want_values);    // keeps what the blocks hold
  void map_bondlist();
  void free_lists();
};

}    // namespace LAMMPS_NS

#endif
#endif
