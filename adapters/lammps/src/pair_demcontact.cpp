/* SPDX-License-Identifier: GPL-2.0-or-later
 *
 * pair_style demcontact: granular contacts computed by the demcontact
 * kernel, with the sub-model keywords and argument order of
 * `pair_style granular` (LAMMPS manual, pair_granular) where the kernel has
 * the law.
 *
 * The contact is built here with LAMMPS's conventions (documented in the
 * manual page of pair_style granular): normal from j to i, contact-point
 * velocity with the full radii, torque arm R - delta/2, effective mass and
 * radius of the pair. The kernel then computes the laws (dc_model_evaluate).
 */
#include "demcontact_plugin.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static constexpr double DCP_PI = 3.14159265358979323846;

/* Tsuji's alpha(e) as the pair_granular manual page states it (a
 * polynomial fit of Tsuji et al. 1992). */
static double tsuji_alpha(double e)
{
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * e * e * e + 27.467 * e * e * e * e -
      18.022 * e * e * e * e * e + 4.8218 * e * e * e * e * e * e;
}

static const char *field_name(uint32_t f)
{
  switch (f) {
    case DC_FIELD_LINEAR_NORMAL_STIFFNESS: return "kn (hooke)";
    case DC_FIELD_LINEAR_NORMAL_DAMPING_FRACTION:
      return "damp (hooke): the damping fraction it gives must be in [0, 1)";
    case DC_FIELD_COULOMB_SPRING_STIFFNESS: return "kt (linear_history)";
    case DC_FIELD_COULOMB_SPRING_FRICTION: return "mu (linear_history)";
    case DC_FIELD_COULOMB_SPRING_DAMPING_FRACTION:
      return "xgammat (linear_history): the tangential damping fraction it gives must be in "
             "[0, 1)";
    case DC_FIELD_HERTZ_EFFECTIVE_MODULUS: return "kn or E (hertz, hertz/material)";
    case DC_FIELD_HERTZ_DAMPING_PARAMETER: return "damp (hertz, hertz/material)";
    case DC_FIELD_MINDLIN_EFFECTIVE_SHEAR_MODULUS: return "kt (mindlin)";
    case DC_FIELD_MINDLIN_FRICTION: return "mu (mindlin)";
    case DC_FIELD_MINDLIN_DAMPING_FRACTION:
      return "xgammat (mindlin): the tangential damping fraction it gives must be in [0, 1)";
    case DC_FIELD_THORNTON_NING_EFFECTIVE_MODULUS: return "Estar (thornton_ning)";
    case DC_FIELD_THORNTON_NING_YIELD_PRESSURE: return "yield_pressure (thornton_ning)";
    case DC_FIELD_THORNTON_NING_MAX_PLASTIC_OVERLAP: return "max_plastic_overlap (thornton_ning)";
    case DC_FIELD_CONSTANT_TORQUE_ROLLING_FRICTION: return "mur (rolling constant_torque)";
    case DC_FIELD_CONSTANT_TORQUE_DIMENSIONLESS: return "dimensionless (rolling constant_torque)";
    case DC_FIELD_CONSTANT_TORQUE_REGULARISATION_RATE: return "rate (rolling constant_torque)";
    case DC_FIELD_CONSTANT_TORQUE_INERTIA_FACTOR:
      return "inertia_factor (rolling constant_torque; rate and inertia_factor not both 0)";
    case DC_FIELD_EPSD_INERTIA_FACTOR: return "inertia_factor (rolling epsd)";
    case DC_FIELD_EPSD_ROLLING_FRICTION: return "mur (rolling sds, epsd)";
    case DC_FIELD_EPSD_NORMAL_STIFFNESS: return "kr (rolling sds), kn (rolling epsd)";
    case DC_FIELD_EPSD_DAMPING_FRACTION:
      return "gammar (rolling sds: the rolling damping fraction it gives), damping_fraction "
             "(rolling epsd); must be in [0, 1)";
    default: return "(no single field)";
  }
}

PairDemcontact::PairDemcontact(LAMMPS *lmp) :
    Pair(lmp), cut_global(0.0), maxrad(0.0), fix_history(nullptr), maxpartners(32)
{
  single_enable = 1;
  single_extra = 4;
  svector = new double[4];
  restartinfo = 0;
  no_virial_fdotr_compute = 1;
  finitecutflag = 1;
}

PairDemcontact::~PairDemcontact()
{
  delete[] svector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  if (fix_history && modify->get_fix_by_id("DEMCONTACT_HISTORY"))
    modify->delete_fix("DEMCONTACT_HISTORY");
}

