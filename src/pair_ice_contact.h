/* -*- c++ -*- ----------------------------------------------------------
   IceLattice - lattice models of ice failure for LAMMPS
   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(ice/contact,PairIceContact);
// clang-format on
#else

#ifndef LMP_PAIR_ICE_CONTACT_H
#define LMP_PAIR_ICE_CONTACT_H

#include "ice_contact.h"
#include "pair.h"

namespace LAMMPS_NS {

class PairIceContact : public Pair {
 public:
  PairIceContact(class LAMMPS *);
  ~PairIceContact() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void check_time_step();
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;

  double single(int, int, int, int, double, double, double, double &) override;
  void reset_dt() override;

  // coefficients of one pair of atom types
  struct Contact {
    IceLattice::ContactCoeff law;
    double d = 0.0;      // contact distance, sum of the two radii
    double dsq = 0.0;    // d^2
  };

 protected:
  Contact **contact;          // [itype][jtype]
  double dt;
  double dissipated[2];       // this rank: [0] normal dashpot, [1] friction slip (J)
  class FixNeighHistory *fix_history;
  std::string history_id;     // ID of the FixNeighHistory (the tangential springs)

  void allocate();
  double *find_history(int, int, double &sign);
};

}    // namespace LAMMPS_NS

#endif
#endif
