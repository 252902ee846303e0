/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_ICE_BOND_BASE_H
#define LMP_ICE_BOND_BASE_H

#include "atom.h"
#include "bond.h"
#include "fix_ice_atom_values.h"
#include "fix_ice_bond_state.h"
#include "fix_ice_handover.h"
#include "force.h"
#include "ice_args.h"
#include "ice_broken_type.h"
#include "ice_lost_atoms.h"
#include "ice_bond_view.h"
#include "neighbor.h"

#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

// A force law's force() must be inlined into the bond loop: the loop's cost is that of
// a few floating-point operations per bond, and GCC leaves the visco-elastic law (its
// Newton step) out of line, 1.3-1.4 x slower (bench/run_bond_bench.py). The one place
// with compiler-specific code.
#if defined(__GNUC__)
#define ICE_LAW_INLINE inline __attribute__((always_inline))
#define ICE_NOINLINE __attribute__((noinline))
#else
#define ICE_LAW_INLINE inline
#define ICE_NOINLINE
#endif

namespace IceLattice {
// f(std::true_type or std::false_type, ...) for run-time flags, in their order: a
// force law's switches become compile-time constants, one bond loop per combination
template <class F> void with_flags(F &&f)
{
  f();
}
template <class F, class... Flags> void with_flags(F &&f, bool first, Flags... rest)
{
  if (first) with_flags([&](auto... b) { f(std::true_type{}, b...); }, rest...);
  else with_flags([&](auto... b) { f(std::false_type{}, b...); }, rest...);
}

// a bond type's constants c (with members k and ft) times the bond's factors of k and
// Ft from fix ice/field, where there is one (FIELD)
template <bool FIELD, class Coeff>
ICE_LAW_INLINE Coeff with_factors(Coeff c, int n, const double *k_factor, const double *ft_factor)
{
  if (FIELD) {
    c.k *= k_factor[n];
    c.ft *= ft_factor[n];
  }
  return c;
}
}    // namespace IceLattice

namespace LAMMPS_NS {

// What the IceLattice bond styles share: the bond loop, the per-bond store, the
// hand-over to contacts, the checks of each neighbour-list build, the critical time
// step, the bond_style keywords, the per-type coefficients (bond_coeff, restart, data
// file, extract()) and the per-bond values, both as the style declares them. A bond
// style adds its force law, a class with
//   static constexpr bool VELOCITY;    // the law needs dr/dt and the velocities
//   static constexpr bool CENTRAL;     // a force along the bond, or a force vector
//   // CENTRAL: the force along the bond (tension positive)
//   double force(const IceLattice::BondView &b, double &energy) const;
//   // not CENTRAL: the force on atom i1 (the force on i2 is its opposite)
//   void force(const IceLattice::BondView &b, double f1[3], double &energy) const;
// giving the energy stored in the bond and breaking it (store->set(n, STATUS,
// BROKEN)) by its rule; and calls bond_loop(law) from compute_bonds().
class IceBondBase : public Bond {
 public:
  // own_values: the names of the values the style keeps per bond (after R0 and STATUS,
  // from FixIceBondState::OWN on, in this order)
  IceBondBase(class LAMMPS *, const char *style, const std::vector<std::string> &own_values = {});
  ~IceBondBase() override;
  void init_style() override;
  void settings(int, char **) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void compute(int, int) final;    // the style's compute_bonds() after LAMMPS's bookkeeping
  // the force on bond i-j now (the style's single_force()), for compute bond/local
  double single(int type, double rsq, int i, int j, double &fforce) final;
  void coeff(int, char **) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  void *extract(const char *, int &) override;
  double equilibrium_distance(int) override { return 0.0; }


 protected:
  const char *style_name;    // for messages
  std::vector<std::string> own_values;    // the style's values per bond
  int nvalues_needed;        // values per bond this style keeps in the store
  // the per-bond factors of fix ice/field that the style's law applies (FACTOR_FT,
  // FACTOR_K), set by the style's constructor
  bool applies_factor[2] = {true, true};
  FixIceBondState *store;
  bool tally_energy() const { return store->energy_tally_requested(); }
  FixIceHandover *handover;    // while a pair ice/contact exists, else nullptr
  // the per-atom quantities kept from the bond forces (IceLattice::AtomQuantity), while
  // a style or compute has asked for one, else nullptr (looked up in each compute())
  FixIceAtomValues *atom_values = nullptr;
  // an intact element stretched or compressed by more than 10 r0 means the run blew
  // up (set by ice/brittle; a visco-elastic element may creep that far)
  bool check_stretch;
  bool stretch_has_creep = false;    // the style's first own value is a viscous elongation
  bool initialized = false;    // this style has taken its store at an init
  bool needs_ghost_velocity;   // set by the style's init_style() before calling ours
  bigint laststep;             // the step of the last force computation (-1: none yet)
  double lastdt;               // and the time step it advanced the state by
  double handover_factor;      // bond_style keyword handover
  IceLattice::BrokenTypes broken_types;    // bond_style keyword broken type N
  IceLattice::MissingPartner missing;      // a bond whose partner check_bonds did not find