void PairDemcontact::allocate()
{
  allocated = 1;
  int n = atom->ntypes + 1;
  ntypes1 = n;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  coeffs.assign(static_cast<size_t>(n) * n, DcpCoeff());
  models.assign(static_cast<size_t>(n) * n, dc_model());
}

/* pair_style demcontact [cutoff C] [maxpartners N] */
void PairDemcontact::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "cutoff") == 0 && iarg + 1 < narg) {
      cut_global = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (cut_global <= 0.0) error->all(FLERR, "pair_style demcontact: cutoff must be > 0");
      iarg += 2;
    } else if (strcmp(arg[iarg], "maxpartners") == 0 && iarg + 1 < narg) {
      maxpartners = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (maxpartners < 1) error->all(FLERR, "pair_style demcontact: maxpartners must be >= 1");
      iarg += 2;
    } else
      error->all(FLERR, "pair_style demcontact: unknown or incomplete keyword '{}'", arg[iarg]);
  }
}

int PairDemcontact::parse_coeff(int narg, char **arg, DcpCoeff &c)
{
  auto num = [&](int k) -> double {
    if (k >= narg) error->all(FLERR, "pair_coeff demcontact: missing argument after '{}'",
                              arg[k - 1]);
    return utils::numeric(FLERR, arg[k], false, lmp);
  };
  int iarg = 2;
  while (iarg < narg) {
    std::string w = arg[iarg];
    if (w == "hooke" || w == "hertz") {
      c.normal = (w == "hooke") ? 0 : 1;
      c.kn = num(iarg + 1);
      c.damp = num(iarg + 2);
      if (c.kn <= 0.0) error->all(FLERR, "pair_coeff demcontact: {} kn must be > 0", w);
      if (c.damp < 0.0) error->all(FLERR, "pair_coeff demcontact: {} damp must be >= 0", w);
      iarg += 3;
    } else if (w == "hertz/material") {
      c.normal = 2;
      c.emod = num(iarg + 1);
      c.damp = num(iarg + 2);
      c.poisson = num(iarg + 3);
      if (c.emod <= 0.0) error->all(FLERR, "pair_coeff demcontact: hertz/material E must be > 0");
      if (c.damp < 0.0)
        error->all(FLERR, "pair_coeff demcontact: hertz/material damp must be >= 0");
      if (c.poisson <= -1.0 || c.poisson > 0.5)
        error->all(FLERR, "pair_coeff demcontact: hertz/material poisson must be in (-1, 0.5]");
      iarg += 4;
    } else if (w == "thornton_ning") {
      // the kernel's Thornton-Ning law: thornton_ning Estar yield_pressure max_plastic_overlap
      c.normal = 3;
      c.emod = num(iarg + 1);
      c.yield_pressure = num(iarg + 2);
      c.max_plastic = num(iarg + 3);
      if (c.emod <= 0.0) error->all(FLERR, "pair_coeff demcontact: thornton_ning Estar must be > 0");
      if (c.yield_pressure <= 0.0)
        error->all(FLERR, "pair_coeff demcontact: thornton_ning yield_pressure must be > 0");
      if (c.max_plastic < 0.0)
        error->all(FLERR, "pair_coeff demcontact: thornton_ning max_plastic_overlap must be >= 0 "
                          "(0: unlimited)");
      iarg += 4;
    } else if (w == "damping") {
      if (iarg + 1 >= narg) error->all(FLERR, "pair_coeff demcontact: damping needs a model");
      c.damping_given = true;
      std::string d = arg[iarg + 1];
      if (d == "viscoelastic") c.damping = 0;
      else if (d == "velocity") c.damping = 1;
      else if (d == "mass_velocity") c.damping = 2;
      else if (d == "tsuji") c.damping = 3;
      else if (d == "coeff_restitution") c.damping = 4;
      else error->all(FLERR, "pair_coeff demcontact: damping model '{}' is not supported", d);
      iarg += 2;
    } else if (w == "tangential") {
      if (iarg + 1 >= narg) error->all(FLERR, "pair_coeff demcontact: tangential needs a model");
      std::string t = arg[iarg + 1];
      if (t == "linear_history") {
        c.tangential = 1;
        c.kt = num(iarg + 2);
      } else if (t == "mindlin" || t == "mindlin/force" || t == "mindlin_rescale" ||
                 t == "mindlin_rescale/force") {
        c.tangential = 2;
        c.mindlin_variant = (t == "mindlin") ? 0 : (t == "mindlin/force") ? 1
            : (t == "mindlin_rescale") ? 2 : 3;
        if (iarg + 2 >= narg) error->all(FLERR, "pair_coeff demcontact: {} needs kt", t);
        if (strcmp(arg[iarg + 2], "NULL") == 0) c.kt_from_material = true;
        else c.kt = num(iarg + 2);
      } else
        error->all(FLERR, "pair_coeff demcontact: tangential model '{}' is not supported", t);
      c.xt = num(iarg + 3);
      c.mu = num(iarg + 4);
      if (!c.kt_from_material && c.kt <= 0.0)
        error->all(FLERR, "pair_coeff demcontact: tangential {} kt must be > 0", t);
      if (c.xt < 0.0) error->all(FLERR, "pair_coeff demcontact: xgammat must be >= 0");
      if (c.mu < 0.0) error->all(FLERR, "pair_coeff demcontact: mu must be >= 0");
      iarg += 5;
    } else if (w == "rolling") {
      if (iarg + 1 >= narg) error->all(FLERR, "pair_coeff demcontact: rolling needs a model");
      std::string r = arg[iarg + 1];
      if (r == "none") {
        c.rolling = 0;
        iarg += 2;
      } else if (r == "sds") {
        c.rolling = 1;
        c.kr = num(iarg + 2);
        c.gr = num(iarg + 3);
        c.mur = num(iarg + 4);
        if (c.kr <= 0.0) error->all(FLERR, "pair_coeff demcontact: rolling sds kr must be > 0");
        if (c.gr < 0.0) error->all(FLERR, "pair_coeff demcontact: rolling sds gammar must be >= 0");
        if (c.mur < 0.0) error->all(FLERR, "pair_coeff demcontact: rolling sds mur must be >= 0");
        iarg += 5;
      } else if (r == "epsd") {
        // the kernel's EPSD law: rolling epsd mur kn damping_fraction inertia_factor
        c.rolling = 2;
        c.mur = num(iarg + 2);
        c.r_kn = num(iarg + 3);
        c.r_zeta = num(iarg + 4);
        c.r_kappa = num(iarg + 5);
        iarg += 6;
      } else if (r == "constant_torque") {
        // the kernel's constant-torque law:
        // rolling constant_torque mur dimensionless(0|1) rate inertia_factor
        c.rolling = 3;
        c.mur = num(iarg + 2);
        c.r_dimensionless = utils::inumeric(FLERR, arg[iarg + 3], false, lmp);
        c.r_rate = num(iarg + 4);
        c.r_kappa = num(iarg + 5);
        iarg += 6;
      } else
        error->all(FLERR, "pair_coeff demcontact: rolling model '{}' is not supported", r);
    } else if (w == "limit_damping") {
      c.limit_damping = true;
      iarg += 1;
    } else
      error->all(FLERR, "pair_coeff demcontact: keyword '{}' is not supported", w);
  }
  if (c.normal < 0)
    error->all(FLERR, "pair_coeff demcontact: a normal model (hooke, hertz, hertz/material) is "
                      "required");
  if (c.tangential == 0)
    error->all(FLERR, "pair_coeff demcontact: a tangential model (tangential linear_history or "
                      "mindlin...) is required");
  if (c.kt_from_material && c.normal != 2)
    error->all(FLERR, "pair_coeff demcontact: mindlin kt NULL needs hertz/material");
  if (c.normal == 3 && c.damping_given)
    error->all(FLERR, "pair_coeff demcontact: thornton_ning is undamped (its plastic work is the "
                      "dissipation); 'damping' does not apply to it");
  return iarg;
}

