// Steady flow field on a regular Cartesian grid (seed section 2.3, one-way coupling), read from
// a legacy VTK STRUCTURED_POINTS file (docs/field.md) and sampled by trilinear interpolation.
// Engine-neutral: errors are thrown as std::runtime_error whose message names the file.
#ifndef VF_FIELD_GRID_H
#define VF_FIELD_GRID_H

#include <string>
#include <vector>

namespace vf {

struct FieldSample {
  double u[3];        // gas velocity
  double rho;         // gas density (NaN-free; 0 if the file has none)
  double mu;          // dynamic viscosity (0 if the file has none)
  double omega[3];    // fluid angular velocity, curl(u)/2
  double mask;        // interpolated fluid mask (1 = fluid)
  double k, eps;      // turbulent kinetic energy and its dissipation (0 unless kept and read)
};

class FieldGrid {
 public:
  int n[3] = {0, 0, 0};                 // points per axis (each >= 2)
  double origin[3] = {0.0, 0.0, 0.0};
  double spacing[3] = {1.0, 1.0, 1.0};
  bool has_density = false, has_viscosity = false, has_omega = false, has_mask = false;
  bool has_k = false, has_epsilon = false;    // read only when keep_turbulence is set
  bool keep_turbulence = false;               // set before read_vtk to keep `k` and `epsilon`
  std::string path;

  // Read a file; throws std::runtime_error naming the file and the problem (missing file, bad
  // header, wrong array size, truncated data, NaN/Inf value, missing velocity).
  void read_vtk(const std::string &filename);
  // With k and epsilon kept: throws std::runtime_error naming the file when either array is
  // missing, when k < 0 anywhere, or when epsilon <= 0 at a fluid point (mask >= 0.5; epsilon
  // < 0 anywhere). The first bad grid point (i, j, k) is named.
  void check_turbulence() const;

  // Trilinear interpolation at x. Returns false (and leaves s untouched) when x lies outside
  // the grid's bounding box [origin, origin + (n-1) h] (a relative tolerance 1e-9 h applies).
  bool sample(const double x[3], FieldSample &s) const;
  void bounds(double lo[3], double hi[3]) const;
  long npoints() const { return (long) n[0] * n[1] * n[2]; }
  double bytes() const { return (double) (rec.size() + tke.size() + eps.size()) * sizeof(double); }

 private:
  std::vector<double> vel, rho, mu, omg, msk, tke, eps;    // vel/omg: 3 per point
  // sample's storage: per grid point u[3], omega[3], rho, mu, mask (0 where the file has none)
  // and a pad, so that the 8 corners of a cell are 8 records of 80 bytes; the arrays above are
  // then freed
  enum { RU = 0, RO = 3, RRHO = 6, RMU = 7, RMASK = 8, REC = 10 };
  std::vector<double> rec;
  void pack();    // the arrays into rec (end of read_vtk)
  // Omega = curl(u)/2 by second-order finite differences (one-sided at the grid faces).
  void derive_omega();
  long corner[8] = {0, 0, 0, 0, 0, 0, 0, 0};    // record offsets of a cell's 8 corners
  long index(int i, int j, int k) const { return i + (long) n[0] * (j + (long) n[1] * k); }
};

}    // namespace vf

#endif
