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

#include <vector>

namespace LAMMPS_NS {

// Per-bond state of the IceLattice bond styles.
//
// Every atom keeps, for each of its bond slots m, a block of `stride` doubles:
//   [0] tag of the bond partner the block belongs to (0 = empty),
//   [1 .. nvalues] the bond's values (see the ICE_* indices below).
// The blocks live with the atoms' bond slots, so they migrate with the atoms,
// survive reneighbouring and go into restart files. After every neighbour-list
// build, post_neighbor() maps each entry n of neighbor->bondlist to the block of
// its first atom (always a local atom that holds the bond) and, with
// newton_bond off, to the block of its second atom when that one is local too.
// Writes go to both copies, so the per-atom data is always current. A bond seen
// for the first time (at the setup of a run) gets its current length as rest
// length (atoms are at their closest images in the bond list).
class FixIceBondState : public Fix {
 public:
  // value indices shared by the IceLattice bond styles
  // (DELTA_V: viscous elongation at the end of the last step computed,
  //  DELTA_V_OLD: at its start, RATE_W: the dashpot's rate^(1/n) in it, signed, the
  //  warm start of the next step's solve, RATE_W_OLD: the warm start this step's
  //  solve had, so that a repeated solve of the step is bit-identical; ice/viscoelastic)
  enum { R0 = 0, STATUS = 1, DELTA_V = 2, DELTA_V_OLD = 3, RATE_W = 4, RATE_W_OLD = 5 };
  // per-atom accumulators after the slots: energy (J) dissipated by dashpots
  // (and by broken elements letting go), energy released by breaking; bonds of
  // the atom removed at the hand-over to contacts (count), and their crack
  // length (m; 2-D) or area (m^2; 3-D), half of each bond's to each of its atoms
  enum { E_DAMP = 0, E_BREAK = 1, N_REMOVED = 2, L_REMOVED = 3, NENERGY = 4 };
  // STATUS values; REMOVED: a broken bond handed over to pair ice/contact, deleted
  // (with its special-list entries) at the next reneighbouring
  enum { UNSET = 0, INTACT = 1, BROKEN = 2, REMOVED = 3 };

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

  int nvalues;    // values per bond
  // with check_blowup (set by ice/brittle), an intact bond stretched or compressed by
  // more than BLOWUP r0 + BLOWUP_ABS at a neighbour-list build stops the run as unstable
  // (no elastic ice element survives that; a visco-elastic one may creep that far)
  static constexpr double BLOWUP = 10.0, BLOWUP_ABS = 1e-6;
  int check_blowup;

  // Per bond-list entry n, for force loops: rest length and status, copied
  // into contiguous arrays after each neighbour-list build (reading them costs
  // a stream of 9 bytes per bond). Hoist the pointers out of the loop.
  const double *r0_list() const { return r0c; }
  const unsigned char *status_list() const { return statusc; }
  // set value k of bond-list entry n in every local copy (and in the lists)
  void set(int n, int k, double value)
  {
    state[0][off1[n] + k] = value;
    if (off2[n] >= 0) state[0][off2[n] + k] = value;
    if (k == R0) r0c[n] = value;
    if (k == STATUS) statusc[n] = (unsigned char) value;
    if (k >= DELTA_V && k <= RATE_W_OLD && hotc) hotc[NHOT * n + k - DELTA_V] = value;
  }

  // ice/viscoelastic's values DELTA_V, DELTA_V_OLD, RATE_W, RATE_W_OLD of bond-list entry n,
  // at hot_list()[NHOT * n + k - DELTA_V]: with cache_viscous set (by that style),
  // they live in this contiguous list between neighbour-list builds, and go back
  // to the atoms' blocks (sync()) before atoms migrate or are sorted, before a
  // restart is written, when find() is asked, and after each run
  static constexpr int NHOT = 4;
  int cache_viscous;
  double *hot_list()
  {
    hot_dirty = true;
    return hotc;
  }
  void sync();
  // add dissipated energy of bond-list entry n to its local atoms (half each with
  // newton_bond off, so that the two ranks that compute a bond count it once)
  void add_energy(int n, int which, double e)
  {
    if (off2[n] >= 0 || split[n]) {
      state[0][erow(off1[n]) + which] += 0.5 * e;
      if (off2[n] >= 0) state[0][erow(off2[n]) + which] += 0.5 * e;
    } else {
      state[0][erow(off1[n]) + which] += e;
    }
  }
  // values of the bond between local atom i and the atom with tag jtag, or nullptr
  double *find(int i, tagint jtag);

  // Hand-over from bonds to contacts (on while a pair ice/contact exists): a
  // broken bond whose atoms are farther apart than handover_factor r0 and than
  // the contact distance of their atom types carries no force and never will as
  // a bond: it is marked REMOVED, and at the next reneighbouring it is deleted
  // from the bond lists and the 1-2 special lists of both atoms, so that the
  // pair style's next neighbour list holds the pair as an ordinary contact.
  static constexpr double HANDOVER_DEFAULT = 1.5;    // bond_style keyword handover
  int handover;
  double handover_factor;
  double **contact_cutsq;    // the pair style's cutsq[itype][jtype]
  void hand_over(int n, double rsq, int itype, int jtype)
  {
    if (statusc[n] != BROKEN) return;
    const double rh = handover_factor * r0c[n];
    if (rsq > rh * rh && rsq > contact_cutsq[itype][jtype]) set(n, STATUS, REMOVED);
  }
  // crack length (2-D) or area (3-D) of one broken bond of rest length r0: the
  // dual-cell face it cuts (r0/sqrt(3); r0^2/(2 sqrt(2)) in 3-D)
  double crack_measure(double r0) const;

 private:
  int stride;       // 1 + nvalues
  int nslot;        // bond slots per atom
  int width;        // nslot * stride + NENERGY: one atom's row
  std::vector<double *> energy_rows;    // per atom: its energy accumulators (array_atom)
  // offset of the energy accumulators of the row that holds value offset off
  int erow(int off) const { return (off / width) * width + nslot * stride; }
  double **state;   // per-atom blocks
  int nmax_state;   // rows allocated in state
  int maxlist;
  int *off1, *off2;    // per bond-list entry: offset of its value block(s) in state[0]
  double *r0c;            // per bond-list entry: rest length
  unsigned char *statusc;    // per bond-list entry: status
  unsigned char *split;      // per bond-list entry: newton_bond off and second atom a ghost
  double *hotc;              // per bond-list entry: NHOT values (cache_viscous)
  int maxhot;
  bool hot_dirty;            // hotc holds values the blocks do not have yet

  int attach(int i, int m, tagint jtag);
  void map_bondlist();
  void remove_handed_over();
};

}    // namespace LAMMPS_NS

#endif
#endif