void PairDemcontact::coeff(int narg, char **arg)
{
  if (narg < 3) error->all(FLERR, "Incorrect args for pair coefficients");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  DcpCoeff c;
  parse_coeff(narg, arg, c);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = (jlo > i ? jlo : i); j <= jhi; j++) {
      cf(i, j) = c;
      cf(j, i) = c;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

/* Mixing of an unset I != J entry from I I and J J, as pair_style granular:
 * geometric means of the coefficients, the material moduli combined. */
void PairDemcontact::mix(int i, int j)
{
  const DcpCoeff &a = cf(i, i), &b = cf(j, j);
  if (a.normal != b.normal || a.tangential != b.tangential || a.rolling != b.rolling ||
      a.damping != b.damping || a.limit_damping != b.limit_damping)
    error->all(FLERR, "pair demcontact: types {} and {} use different sub-models; give "
                      "pair_coeff {} {} explicitly", i, j, i, j);
  DcpCoeff c = a;
  auto g = [](double x, double y) { return std::sqrt(x * y); };
  c.kn = g(a.kn, b.kn);
  c.damp = g(a.damp, b.damp);
  c.kt = g(a.kt, b.kt);
  c.xt = g(a.xt, b.xt);
  c.mu = g(a.mu, b.mu);
  c.kr = g(a.kr, b.kr);
  c.gr = g(a.gr, b.gr);
  c.mur = g(a.mur, b.mur);
  c.emod = g(a.emod, b.emod);    // thornton_ning (hertz/material mixes in init_one)
  c.yield_pressure = g(a.yield_pressure, b.yield_pressure);
  c.max_plastic = g(a.max_plastic, b.max_plastic);
  c.r_kn = g(a.r_kn, b.r_kn);
  c.r_zeta = g(a.r_zeta, b.r_zeta);
  c.r_kappa = g(a.r_kappa, b.r_kappa);
  c.r_rate = g(a.r_rate, b.r_rate);
  if (a.r_dimensionless != b.r_dimensionless || (a.max_plastic == 0.0) != (b.max_plastic == 0.0))
    error->all(FLERR, "pair demcontact: types {} and {} cannot be mixed; give pair_coeff {} {}",
               i, j, i, j);
  cf(i, j) = c;
  cf(j, i) = c;
}

void PairDemcontact::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "pair demcontact requires atom attributes radius, rmass, omega, torque "
                      "(atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "pair demcontact requires ghost atoms to store velocity "
                      "(comm_modify vel yes)");
  if (force->newton_pair != 0)
    error->all(FLERR, "pair demcontact supports newton pair off only (newton off, or newton on "
                      "off)");

  neighbor->add_request(this, NeighConst::REQ_SIZE);

  auto *f = modify->get_fix_by_id("DEMCONTACT_HISTORY");
  if (!f)
    f = modify->add_fix("DEMCONTACT_HISTORY all demcontact/history " +
                        std::to_string(maxpartners), 0);
  fix_history = dynamic_cast<FixDemcontactHistory *>(f);
  if (!fix_history) error->all(FLERR, "pair demcontact: fix DEMCONTACT_HISTORY has another style");

  // largest radius: atoms present, and what fix pour will insert
  double local = 0.0;
  for (int i = 0; i < atom->nlocal; i++) local = std::fmax(local, atom->radius[i]);
  MPI_Allreduce(&local, &maxrad, 1, MPI_DOUBLE, MPI_MAX, world);
  // fix pour answers extract("radius", type) with the largest radius it
  // inserts for that atom type (its argument is the type, on input)
  for (auto *fp : modify->get_fix_by_style("^pour")) {
    for (int t = 1; t <= atom->ntypes; t++) {
      int itype = t;
      auto *r = static_cast<double *>(fp->extract("radius", itype));
      if (r) maxrad = std::fmax(maxrad, *r);
    }
  }
}

