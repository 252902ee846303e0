/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_ICE_BOND_BASE_H
#define LMP_ICE_BOND_BASE_H

#include "bond.h"

namespace LAMMPS_NS {

class FixIceBondState;

// What the IceLattice bond styles share: the per-bond state fix, the parsing of
// coefficients, and the lookup of one bond's state for single().
class IceBondBase : public Bond {
 public:
  IceBondBase(class LAMMPS *);
  ~IceBondBase() override;
  void init_style() override;
  void settings(int, char **) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double equilibrium_distance(int) override { return 0.0; }

  // ID of the fix that holds the per-bond state of all IceLattice bond styles
  static constexpr const char *STATE_FIX_ID = "ICE_BOND_STATE";
  // values per bond: r0 and status (ice/brittle), then delta_v, delta_v_old,
  // rate_w, rate_w_old (ice/viscoelastic)
  static constexpr int NVALUES_BRITTLE = 2;
  static constexpr int NVALUES = 6;

  FixIceBondState *state;
  // the per-bond state fix of this LAMMPS instance, or nullptr before the first run
  static FixIceBondState *find_state(class Modify *modify);
  int tally_energy;    // 1: tally dissipated energy (set by compute ice/energy)

 protected:
  const char *style_name;    // for error messages
  int nvalues_needed;        // values per bond this style keeps (NVALUES_BRITTLE or NVALUES)
  bool needs_ghost_velocity;    // set by the style's init_style() before calling ours
  bigint laststep;              // the step of the last force computation (-1: none yet)
  double lastdt;                // and the time step it advanced the state by
  double handover_factor;       // bond_style keyword handover: a broken bond's atoms this
                                // many r0 apart (and beyond contact) go to pair ice/contact

  // further bond_style keywords of one style: reset them to their defaults;
  // parse one (return false for a keyword the style does not know)
  virtual void reset_keywords() {}
  virtual bool parse_keyword(const char * /*name*/, const char * /*value*/) { return false; }
  virtual const char *allowed_keywords() const { return "handover F"; }

  // a force computation for a new step advances the state by dt; a second one
  // for the same step (the setup of a following run, or after read_restart)
  // repeats it from the same start. The first ever advances by 0 (the state at
  // the start of the first run). Returns the time step to advance by.
  double step_dt(bool &newstep);
  void write_step(FILE *fp);
  void read_step(FILE *fp);

  double *bond_state(int i, int j) const;    // state of the bond i-j, or nullptr
  virtual double stiffness(int type) const = 0;    // spring constant of a bond type
  void report_time_step();
  void check_type_range(const char *typestr, int &ilo, int &ihi);
  double parse_nonneg(const char *what, const char *arg);
  double parse_positive(const char *what, const char *arg);
  double parse_strength(const char *arg);
  void bad_count(int narg, int nwant, const char *form);
};

}    // namespace LAMMPS_NS

#endif
