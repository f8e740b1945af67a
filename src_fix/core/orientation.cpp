#include "orientation.h"

#include <cmath>

namespace vf {

namespace {

// out = q + h/2 (0, w) q, normalised (one forward-Euler step of dq/dt = 1/2 (0, w) q)
void euler_step(const double q[4], const double w[3], double h, double out[4])
{
  const double dq[4] = {-w[0] * q[1] - w[1] * q[2] - w[2] * q[3],
                        w[0] * q[0] + w[1] * q[3] - w[2] * q[2],
                        w[1] * q[0] + w[2] * q[1] - w[0] * q[3],
                        w[2] * q[0] + w[0] * q[2] - w[1] * q[1]};
  double n = 0.0;
  for (int k = 0; k < 4; k++) {
    out[k] = q[k] + 0.5 * h * dq[k];
    n += out[k] * out[k];
  }
  n = 1.0 / std::sqrt(n);
  for (int k = 0; k < 4; k++) out[k] *= n;
}

}    // namespace

void richardson_turn(double q[4], const double omega[3], double dt)
{
  double full[4], half[4], twice[4];
  euler_step(q, omega, dt, full);
  euler_step(q, omega, 0.5 * dt, half);
  euler_step(half, omega, 0.5 * dt, twice);
  double n = 0.0;
  for (int k = 0; k < 4; k++) {
    q[k] = 2.0 * twice[k] - full[k];
    n += q[k] * q[k];
  }
  n = 1.0 / std::sqrt(n);
  for (int k = 0; k < 4; k++) q[k] *= n;
}

void set_identity(double q[4])
{
  q[0] = 1.0;
  q[1] = q[2] = q[3] = 0.0;
}

void turn_beads(double **q, double *const *omega, const int *mask, int groupbit, int n,
                double dt)
{
  for (int i = 0; i < n; i++)
    if (mask[i] & groupbit) richardson_turn(q[i], omega[i], dt);
}

}    // namespace vf