/* Damping fractions the kernel needs so that its dashpots equal LAMMPS's
 * (pair_granular manual: eta_n of each damping model, eta_t = xgammat eta_n,
 * rolling gamma_roll): the kernel's dashpots are fractions of critical,
 * c = 2 zeta sqrt(m* k), with k the linear stiffness, Hertz's local
 * stiffness 2 E* a, the Mindlin stiffness 8 G* a, the rolling stiffness. */
double PairDemcontact::fractions(const DcpCoeff &c, double meff, double reff, double delta,
                                 double &zn, double &zt, double &zr) const
{
  double a = std::sqrt(reff * delta);
  double kpair = (c.normal == 2) ? 4.0 / 3.0 * c.estar : c.kn;
  double knl = (c.normal == 0) ? kpair : kpair * a;    // F_e / delta
  double eta = 0.0;
  if (c.normal == 3) {
    zn = 0.0;
    zt = 0.0;
    zr = (c.rolling == 1) ? c.gr / (2.0 * std::sqrt(meff * c.kr)) : 0.0;
    return 0.0;
  }
  switch (c.damping) {
    case 0: eta = c.damp * a * meff; break;
    case 1: eta = c.damp; break;
    case 2: eta = c.damp * meff; break;
    case 3: eta = tsuji_alpha(c.damp) * std::sqrt(meff * knl); break;
    case 4: {
      double l = std::log(c.damp);
      if (c.normal == 0) {
        eta = (l == 0.0) ? 0.0 : std::sqrt(4.0 * meff * kpair / (1.0 + (DCP_PI / l) * (DCP_PI / l)));
      } else {
        double beta = -l / std::sqrt(l * l + DCP_PI * DCP_PI);
        eta = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(a) * std::sqrt(1.5 * kpair * meff);
      }
      break;
    }
  }
  double kn_local = (c.normal == 0) ? c.kn : 2.0 * c.estar * a;
  zn = eta / (2.0 * std::sqrt(meff * kn_local));
  double kt_local = (c.tangential == 1) ? c.kt : 8.0 * c.gstar * a;
  zt = c.xt * eta / (2.0 * std::sqrt(meff * kt_local));
  zr = (c.rolling == 1) ? c.gr / (2.0 * std::sqrt(meff * c.kr)) : 0.0;
  return eta;
}