  // the style's force computation: builds its law and calls bond_loop(law)
  virtual void compute_bonds() = 0;
  // some bond type that bond_coeff has set has a coefficient > 0 in this column
  bool any_positive(const double *column) const;

  // the bond loop, once for every law: geometry, the law's force, the hand-over of
  // broken bonds that carry no force, the force on both atoms, energy and virial
  template <class Law> void bond_loop(const Law &law);

  // further bond_style keywords of one style: reset them to their defaults;
  // parse one (return false for a keyword the style does not know)
  virtual void reset_keywords() {}
  virtual bool parse_keyword(const char * /*name*/, const char * /*value*/) { return false; }
  virtual const char *allowed_keywords() const { return "handover F"; }

  // a force computation for a new step advances the state by dt; a second one for
  // the same step (the setup of a following run, or after read_restart) repeats it
  // from the same start; the first ever advances by 0. Returns the time step.
  double step_dt(bool &newstep);
  void write_step(FILE *fp);
  void read_step(FILE *fp);

  // The style's coefficients per bond type, in the order of `bond_coeff T c1 c2 ...`,
  // the first the spring constant k. name: in messages, and for extract() (fix adapt);
  // values: the style's member that points at them (index 1..nbondtypes).
  struct CoeffSpec {
    const char *name;
    double **values;
    IceLattice::ArgParser::Range range;
    bool inf_allowed;
  };
  void declare_coeffs(const std::vector<CoeffSpec> &specs);    // in the style's constructor
  // a style's test of the values of one bond_coeff command (arg: its arguments)
  virtual void check_coeff(const double * /*values*/, char ** /*arg*/) {}
  // restart: a style's own settings, written after the base's, before the coefficients
  virtual void write_style_settings(FILE *) {}
  virtual void read_style_settings(FILE *) {}
  double stiffness(int type) const { return (setflag && setflag[type]) ? (*coeff_specs[0].values)[type] : 0.0; }

  double *bond_values(int i, int j) const;    // the stored values of bond i-j, or nullptr
  // single(): the force (tension positive) and the stored energy of a bond of this type
  // at length r, opening at dr/dt = rdot, with the stored values s; never changes them
  virtual double single_force(int type, double r, double rdot, const double *s, double &energy) const = 0;
  // a broken bond with the stored values s failed in shear or crushing (compute ice/cracks [5])
  virtual bool failed_in_shear(const double * /*s*/) const { return false; }
  // the bond's factor of Ft or k (FACTOR_FT, FACTOR_K; fix ice/field), 1 without one
  double bond_factor(const double *values, int which) const { return store->factor(values, which); }
  void make_store();
  void check_bonds();    // at each neighbour-list build
  void report_time_step();
  void check_type_range(const char *typestr, int &ilo, int &ihi);
  // energy and virial of a force vector f1 on atom i1 (-f1 on i2), del = x1 - x2
  void ev_tally_vector(int i1, int i2, int nlocal, int newton_bond, double ebond, const double *f1,
                       const double *del);

 private:
  // the checks of init_style(), in its order
  void check_atom_style();
  void check_not_hybrid();
  void check_ghost_velocity();
  Pair *find_contacts();
  void ignore_lost_broken_bonds(Pair *contact);
  void refuse_minimize_with_breaking();
  void take_store();
  void connect_handover(Pair *contact);

