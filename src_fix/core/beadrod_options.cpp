// The keywords of fix beadrod (beadrod_options.h)
#include "beadrod_options.h"

namespace vf {

namespace {
ArgError stop(const std::string &message)
{
  ArgError e;
  e.message = message;
  return e;
}
}    // namespace

ArgError parse_beadrod(int ntok, const char *const *tok, const Numeric &numeric,
                       BeadRodOptions &opt)
{
  ArgError e;
  if (ntok < 1) {
    e.missing = "fix beadrod";
    return e;
  }
  opt.youngs = numeric(tok[0]);
  if (opt.youngs <= 0.0)
    return stop(std::string("Fix beadrod Young's modulus must be > 0, got ") + tok[0]);

  double nu = 0.0;
  int have_nu = 0;
  for (int k = 1; k < ntok; k += 2) {
    const std::string key = tok[k];
    if (k + 2 > ntok) {
      e.missing = "fix beadrod " + key;
      return e;
    }
    const std::string val = tok[k + 1];
    if (key == "nu") {
      nu = numeric(val.c_str());
      if (nu <= -1.0 || nu > 0.5)
        return stop("Fix beadrod Poisson's ratio nu must be in (-1, 0.5], got " + val);
      have_nu = 1;
    } else if (key == "G") {
      opt.shear = numeric(val.c_str());
      if (opt.shear <= 0.0) return stop("Fix beadrod shear modulus G must be > 0, got " + val);
    } else if (key == "rest") {
      if (val == "geometry") opt.rest_straight = 0;
      else if (val == "straight") opt.rest_straight = 1;
      else return stop("Fix beadrod rest must be geometry or straight, got " + val);
      opt.rest_given = 1;
    } else if (key == "damping") {
      opt.tau = numeric(val.c_str());
      if (opt.tau < 0.0) return stop("Fix beadrod damping time must be >= 0, got " + val);
    } else if (key == "dtcheck") {
      if (val == "error") opt.dtcheck = StepRule::ERROR;
      else if (val == "warn") opt.dtcheck = StepRule::WARN;
      else if (val == "auto") opt.dtcheck = StepRule::AUTO;
      else return stop("Fix beadrod dtcheck must be error, warn or auto, got " + val);
    } else if (key == "strain/max" || key == "speed/max") {
      double b = 0.0;
      if (val != "none") {
        b = numeric(val.c_str());
        if (!(b > 0.0)) return stop("Fix beadrod " + key + " must be > 0 or none, got " + val);
      }
      if (key == "strain/max") opt.strain_max = b;
      else opt.speed_max = b;
    } else if (key == "scale/axial" || key == "scale/bending" || key == "scale/torsion") {
      const double f = numeric(val.c_str());
      if (f <= 0.0 || f > 1.0)
        return stop("Fix beadrod " + key + " factor must be in (0, 1], got " + val);
      opt.scale_user[key == "scale/axial" ? 0 : key == "scale/bending" ? 1 : 2] = f;
    } else {
      return stop("Unknown fix beadrod keyword " + key);
    }
  }
  if (have_nu && opt.shear > 0.0) return stop("Fix beadrod takes nu or G, not both");
  if (!have_nu && opt.shear <= 0.0)
    return stop("Fix beadrod needs the shear modulus: keyword G or nu");
  if (have_nu) opt.shear = opt.youngs / (2.0 * (1.0 + nu));    // isotropic: G = E / 2(1 + nu)
  return e;
}

}    // namespace vf