void PairDemcontact::fill_spec(const DcpCoeff &c, double zn, double zt, double zr,
                               dc_model_spec &s) const
{
  std::memset(&s, 0, sizeof(s));
  if (c.normal == 0) {
    s.normal_law = DC_NORMAL_LINEAR;
    s.linear_normal.stiffness = c.kn;
    s.linear_normal.damping_fraction = zn;
    s.linear_normal.clamp = c.limit_damping ? 1 : 0;
  } else if (c.normal == 3) {
    s.normal_law = DC_NORMAL_THORNTON_NING;
    s.thornton_ning.effective_modulus = c.emod;
    s.thornton_ning.yield_pressure = c.yield_pressure;
    s.thornton_ning.max_plastic_overlap = c.max_plastic;
  } else {
    s.normal_law = DC_NORMAL_HERTZ;
    s.hertz.effective_modulus = c.estar;
    s.hertz.damping_form = DC_HERTZ_DAMPING_CRITICAL_FRACTION;
    s.hertz.damping_parameter = zn;
    s.hertz.clamp = c.limit_damping ? 1 : 0;
  }
  if (c.tangential == 1) {
    s.tangential_law = DC_TANGENTIAL_LINEAR_COULOMB;
    s.coulomb_spring.stiffness = c.kt;
    s.coulomb_spring.friction = c.mu;
    s.coulomb_spring.damping_fraction = zt;
  } else {
    s.tangential_law = DC_TANGENTIAL_MINDLIN;
    s.mindlin.effective_shear_modulus = c.gstar;
    s.mindlin.friction = c.mu;
    s.mindlin.damping_fraction = zt;
    s.mindlin.rescale = 1;
  }
  if (c.rolling == 1 && c.mur > 0.0) {
    // k_r = 2.25 k_n mu_r^2 R*^2 of the kernel equals LAMMPS's k_roll R*^2
    s.rolling_law = DC_ROLLING_EPSD;
    s.epsd.rolling_friction = c.mur;
    s.epsd.normal_stiffness = c.kr / (2.25 * c.mur * c.mur);
    s.epsd.damping_fraction = zr;
    s.epsd.inertia_factor = 1.0;
  } else if (c.rolling == 2) {
    s.rolling_law = DC_ROLLING_EPSD;
    s.epsd.rolling_friction = c.mur;
    s.epsd.normal_stiffness = c.r_kn;
    s.epsd.damping_fraction = c.r_zeta;
    s.epsd.inertia_factor = c.r_kappa;
  } else if (c.rolling == 3) {
    s.rolling_law = DC_ROLLING_CONSTANT_TORQUE;
    s.constant_torque.rolling_friction = c.mur;
    s.constant_torque.dimensionless = static_cast<uint32_t>(c.r_dimensionless);
    s.constant_torque.regularisation_rate = c.r_rate;
    s.constant_torque.inertia_factor = c.r_kappa;
  }
}

void PairDemcontact::prepare(const DcpCoeff &c, double zn, double zt, double zr, dc_model &m,
                             int itype, int jtype) const
{
  dc_model_spec s;
  fill_spec(c, zn, zt, zr, s);
  uint32_t bad = DC_FIELD_NONE;
  dc_status st = dc_model_prepare(&s, &m, &bad);
  if (st != DC_STATUS_OK)
    error->one(FLERR, "pair demcontact: types {} {}: the kernel refuses the model ({}): {}",
               itype, jtype, dc_status_description(st), field_name(bad));
}

