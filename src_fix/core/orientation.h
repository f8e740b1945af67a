// Bead orientation carried by the fiber itself, for engines whose sphere atoms store no
// quaternion (LAMMPS before the BPM package: atom_style hybrid bond sphere, fix nve/sphere).
// The step is the one LAMMPS documents for fix nve/bpm/sphere: after the half-step kick of
// omega, q follows dq/dt = 1/2 (0, omega) q over the full step by Richardson extrapolation of
// forward-Euler steps (one of dt, two of dt/2; each normalised).
#ifndef VF_ORIENTATION_H
#define VF_ORIENTATION_H

namespace vf {

// q (unit, w x y z, body -> space) turned by the space-frame angular velocity omega over dt
void richardson_turn(double q[4], const double omega[3], double dt);

// the identity orientation (1 0 0 0)
void set_identity(double q[4]);

// the orientations q of the beads 0 .. n-1 of the group (mask & groupbit) turned by their omega
void turn_beads(double **q, double *const *omega, const int *mask, int groupbit, int n,
                double dt);

}    // namespace vf

#endif