  std::vector<CoeffSpec> coeff_specs;
  std::vector<double *> coeff_arrays;    // owned here; the style's members point at them
  std::string allowed() const { return std::string(allowed_keywords()) + ", broken type N"; }
  void allocate();
  template <class Law, bool EVFLAG, bool NEWTON_BOND, bool HANDOVER, bool QUANTITIES>
  void bond_loop_for(const Law &law);
  template <class Law> void bond_loop_with_quantities(const Law &law);
  std::vector<int> forceless_bonds;    // bond-list entries that carried no force in this loop
  // offer those bond-list entries to fix ice/handover, at their current length
  void hand_over(const int *entries, int count);
};

template <class Law> void IceBondBase::bond_loop(const Law &law)
{
  // one loop per combination: with a pair ice/contact (the hand-over check) or
  // without, energy/virial or not, newton_bond on or off; with per-atom quantities,
  // the same loops out of line (inlined here too, they made GCC compile the loops
  // without them 5 % slower: 4 more instructions per bond, by callgrind)
  if (atom_values)
    bond_loop_with_quantities(law);
  else
    IceLattice::with_flags(
        [&](auto ev, auto newton, auto to_contacts) {
          bond_loop_for<Law, decltype(ev)::value, decltype(newton)::value, decltype(to_contacts)::value, false>(law);
        },
        evflag != 0, force->newton_bond != 0, handover != nullptr);
  // the law's own values of this step go back to the store's blocks when needed
  if (store->extra_per_bond() > 0) store->values_changed();
  // after the step's forces: ice/viscoelastic's viscous elongation is that of this step
  if (neighbor->ago == 0) check_bonds();
}

template <class Law> ICE_NOINLINE void IceBondBase::bond_loop_with_quantities(const Law &law)
{
  IceLattice::with_flags(
      [&](auto ev, auto newton, auto to_contacts) {
        bond_loop_for<Law, decltype(ev)::value, decltype(newton)::value, decltype(to_contacts)::value, true>(law);
      },
      evflag != 0, force->newton_bond != 0, handover != nullptr);
}

template <class Law, bool EVFLAG, bool NEWTON_BOND, bool HANDOVER, bool QUANTITIES>
void IceBondBase::bond_loop_for(const Law &law)
{
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  // LAMMPS allocates its per-atom and bond-list arrays contiguously: x[i][d] == xx[3*i+d]
  const double *__restrict const xx = atom->x[0];
  const double *__restrict const vv = atom->v[0];
  double *__restrict const ff = atom->f[0];
  const int *__restrict const bondlist = neighbor->bondlist[0];

  if (HANDOVER && static_cast<int>(forceless_bonds.size()) < nbondlist) forceless_bonds.resize(nbondlist);
  int *const forceless = forceless_bonds.data();
  int nforceless = 0;

  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[3 * n];
    const int i2 = bondlist[3 * n + 1];
    const int type = bondlist[3 * n + 2];
    if (type <= 0) continue;    // bond turned off by another command

    const double *const x1 = xx + 3 * i1;
    const double *const x2 = xx + 3 * i2;
    const double delx = x1[0] - x2[0];
    const double dely = x1[1] - x2[1];
    const double delz = x1[2] - x2[2];
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double r = sqrt(rsq);
    // 1/r as r/r^2: the division runs beside the square root, not after it;
    // coincident nodes (closer than 1e-150): no direction, no force
    const double rinv = (rsq > 1e-300) ? r * (1.0 / rsq) : 0.0;
    const double *v1 = nullptr, *v2 = nullptr;
    double rdot = 0.0;    // dr/dt = (x1 - x2).(v1 - v2) / r
    if (Law::VELOCITY) {
      v1 = vv + 3 * i1;
      v2 = vv + 3 * i2;
      rdot = rinv * (delx * (v1[0] - v2[0]) + dely * (v1[1] - v2[1]) + delz * (v1[2] - v2[2]));
    }
    const IceLattice::BondView b{n, type, i1, i2, {delx, dely, delz}, r, rinv, rdot, v1, v2};

    double energy = 0.0;
    if constexpr (Law::CENTRAL) {
      const double fs = law.force(b, energy);    // tension positive
      // a bond that carries no force may be a broken one whose atoms are far apart:
      // noted here, handed over after the loop (HANDOVER: only with a pair
      // ice/contact; a call in the loop, or its pointers held in registers for every
      // bond, slowed ice/brittle in bench/run_bond_bench.py by 6-10 %)
      if (HANDOVER && fs == 0.0) forceless[nforceless++] = n;
      // tension pulls the atoms together: f1 = -fs (x1 - x2) / r = -f2
      const double fbond = fs * rinv;
      if (NEWTON_BOND || i1 < nlocal) {
        double *const fa = ff + 3 * i1;
        fa[0] -= delx * fbond;
        fa[1] -= dely * fbond;
        fa[2] -= delz * fbond;
      }
      if (NEWTON_BOND || i2 < nlocal) {
        double *const fb = ff + 3 * i2;
        fb[0] += delx * fbond;
        fb[1] += dely * fbond;
        fb[2] += delz * fbond;
      }
      if (EVFLAG) ev_tally(i1, i2, nlocal, NEWTON_BOND, energy, -fbond, delx, dely, delz);
      if (QUANTITIES) {
        const double f1[3] = {-delx * fbond, -dely * fbond, -delz * fbond};
        atom_values->tally(b, store->r0_list()[n], f1, NEWTON_BOND || i1 < nlocal, NEWTON_BOND || i2 < nlocal);
      }
    } else {
      double f1[3];    // the force on atom i1, -f1 on atom i2
      law.force(b, f1, energy);
      if (HANDOVER && f1[0] == 0.0 && f1[1] == 0.0 && f1[2] == 0.0) forceless[nforceless++] = n;
      if (NEWTON_BOND || i1 < nlocal) {
        double *const fa = ff + 3 * i1;
        fa[0] += f1[0];
        fa[1] += f1[1];
        fa[2] += f1[2];
      }
      if (NEWTON_BOND || i2 < nlocal) {
        double *const fb = ff + 3 * i2;
        fb[0] -= f1[0];
        fb[1] -= f1[1];
        fb[2] -= f1[2];
      }
      if (EVFLAG) ev_tally_vector(i1, i2, nlocal, NEWTON_BOND, energy, f1, b.del);
      if (QUANTITIES)
        atom_values->tally(b, store->r0_list()[n], f1, NEWTON_BOND || i1 < nlocal, NEWTON_BOND || i2 < nlocal);
    }
  }
  if (HANDOVER) hand_over(forceless, nforceless);
}

}    // namespace LAMMPS_NS

#endif