double PairDemcontact::init_one(int i, int j)
{
  if (!setflag[i][j]) mix(i, j);
  DcpCoeff &c = cf(i, j);
  if (c.normal == 2) {
    // explicit entries: both sides of the material given; mixed: I I and J J
    bool mixed = !setflag[i][j];
    const DcpCoeff &a = mixed ? cf(i, i) : c, &b = mixed ? cf(j, j) : c;
    double ei = a.emod, ni = a.poisson, ej = b.emod, nj = b.poisson;
    c.estar = 1.0 / ((1.0 - ni * ni) / ei + (1.0 - nj * nj) / ej);
    double gi = 2.0 * (2.0 - ni) * (1.0 + ni) / ei, gj = 2.0 * (2.0 - nj) * (1.0 + nj) / ej;
    if (c.kt_from_material) c.gstar = 1.0 / (gi + gj);
  } else if (c.normal == 3) {
    c.estar = c.emod;
  } else {
    c.estar = 0.75 * c.kn;
  }
  if (c.tangential == 2 && !c.kt_from_material) c.gstar = c.kt / 8.0;
  // constant fractions: the kernel's dashpot and LAMMPS's scale alike with
  // mass, radius and overlap
  bool damping_const = (c.damping == 3 || c.damping == 4 || c.normal == 3);
  bool tangential_const =
      (c.normal == 3) || ((c.tangential == 1) ? (c.normal == 0) : (c.normal != 0));
  c.dynamic = !damping_const || !tangential_const || (c.rolling == 1 && c.gr != 0.0);
  if (!c.dynamic) {
    double zn, zt, zr;
    fractions(c, 1.0, 1.0, 1e-3, zn, zt, zr);
    prepare(c, zn, zt, zr, models[i * (atom->ntypes + 1) + j], i, j);
  }
  cf(j, i) = c;
  models[j * (atom->ntypes + 1) + i] = models[i * (atom->ntypes + 1) + j];
  double cut = (cut_global > 0.0) ? cut_global : 2.0 * maxrad;
  if (cut <= 0.0)
    error->all(FLERR, "pair demcontact: no particle radius known yet; give pair_style "
                      "demcontact cutoff C");
  return cut;
}

/* Contact of atoms p (lower tag: the kernel's i) and q, with LAMMPS's
 * conventions (pair_granular manual): n_LAMMPS = (x_p - x_q)/r, contact
 * velocity v_t - (R_p w_p + R_q w_q) x n_LAMMPS, arms R - delta/2. */
void PairDemcontact::contact_of(int p, int q, double rm[2], dc_contact &c) const
{
  double **x = atom->x, **v = atom->v, **om = atom->omega;
  double *rad = atom->radius, *rmass = atom->rmass;
  double dx[3] = {x[p][0] - x[q][0], x[p][1] - x[q][1], x[p][2] - x[q][2]};
  double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
  double r = std::sqrt(rsq);
  double rinv = 1.0 / r;
  double radsum = rad[p] + rad[q];
  double delta = radsum - r;
  double nx[3] = {dx[0] * rinv, dx[1] * rinv, dx[2] * rinv};
  double vr[3] = {v[p][0] - v[q][0], v[p][1] - v[q][1], v[p][2] - v[q][2]};
  double vnnr = vr[0] * nx[0] + vr[1] * nx[1] + vr[2] * nx[2];
  double vt[3] = {vr[0] - vnnr * nx[0], vr[1] - vnnr * nx[1], vr[2] - vnnr * nx[2]};
  double wr[3];
  for (int k = 0; k < 3; k++) wr[k] = rad[p] * om[p][k] + rad[q] * om[q][k];
  double t[3] = {wr[1] * nx[2] - wr[2] * nx[1], wr[2] * nx[0] - wr[0] * nx[2],
                 wr[0] * nx[1] - wr[1] * nx[0]};
  c.overlap = delta;
  c.normal = {-nx[0], -nx[1], -nx[2]};
  c.approach_rate = -vnnr;
  c.tangential_velocity = {vt[0] - t[0], vt[1] - t[1], vt[2] - t[2]};
  c.relative_rotation = {om[p][0] - om[q][0], om[p][1] - om[q][1], om[p][2] - om[q][2]};
  c.effective_radius = rad[p] * rad[q] / (rad[p] + rad[q]);
  c.effective_mass = rmass[p] * rmass[q] / (rmass[p] + rmass[q]);
  c.lever_i = rad[p] - 0.5 * delta;
  c.lever_j = rad[q] - 0.5 * delta;
  rm[0] = c.effective_radius;
  rm[1] = c.effective_mass;
}

