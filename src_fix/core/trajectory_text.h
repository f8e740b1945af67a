// fix trajectory's frames as text (docs/fix_trajectory.md): the text of LAMMPS's dump custom
// with dump_modify sort id and format float %.<digits>g, byte for byte, its numbers written by
// std::to_chars (exact, as printf, about 3x faster than glibc's printf for %.9g).
// Engine-neutral: no LAMMPS header, no MPI.
#ifndef VF_TRAJECTORY_TEXT_H
#define VF_TRAJECTORY_TEXT_H

#include "registry.h"

#include <string>
#include <vector>

namespace vf {

// the per-atom values a frame can carry
enum class TrajField {
  ID, MOL, TYPE, MASS, DIAMETER, RADIUS, X, Y, Z, VX, VY, VZ, FX, FY, FZ, OMEGAX, OMEGAY, OMEGAZ,
  TQX, TQY, TQZ
};

struct TrajColumn {
  const char *name;    // as dump custom names it
  TrajField field;
  bool integer;        // written as an integer (IDs, types)
};

// the columns, in the order docs/fix_trajectory.md lists them
const Registry<TrajColumn> &trajectory_columns();

// the two letters of dump custom's BOX BOUNDS line for a dimension's boundary codes (LAMMPS's
// 0 p, 1 f, 2 s, 3 m)
std::string trajectory_bound_letters(int lo, int hi);

// one frame's header: step, atom count, the box (orthogonal; bounds: the boundary letters of
// each dimension, e.g. "ff"), the column names
void trajectory_header(std::string &out, long long step, long long natoms,
                       const std::string bounds[3], const double lo[3], const double hi[3],
                       const std::vector<const TrajColumn *> &cols);

// the atom lines: row k of rows (ncol values, the columns' in order) for k in order
void trajectory_rows(std::string &out, const double *rows, const std::vector<int> &order,
                     const std::vector<const TrajColumn *> &cols, int digits);

// the row order by atom ID (ids: one per row)
std::vector<int> order_by_id(const std::vector<double> &ids);

// a whole frame from the gathered rows, each the atom's ID followed by its ncol column values
// (in any order): the header, then the atoms in ID order
void trajectory_frame(std::string &out, long long step, const std::vector<double> &id_rows,
                      const std::string bounds[3], const double lo[3], const double hi[3],
                      const std::vector<const TrajColumn *> &cols, int digits);

}    // namespace vf

#endif
