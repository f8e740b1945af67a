// The bookkeeping of fix beadrod, engine-neutral: the time-step check's key and results, the
// guards (strain, speed), the outputs (energies, stable steps, largest strain) and the fields a
// fluid-load fix can extract. The adapters do the reductions over the ranks.
#ifndef VF_BEADROD_BOOK_H
#define VF_BEADROD_BOOK_H

#include "beadrod_options.h"
#include "fiber_terms.h"
#include "stability.h"
#include "vec3.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace vf {

struct BeadRodBook {
  double energy[4] = {0.0, 0.0, 0.0, 0.0};        // axial, bending, torsion, alignment: rank
  double energy_all[4] = {0.0, 0.0, 0.0, 0.0};    // ... summed over the ranks
  int energy_reduced = 0;
  double strain_local = 0.0;    // largest |rod strain| of the last step on this rank
  double strain_all = 0.0;      // ... over the ranks (< 0: not reduced yet)
  double dt_stable[2] = {0.0, 0.0};    // accepted step, and that of the bending springs alone
  std::string limiting;                // name of the limiting mode ("": not checked)
  double checked_key[8] = {0, 0, 0, 0, 0, 0, 0, 0};    // settings of the last time-step check
  int checked = 0;

  // the settings that a time-step check depends on
  static void step_key(double dt, const BeadRodOptions &opt, double natoms, double nbonds,
                       double key[8]);
  // whether the last check was made with these settings
  bool step_current(const double key[8]) const;
  // the results of a check made with key: its scales into the material
  void accept(const StepCheck &c, const double key[8], FiberMaterial &mat);
  // the log line of the check in force (step_report)
  std::string report(double dt, const FiberMaterial &mat) const;

  void start_guards();    // a force evaluation of a run starts: strains from zero
  double scalar() const;  // total elastic energy (energy_all)
  double vector(int n) const;    // f_ID[1..7]: energies, stable steps, largest strain
};

struct RodStrain {
  double strain, length;
  bool beyond;    // beyond strain_max (NaN too)
};
// the strain of the rod from xi to xj of rest length l0, noted in book.strain_local
inline RodStrain rod_strain(BeadRodBook &book, const double xi[3], const double xj[3], double l0,
                            double strain_max)
{
  double d[3];
  sub3(xj, xi, d);
  RodStrain s;
  s.length = len3(d);
  s.strain = (s.length - l0) / l0;
  book.strain_local = std::max(book.strain_local, std::fabs(s.strain));
  s.beyond = strain_max > 0.0 && !(std::fabs(s.strain) <= strain_max);    // NaN too
  return s;
}
// the first owned bead 0 .. n-1 of the group faster than speed_max (> 0; NaN too), or -1
int too_fast(double *const *v, const int *mask, int groupbit, int n, double speed_max,
             double &speed);

// the longest and shortest rest rods (to next) of beads 0 .. n-1 of the group (packed rows)
void rest_rod_range(double *const *rows, const int *mask, int groupbit, int n, double &lmax,
                    double &lmin);

// the fields of extract(): bead_axis (dim 2), bead_length (dim 1), dt_stable (dim 1)
enum class BeadField { NONE, AXIS, LENGTH, DT_STABLE };
BeadField bead_field(const char *name, int &dim);

}    // namespace vf

#endif