void PairDemcontact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  double *radius = atom->radius;
  int *type = atom->type;
  tagint *tag = atom->tag;
  int nlocal = atom->nlocal;
  int nt1 = atom->ntypes + 1;
  const int rowlen = fix_history->rowlen;
  const int maxp = fix_history->maxpartners;
  double **rows = fix_history->rows;
  const bool setup = update->setupflag != 0;
  const double dt = update->dt;

  next.resize(static_cast<size_t>(nlocal) * rowlen + 1);
  for (int i = 0; i < nlocal; i++) next[static_cast<size_t>(i) * rowlen] = 0.0;

  auto append = [&](int a, tagint partner, const dc_history &h) {
    double *row = &next[static_cast<size_t>(a) * rowlen];
    int n = static_cast<int>(row[0]);
    if (n >= maxp)
      error->one(FLERR, "pair demcontact: atom {} has more than {} contacts; raise "
                        "pair_style demcontact maxpartners", tag[a], maxp);
    double *s = row + 1 + n * DCP_SLOT;
    s[0] = static_cast<double>(partner);
    std::memcpy(s + 1, &h, sizeof(double) * DCP_HIST);
    row[0] = n + 1;
  };

  int inum = list->inum;
  int *ilist = list->ilist, *numneigh = list->numneigh, **firstneigh = list->firstneigh;
  for (int ii = 0; ii < inum; ii++) {
    int i = ilist[ii];
    int *jlist = firstneigh[i];
    int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj] & NEIGHMASK;
      double delx = x[i][0] - x[j][0], dely = x[i][1] - x[j][1], delz = x[i][2] - x[j][2];
      double rsq = delx * delx + dely * dely + delz * delz;
      double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) continue;

      bool i_is_p = tag[i] < tag[j];
      int p = i_is_p ? i : j, q = i_is_p ? j : i;
      dc_contact c;
      double rm[2];
      contact_of(p, q, rm, c);

      dc_history h;
      std::memset(&h, 0, sizeof(h));
      {
        double *row = rows[i];
        int n = static_cast<int>(row[0]);
        double tj = static_cast<double>(tag[j]);
        for (int k = 0; k < n; k++) {
          double *s = row + 1 + k * DCP_SLOT;
          if (s[0] == tj) {
            std::memcpy(&h, s + 1, sizeof(double) * DCP_HIST);
            break;
          }
        }
      }

      const DcpCoeff &cc = coeffs[type[p] * nt1 + type[q]];
      dc_model dyn;
      const dc_model *model = &models[type[p] * nt1 + type[q]];
      double zn, zt, zr;
      double eta = fractions(cc, rm[1], rm[0], c.overlap, zn, zt, zr);
      if (cc.dynamic) {
        prepare(cc, zn, zt, zr, dyn, type[p], type[q]);
        model = &dyn;
      }
      dc_history hn = h;
      dc_forces out;
      dc_status st = dc_model_evaluate(model, &c, setup ? 0.0 : dt, &hn, &out);
      if (st != DC_STATUS_OK)
        error->one(FLERR, "pair demcontact: contact of atoms {} and {} at step {}: {}", tag[p],
                   tag[q], update->ntimestep, dc_status_description(st));
      if (setup) setup_quirks(cc, eta, c, h, out);
      // LAMMPS does not advance contact histories while setting up a run
      const dc_history &keep = setup ? h : hn;
      append(i, tag[j], keep);
      if (j < nlocal) append(j, tag[i], keep);

      double sgn = i_is_p ? 1.0 : -1.0;
      double fx = sgn * out.force.x, fy = sgn * out.force.y, fz = sgn * out.force.z;
      const dc_vec3 &ti = i_is_p ? out.torque_i : out.torque_j;
      const dc_vec3 &tj = i_is_p ? out.torque_j : out.torque_i;
      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
      torque[i][0] += ti.x;
      torque[i][1] += ti.y;
      torque[i][2] += ti.z;
      if (j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
        torque[j][0] += tj.x;
        torque[j][1] += tj.y;
        torque[j][2] += tj.z;
      }
      if (evflag) ev_tally_xyz(i, j, nlocal, 0, 0.0, 0.0, fx, fy, fz, delx, dely, delz);
    }
  }

  for (int i = 0; i < nlocal; i++) {
    const double *row = &next[static_cast<size_t>(i) * rowlen];
    int n = 1 + static_cast<int>(row[0]) * DCP_SLOT;
    std::memcpy(rows[i], row, sizeof(double) * n);
  }
}

/* While LAMMPS sets up a run it does not advance histories, and where a
 * history is still zero (a contact that exists at setup) its tangential and
 * rolling laws give no force at all when the dashpot alone exceeds the
 * Coulomb (rolling) limit, instead of the force at the limit (the
 * "history magnitude zero" branch of the cap in pair_granular). The kernel
 * caps; this removes the capped part in exactly that case. */
