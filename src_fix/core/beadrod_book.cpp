// The bookkeeping of fix beadrod (beadrod_book.h)
#include "beadrod_book.h"

#include "rest_exchange.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vf {

void BeadRodBook::step_key(double dt, const BeadRodOptions &opt, double natoms, double nbonds,
                           double key[8])
{
  const double k[8] = {dt, opt.tau, opt.scale_user[0], opt.scale_user[1], opt.scale_user[2],
                       (double) opt.dtcheck, natoms, nbonds};
  std::copy(k, k + 8, key);
}

bool BeadRodBook::step_current(const double key[8]) const
{
  return checked && std::equal(key, key + 8, checked_key);
}

void BeadRodBook::accept(const StepCheck &c, const double key[8], FiberMaterial &mat)
{
  mat.scale_axial = c.scale[0];
  mat.scale_bending = c.scale[1];
  mat.scale_torsion = c.scale[2];
  dt_stable[0] = c.dt_stable[0];
  dt_stable[1] = c.dt_stable[1];
  limiting = c.limiting;
  std::copy(key, key + 8, checked_key);
  checked = 1;
}

std::string BeadRodBook::report(double dt, const FiberMaterial &mat) const
{
  const double scale[3] = {mat.scale_axial, mat.scale_bending, mat.scale_torsion};
  return step_report(dt_stable, limiting, dt, scale);
}

void BeadRodBook::start_guards()
{
  strain_local = 0.0;
  strain_all = -1.0;    // reduced on request (f_ID[7])
}

double BeadRodBook::scalar() const
{
  return energy_all[0] + energy_all[1] + energy_all[2] + energy_all[3];
}

double BeadRodBook::vector(int n) const
{
  if (n == 6) return std::max(strain_all, 0.0);
  if (n >= 4) return dt_stable[n - 4];
  return energy_all[n];
}

int too_fast(double *const *v, const int *mask, int groupbit, int n, double speed_max,
             double &speed)
{
  if (!(speed_max > 0.0)) return -1;
  const double v2max = speed_max * speed_max;
  for (int i = 0; i < n; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double v2 = dot3(v[i], v[i]);
    if (!(v2 <= v2max)) {    // NaN too
      speed = std::sqrt(v2);
      return i;
    }
  }
  return -1;
}

void rest_rod_range(double *const *rows, const int *mask, int groupbit, int n, double &lmax,
                    double &lmin)
{
  lmax = 0.0;
  lmin = HUGE_VAL;
  for (int i = 0; i < n; i++)
    if ((mask[i] & groupbit) && rows[i][REST_NEXT] != 0.0) {
      lmax = std::max(lmax, rows[i][REST_LNEXT]);
      lmin = std::min(lmin, rows[i][REST_LNEXT]);
    }
}

BeadField bead_field(const char *name, int &dim)
{
  if (strcmp(name, "bead_axis") == 0) {
    dim = 2;
    return BeadField::AXIS;
  }
  if (strcmp(name, "bead_length") == 0) {
    dim = 1;
    return BeadField::LENGTH;
  }
  if (strcmp(name, "dt_stable") == 0) {
    dim = 1;
    return BeadField::DT_STABLE;
  }
  return BeadField::NONE;
}

}    // namespace vf
