/* demcontact LAMMPS plugin: pair style demcontact and its contact-history fix.
 *
 * SPDX-License-Identifier: GPL-2.0-or-later
 *
 * Written against the public headers of LAMMPS 22 Jul 2025 (update 4) as
 * installed by `pip install "lammps[mpi]==2025.7.22.4.0"`. The pair style
 * computes every contact with the demcontact kernel (include/demcontact.h);
 * the per-contact history lives in FixDemcontactHistory, per atom.
 */
#ifndef DEMCONTACT_LAMMPS_PLUGIN_H
#define DEMCONTACT_LAMMPS_PLUGIN_H

#include "fix.h"
#include "pair.h"

#include <string>
#include <vector>

extern "C" {
#include "demcontact.h"
}

namespace LAMMPS_NS {

/* Values stored per contact and atom: the partner's tag and the kernel's
 * dc_history (tangential 3, rolling 3, normal 2, twisting 1, contact
 * radius 1), all of it. */
constexpr int DCP_HIST = static_cast<int>(sizeof(dc_history) / sizeof(double));
static_assert(sizeof(dc_history) == DCP_HIST * sizeof(double),
              "dc_history is a whole number of doubles");
constexpr int DCP_SLOT = 1 + DCP_HIST;

/* Per-atom contact history: for each owned atom, up to `maxpartners`
 * partners (tag and history in the canonical frame: the atom with the lower
 * tag is the kernel's `i`). Row layout: [count, slot 0, slot 1, ...]. The
 * rows travel with their atoms (sorting, migration, restart); ghosts carry
 * none (newton pair off: every pair is computed on each rank owning one of
 * its atoms, each rank updates the rows of its own atoms). */
class FixDemcontactHistory : public Fix {
 public:
  FixDemcontactHistory(class LAMMPS *, int, char **);
  ~FixDemcontactHistory() override;
  int setmask() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

  int maxpartners;
  int rowlen;    // 1 + maxpartners * DCP_SLOT
  double **rows; // [nmax][rowlen]
};

/* One type pair's parameters, in `pair_style granular` terms. */
struct DcpCoeff {
  // normal: 0 hooke, 1 hertz, 2 hertz/material, 3 thornton_ning (kernel)
  int normal = -1;
  double kn = 0, damp = 0, emod = 0, poisson = 0;
  double yield_pressure = 0, max_plastic = 0;    // thornton_ning
  bool damping_given = false;
  // damping: 0 viscoelastic (LAMMPS's default), 1 velocity, 2 mass_velocity,
  // 3 tsuji, 4 coeff_restitution
  int damping = 0;
  // tangential: 1 linear_history, 2 mindlin (every mindlin variant; the
  // variant is kept in `mindlin_variant` for the record)
  int tangential = 0;
  int mindlin_variant = 0;
  double kt = 0, xt = 0, mu = 0;
  bool kt_from_material = false;
  // rolling: 0 none, 1 sds, 2 epsd (kernel), 3 constant_torque (kernel)
  int rolling = 0;
  double kr = 0, gr = 0, mur = 0;
  double r_kn = 0, r_zeta = 0, r_kappa = 0, r_rate = 0;    // epsd, constant_torque
  int r_dimensionless = 0;
  bool limit_damping = false;
  // derived
  double estar = 0, gstar = 0; // effective moduli of the pair (Pa)
  bool dynamic = false;        // damping fractions change per contact
};

class PairDemcontact : public Pair {
 public:
  PairDemcontact(class LAMMPS *);
  ~PairDemcontact() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;

 protected:
  void allocate();
  int parse_coeff(int, char **, DcpCoeff &);
  void mix(int, int);
  double fractions(const DcpCoeff &, double meff, double reff, double delta, double &zn,
                   double &zt, double &zr) const;
  void setup_quirks(const DcpCoeff &, double eta, const dc_contact &, const dc_history &,
                    dc_forces &) const;
  void fill_spec(const DcpCoeff &, double zn, double zt, double zr, dc_model_spec &) const;
  void prepare(const DcpCoeff &, double zn, double zt, double zr, dc_model &, int itype,
               int jtype) const;
  void contact_of(int p, int q, double reff_meff[2], dc_contact &c) const;

  double cut_global;
  double maxrad;
  std::vector<DcpCoeff> coeffs; // (ntypes+1)^2
  std::vector<dc_model> models; // (ntypes+1)^2, static models
  FixDemcontactHistory *fix_history;
  std::vector<double> next; // scratch rows for the new history
  int maxpartners;
  int ntypes1 = 0;
  DcpCoeff &cf(int i, int j) { return coeffs[i * ntypes1 + j]; }
};

}    // namespace LAMMPS_NS

#endif