void PairDemcontact::setup_quirks(const DcpCoeff &cc, double eta, const dc_contact &c,
                                  const dc_history &h, dc_forces &out) const
{
  const dc_vec3 &n = c.normal;
  double fn = std::fabs(out.normal_force);
  auto zero = [](const dc_vec3 &v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; };
  auto cross = [](const dc_vec3 &a, const dc_vec3 &b) {
    return dc_vec3{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  };
  dc_vec3 ft = out.tangential_force;
  dc_vec3 arm_i = {c.lever_i * n.x, c.lever_i * n.y, c.lever_i * n.z};
  dc_vec3 arm_j = {c.lever_j * n.x, c.lever_j * n.y, c.lever_j * n.z};
  dc_vec3 ti = cross(arm_i, ft), tj = cross(arm_j, ft);
  dc_vec3 mr = {out.torque_i.x - ti.x, out.torque_i.y - ti.y, out.torque_i.z - ti.z};
  if (zero(h.tangential)) {
    const dc_vec3 &vt = c.tangential_velocity;
    double damp = cc.xt * eta;
    double mag = damp * std::sqrt(vt.x * vt.x + vt.y * vt.y + vt.z * vt.z);
    if (mag > cc.mu * fn) {
      out.force.x -= ft.x;
      out.force.y -= ft.y;
      out.force.z -= ft.z;
      out.tangential_force = {0.0, 0.0, 0.0};
      ti = tj = dc_vec3{0.0, 0.0, 0.0};
    }
  }
  if (cc.rolling == 1 && zero(h.rolling)) {
    const dc_vec3 &w = c.relative_rotation;
    double wn = w.x * n.x + w.y * n.y + w.z * n.z;
    dc_vec3 wr = {w.x - wn * n.x, w.y - wn * n.y, w.z - wn * n.z};
    double mag = cc.gr * c.effective_radius * std::sqrt(wr.x * wr.x + wr.y * wr.y + wr.z * wr.z);
    if (mag > cc.mur * fn) mr = dc_vec3{0.0, 0.0, 0.0};
  }
  out.torque_i = {ti.x + mr.x, ti.y + mr.y, ti.z + mr.z};
  out.torque_j = {tj.x - mr.x, tj.y - mr.y, tj.z - mr.z};
}

/* One contact as `compute pair/local` asks for it: the history is read,
 * not advanced (dt = 0 on a copy). Returns 0 energy (as pair_style granular,
 * no pair energy is tallied); fforce is the normal part of the force on i
 * along (x_i - x_j), divided by r; svector: the tangential force on i
 * (3 components) and the signed normal force (positive repulsive). */
double PairDemcontact::single(int i, int j, int itype, int jtype, double rsq, double,
                              double, double &fforce)
{
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  fforce = 0.0;
  double *radius = atom->radius;
  double radsum = radius[i] + radius[j];
  if (rsq >= radsum * radsum) return 0.0;
  tagint *tag = atom->tag;
  bool i_is_p = tag[i] < tag[j];
  int p = i_is_p ? i : j, q = i_is_p ? j : i;
  dc_contact c;
  double rm[2];
  contact_of(p, q, rm, c);
  dc_history h;
  std::memset(&h, 0, sizeof(h));
  if (fix_history && i < atom->nlocal) {
    double *row = fix_history->rows[i];
    int n = static_cast<int>(row[0]);
    for (int k = 0; k < n; k++) {
      double *slot = row + 1 + k * DCP_SLOT;
      if (slot[0] == static_cast<double>(tag[j])) {
        std::memcpy(&h, slot + 1, sizeof(double) * DCP_HIST);
        break;
      }
    }
  }
  int tp = i_is_p ? itype : jtype, tq = i_is_p ? jtype : itype;
  const DcpCoeff &cc = coeffs[tp * ntypes1 + tq];
  dc_model dyn;
  const dc_model *model = &models[tp * ntypes1 + tq];
  double zn, zt, zr;
  fractions(cc, rm[1], rm[0], c.overlap, zn, zt, zr);
  if (cc.dynamic) {
    prepare(cc, zn, zt, zr, dyn, tp, tq);
    model = &dyn;
  }
  dc_forces out;
  if (dc_model_evaluate(model, &c, 0.0, &h, &out) != DC_STATUS_OK) return 0.0;
  double sgn = i_is_p ? 1.0 : -1.0;
  double r = std::sqrt(rsq);
  double **x = atom->x;
  double fn_along = 0.0;    // force on i along (x_i - x_j)/r, normal part
  double fx = sgn * (out.force.x - out.tangential_force.x);
  double fy = sgn * (out.force.y - out.tangential_force.y);
  double fz = sgn * (out.force.z - out.tangential_force.z);
  fn_along = (fx * (x[i][0] - x[j][0]) + fy * (x[i][1] - x[j][1]) + fz * (x[i][2] - x[j][2])) / r;
  fforce = fn_along / r;
  svector[0] = sgn * out.tangential_force.x;
  svector[1] = sgn * out.tangential_force.y;
  svector[2] = sgn * out.tangential_force.z;
  svector[3] = out.normal_force;
  return 0.0;
}
