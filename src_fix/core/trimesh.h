// Triangle-mesh walls for contact: STL reading (ASCII and binary) with checks, a uniform-grid
// spatial index, closest-feature queries and a swept-sphere (continuous) contact test.
// Engine-neutral: no LAMMPS header. Errors are thrown as std::runtime_error with a message
// that names the file and the offending triangle.
#ifndef VF_TRIMESH_H
#define VF_TRIMESH_H

#include <stdexcept>
#include <string>
#include <vector>

namespace vf {

struct Triangle {
  double v[3][3];    // vertices, counter-clockwise seen from the side the normal points to
  double n[3];       // unit normal from the vertex order (right-hand rule); into the fluid
  int wall;          // index of the wall (STL file) it came from
};

// Read an STL file (binary or ASCII, detected from its size and first bytes) and scale its
// coordinates by `scale` (1e-3 for a file in mm). The normals stored in the file are ignored:
// orientation comes from the vertex order. Throws on unreadable/truncated/malformed files.
std::vector<Triangle> read_stl(const std::string &path, double scale, int wall);
// whether a command argument names an STL file (ends in .stl, any case)
bool is_stl_name(const std::string &s);

// Refuse degenerate triangles (zero area or slivers: twice the area < 1e-10 * longest edge^2),
// non-finite coordinates, edges shared by more than two triangles (non-manifold) and
// neighbouring triangles of opposite orientation. Vertices are welded by exact coordinates.
// Returns the number of boundary edges (edges used by one triangle: open meshes are allowed).
int check_mesh(const std::vector<Triangle> &tri, const std::string &name);

// Axis-aligned bounding box of the vertices of all triangles.
void bounding_box(const std::vector<Triangle> &tri, double lo[3], double hi[3]);

// Closest point c on triangle t to point p; returns the squared distance. feature: 0 = face,
// 1 = edge, 2 = vertex.
double closest_point(const Triangle &t, const double p[3], double c[3], int &feature);

// Earliest fraction s in [0,1] of the straight motion p0 -> p0 + d at which a sphere of radius R
// touches triangle t (faces, edges and vertices; both sides). If the sphere overlaps t at s = 0
// it is a hit at s = 0 only when it moves towards t. Returns false if there is no hit.
bool sweep_sphere(const Triangle &t, const double p0[3], const double d[3], double R, double &s);

// Closest points of the segments a-b (the rod axis) and p-q (a triangle edge): returns the
// squared distance, the parameters u (on a-b) and w (on p-q) in [0,1]. Parallel segments that
// overlap along their length get the middle of the overlap (a rod lying along an edge).
double segment_segment(const double a[3], const double b[3], const double p[3], const double q[3],
                       double &u, double &w);

// Squared distance from point c to the segment p-q.
double point_segment(const double c[3], const double p[3], const double q[3]);

// Capsule sweep (rod-wall contact): the axis moves from a0-b0 to (a0 + da)-(b0 + db), each end
// on a straight line, every point of the axis on the straight line between its two poses.
// Earliest fraction s in [0,1] at which the axis comes within R of the static segment p-q
// (a triangle edge; its end points are the triangle's vertices), found by conservative
// advancement: no point of the axis moves more than max(|da|, |db|) s, so advancing s by
// (distance - R) / max(|da|, |db|) never passes a contact. Stops within tol of the contact
// (gap in [0, tol]) or at s = 0 if the axis starts within R + tol. The distance to the edge's
// line, which changes only with the motion across the line, gives a second bound; the larger
// advance of the two is taken. After maxit advances (a rod grazing the edge) the current s is
// returned as a touch (conservative: the caller applies an impulse only if the rod approaches).
// Returns false if there is no contact; u and w are the closest points' parameters at s.
bool sweep_capsule_edge(const double a0[3], const double b0[3], const double da[3],
                        const double db[3], const double p[3], const double q[3], double R,
                        double tol, double &s, double &u, double &w, int maxit = 200);

// Which triangle edges a rod (capsule) can touch between its beads before one of its beads
// touches a face: open (boundary) edges and convex edges (the far vertex of the neighbour lies
// behind the triangle's plane by more than 1e-9 of the edge length). Concave and flat edges
// are reached by a bead first: a straight rod's nearest point to a plane is one of its ends.
// Each edge is listed once (by the lower triangle index). Returns 3 flags per triangle (edge e
// runs from v[e] to v[(e+1)%3]). Edges shared by more than two triangles are all listed.
std::vector<char> rod_edges(const std::vector<Triangle> &tri);

// Uniform grid of bins over the mesh's bounding box; each bin lists the triangles whose
// bounding box (grown by `margin`) overlaps it. A query lists each candidate triangle once.
class MeshIndex {
 public:
  void build(const std::vector<Triangle> &tri, double margin, int max_bins = 2000000);
  // candidate triangles for the axis-aligned box [lo, hi]; result in `out` (cleared first)
  void query(const double lo[3], const double hi[3], std::vector<int> &out) const;
  double bin_size() const { return h; }
  long nbins() const { return (long) nb[0] * nb[1] * nb[2]; }

 private:
  double lo_[3] = {0, 0, 0}, h = 1.0;
  int nb[3] = {1, 1, 1};
  std::vector<int> start, items;          // CSR lists per bin
  mutable std::vector<unsigned> stamp;    // per triangle, to list each once
  mutable unsigned cur = 0;
};

}    // namespace vf

#endif
