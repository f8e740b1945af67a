/* ----------------------------------------------------------------------
   vortexfiber: fix beadrod on LIGGGHTS 3.8.0 (docs/fix_beadrod.md, docs/engines.md)

   As on LAMMPS: every rod, bending triplet and bead alignment is computed once, by the owner
   of its first (rod) or central bead (vf::bead_terms); contributions to ghost beads come back
   to their owners by a reverse communication, one slot per computing bead, so the sums have
   the same order on any number of ranks. The rest state is captured by fiber (each molecule at
   one rank, core vf::fiber_rows) and the topology checked pair by pair, both through a small
   all-to-all exchange of plain MPI (LIGGGHTS has no Comm::rendezvous), so no rank holds the
   whole group; the rest state is gathered on every rank only where the molecule IDs do not
   name the fibers.
------------------------------------------------------------------------- */

#include "fix_beadrod.h"

#include "liggghts_glue.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include "beadrod.h"
#include "fiber_terms.h"
#include "orientation.h"
#include "rest_exchange.h"
#include "rest_state.h"
#include "stability.h"
#include "vec3.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <mpi.h>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;
using vf_liggghts::num;

namespace {
enum { FROM_PREV, SELF, FROM_NEXT, NSLOT };
constexpr int NFB = 6;      // fx fy fz tx ty tz
constexpr int NFWD = 16;    // v(3) omega(3) quat(4) e3(3) eta(3)
enum { CALLBACK_GROW = 0, CALLBACK_RESTART = 1 };    // Atom::add_callback of LAMMPS 2013

// the concatenation of every rank's values in rank order; offset: where this rank's start
template <class T> std::vector<T> allgather(MPI_Comm world, const std::vector<T> &in, int *offset)
{
  int me, np;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &np);
  MPI_Datatype item;
  MPI_Type_contiguous((int) sizeof(T), MPI_BYTE, &item);
  MPI_Type_commit(&item);
  int n = (int) in.size();
  std::vector<int> counts(np), displs(np, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < np; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<T> out(displs.back() + counts.back());
  MPI_Allgatherv(in.data(), n, item, out.data(), counts.data(), displs.data(), item, world);
  MPI_Type_free(&item);
  if (offset) *offset = displs[me];
  return out;
}

// items grouped by destination rank (count[p] for rank p) to their ranks: what this rank gets,
// in rank order (MPI_Alltoall of the counts, MPI_Alltoallv of the items as bytes)
template <class T>
std::vector<T> all_to_all(MPI_Comm world, const std::vector<T> &items, const std::vector<int> &count)
{
  int np;
  MPI_Comm_size(world, &np);
  std::vector<int> rcount(np), sdispl(np, 0), rdispl(np, 0);
  MPI_Alltoall(const_cast<int *>(count.data()), 1, MPI_INT, rcount.data(), 1, MPI_INT, world);
  for (int p = 1; p < np; p++) {
    sdispl[p] = sdispl[p - 1] + count[p - 1];
    rdispl[p] = rdispl[p - 1] + rcount[p - 1];
  }
  MPI_Datatype item;
  MPI_Type_contiguous((int) sizeof(T), MPI_BYTE, &item);
  MPI_Type_commit(&item);
  std::vector<T> out(rdispl[np - 1] + rcount[np - 1]);
  MPI_Alltoallv(const_cast<T *>(items.data()), const_cast<int *>(count.data()), sdispl.data(),
                item, out.data(), rcount.data(), rdispl.data(), item, world);
  MPI_Type_free(&item);
  return out;
}

// items grouped by their destination ranks procs (stable); count: items per rank
template <class T>
std::vector<T> by_rank(const std::vector<T> &items, const std::vector<int> &procs, int np,
                       std::vector<int> &count)
{
  count.assign(np, 0);
  for (int p : procs) count[p]++;
  std::vector<int> offset(np, 0);
  for (int p = 1; p < np; p++) offset[p] = offset[p - 1] + count[p - 1];
  std::vector<T> out(items.size());
  for (size_t k = 0; k < items.size(); k++) out[offset[procs[k]]++] = items[k];
  return out;
}

// Items (grouped by destination, count per rank) to their ranks, where work(got, out, outcount)
// makes the output (grouped by owner, outcount per rank); the output back to its owners. The
// items received are freed before the output travels. bytes: the peak at the rendezvous rank
// (items received, output, and the extra that work reports).
template <class T, class R, class F>
std::vector<R> rendezvous(MPI_Comm world, const std::vector<T> &items, const std::vector<int> &count,
                          F work, size_t &bytes)
{
  std::vector<T> got = all_to_all(world, items, count);
  std::vector<R> out;
  std::vector<int> outcount;
  const size_t extra = work(got, out, outcount);
  bytes = got.capacity() * sizeof(T) + out.capacity() * sizeof(R) + extra;
  std::vector<T>().swap(got);
  std::vector<R> back = all_to_all(world, out, outcount);
  bytes = std::max(bytes, out.capacity() * sizeof(R) + back.capacity() * sizeof(R));
  return back;
}

// a row of the rest state on its way to the bead's owner (core rest_exchange.h)
struct Row {
  double v[vf::REST_ROW];
};
// a bead (partner 0) or a bond end on its way to the rank of its atom ID: bond partner-tag
// starts at a bead of molecule `fiber`
struct MoleculeItem {
  int64_t tag, fiber, partner;
};
// a rod (seen from its bead a or b) or a bond between beads a < b, on its way to the rank of a
struct LinkItem {
  int64_t a, b;
  int kind;    // vf::ROD_A, vf::ROD_B or vf::BOND
  int proc;    // the rank that holds it
};

void store_row(const vf::RestRow &r, double *row)
{
  using F = FixBeadRod;
  row[F::PREV] = (double) r.prev;
  row[F::NEXT] = (double) r.next;
  row[F::LPREV] = r.lprev;
  row[F::LNEXT] = r.lnext;
  row[F::DPREV] = r.dprev;
  row[F::DNEXT] = r.dnext;
  for (int k = 0; k < 3; k++) {
    row[F::D0X + k] = r.d0[k];
    row[F::E3X + k] = r.e3[k];
    row[F::ETAX + k] = r.eta[k];
  }
  row[F::PHI0] = r.phi0;
}

vf::RestRow load_row(const double *row)
{
  using F = FixBeadRod;
  vf::RestRow r;
  r.prev = (int64_t) row[F::PREV];
  r.next = (int64_t) row[F::NEXT];
  r.lprev = row[F::LPREV];
  r.lnext = row[F::LNEXT];
  r.dprev = row[F::DPREV];
  r.dnext = row[F::DNEXT];
  for (int k = 0; k < 3; k++) {
    r.d0[k] = row[F::D0X + k];
    r.e3[k] = row[F::E3X + k];
    r.eta[k] = row[F::ETAX + k];
  }
  r.phi0 = row[F::PHI0];
  return r;
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixBeadRod::FixBeadRod(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), axis(NULL), carried(NULL), bead(NULL), orient(NULL), fbuf(NULL),
    frame(NULL), nmax_buf(0), keep_rows(0)
{
  auto fail = [&](const std::string &m) { vf_liggghts::all(lmp, FLERR, m); };
  if (narg < 4) fail("Illegal fix beadrod command: missing argument(s)");
  youngs = vf_liggghts::numeric(lmp, FLERR, arg[3]);
  if (youngs <= 0.0) fail(std::string("Fix beadrod Young's modulus must be > 0, got ") + arg[3]);

  double nu = 0.0;
  int have_nu = 0;
  shear = -1.0;
  tau = 0.0;
  scale_user[0] = scale_user[1] = scale_user[2] = 1.0;
  scale_axial = scale_bending = scale_torsion = 1.0;
  rest_straight = 0;
  checked = 0;
  dtcheck = vf::StepRule::ERROR;
  strain_max = 0.05;
  speed_max = 0.0;
  guard = 0;
  axis_wanted = 0;

  for (int iarg = 4; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) fail("Illegal fix beadrod " + key + " command: missing argument(s)");
    const std::string val = arg[iarg + 1];
    if (key == "nu") {
      nu = vf_liggghts::numeric(lmp, FLERR, val.c_str());
      if (nu <= -1.0 || nu > 0.5) fail("Fix beadrod Poisson's ratio nu must be in (-1, 0.5], got " + val);
      have_nu = 1;
    } else if (key == "G") {
      shear = vf_liggghts::numeric(lmp, FLERR, val.c_str());
      if (shear <= 0.0) fail("Fix beadrod shear modulus G must be > 0, got " + val);
    } else if (key == "rest") {
      if (val == "geometry") rest_straight = 0;
      else if (val == "straight") rest_straight = 1;
      else fail("Fix beadrod rest must be geometry or straight, got " + val);
    } else if (key == "damping") {
      tau = vf_liggghts::numeric(lmp, FLERR, val.c_str());
      if (tau < 0.0) fail("Fix beadrod damping time must be >= 0, got " + val);
    } else if (key == "dtcheck") {
      if (val == "error") dtcheck = vf::StepRule::ERROR;
      else if (val == "warn") dtcheck = vf::StepRule::WARN;
      else if (val == "auto") dtcheck = vf::StepRule::AUTO;
      else fail("Fix beadrod dtcheck must be error, warn or auto, got " + val);
    } else if (key == "strain/max" || key == "speed/max") {
      double b = 0.0;
      if (val != "none") {
        b = vf_liggghts::numeric(lmp, FLERR, val.c_str());
        if (!(b > 0.0)) fail("Fix beadrod " + key + " must be > 0 or none, got " + val);
      }
      if (key == "strain/max") strain_max = b;
      else speed_max = b;
    } else if (key == "scale/axial" || key == "scale/bending" || key == "scale/torsion") {
      const double f = vf_liggghts::numeric(lmp, FLERR, val.c_str());
      if (f <= 0.0 || f > 1.0) fail("Fix beadrod " + key + " factor must be in (0, 1], got " + val);
      scale_user[key == "scale/axial" ? 0 : key == "scale/bending" ? 1 : 2] = f;
    } else {
      fail("Unknown fix beadrod keyword " + key);
    }
  }
  if (have_nu && shear > 0.0) fail("Fix beadrod takes nu or G, not both");
  if (!have_nu && shear <= 0.0) fail("Fix beadrod needs the shear modulus: keyword G or nu");
  if (have_nu) shear = youngs / (2.0 * (1.0 + nu));

  if (!atom->molecular)
    fail("Fix beadrod needs bonds: on LIGGGHTS use atom_style hybrid molecular sphere");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    fail("Fix beadrod needs per-atom radius, rmass, omega and torque: on LIGGGHTS use atom_style "
         "hybrid molecular sphere");
  if (atom->map_style == 0) fail("Fix beadrod needs an atom map: atom_modify map array");

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 7;
  global_freq = 1;
  extscalar = 1;
  extvector = -1;
  extlist = new int[size_vector];
  for (int k = 0; k < size_vector; k++) extlist[k] = k < 4 ? 1 : 0;
  thermo_energy = 0;
  restart_peratom = 1;
  create_attribute = 1;
  comm_forward = NFWD;
  comm_reverse = NSLOT * NFB;
  nfibers = 0;
  natoms_known = nbonds_known = 0;
  rodmax = rodmin = 0.0;
  energy[0] = energy[1] = energy[2] = energy[3] = 0.0;
  energy_reduced = 0;
  strain_local = strain_all = 0.0;
  dt_stable[0] = dt_stable[1] = 0.0;

  grow_arrays(atom->nmax);
  for (int i = 0; i < atom->nlocal; i++) set_orient_identity(i);
  atom->add_callback(CALLBACK_GROW);
  atom->add_callback(CALLBACK_RESTART);

  capture_rest_state();
}

FixBeadRod::~FixBeadRod()
{
  if (modify->find_fix(id) >= 0) {
    atom->delete_callback(id, CALLBACK_GROW);
    atom->delete_callback(id, CALLBACK_RESTART);
  }
  memory->destroy(bead);
  memory->destroy(orient);
  memory->destroy(axis);
  memory->destroy(carried);
  memory->destroy(fbuf);
  memory->destroy(frame);
  delete[] extlist;
  extlist = NULL;
}

int FixBeadRod::setmask()
{
  return PRE_FORCE | POST_FORCE | POST_INTEGRATE | THERMO_ENERGY;
}

void FixBeadRod::set_orient_identity(int i)
{
  orient[i][0] = 1.0;
  orient[i][1] = orient[i][2] = orient[i][3] = 0.0;
}

// the carried orientations turn with the half-step angular velocity, after the integrator's
// kick and drift (as on Debian's LAMMPS: docs/engines.md)
void FixBeadRod::post_integrate()
{
  double **omega = atom->omega;
  const int *mask = atom->mask;
  const double dt = update->dt;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) vf::richardson_turn(orient[i], omega[i], dt);
}

/* ----------------------------------------------------------------------
   Rest state (core rest_state.h, rest_exchange.h), as on LAMMPS. By fiber: every fiber
   (molecule ID) goes to one rank (ID mod nprocs, by all_to_all), which orders it and returns
   each bead's row to the bead's owner, so the memory per rank scales with the beads per rank.
   When the molecule IDs do not name the fibers (0, a bond between two molecules, a molecule of
   two chains), every rank gathers the whole group instead and keeps its own beads' rows. Either
   gives the same rows as the LAMMPS fix, bit for bit.
------------------------------------------------------------------------- */

void FixBeadRod::capture_rest_state()
{
  const double start = MPI_Wtime();
  std::vector<int> local;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < NVAL; k++) bead[i][k] = 0.0;
    if (atom->mask[i] & groupbit) local.push_back(i);
  }
  bigint n = (bigint) local.size(), nall = 0;
  MPI_Allreduce(&n, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nall == 0)
    vf_liggghts::all(lmp, FLERR, std::string("Fix beadrod group ") + group->names[igroup] +
                                     " has no atoms");
  capture_base = capture_peak = local.capacity() * sizeof(int);

  std::string why = molecules_are_fibers(local);
  if (why.empty()) why = capture_by_fiber(local);
  if (!why.empty()) capture_gathered(local);

  double bytes = (double) capture_peak, bytes_max = 0.0, t = MPI_Wtime() - start, t_max = 0.0;
  MPI_Allreduce(&bytes, &bytes_max, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&t, &t_max, 1, MPI_DOUBLE, MPI_MAX, world);
  natoms_known = atom->natoms;
  nbonds_known = atom->nbonds;
  vf_liggghts::log(lmp, std::string("fix beadrod ") + id + ": rest state " +
                            (why.empty() ? "by fiber (molecule IDs)"
                                         : "gathered on every rank (" + why + ")") +
                            " on " + num(comm->nprocs) + " ranks in " + num(t_max, 3) +
                            " s, buffers of at most " + num(bytes_max / 1048576.0, 3) +
                            " MB per rank\n");
  vf_liggghts::log(lmp, "fix beadrod: " + num(nfibers) + " fibers, " + num((long long) nall) +
                            " beads, rest state " + (rest_straight ? "straight" : "geometry") +
                            ", E = " + num(youngs) + " G = " + num(shear) + "\n");
}

// the peak memory of the rest-state capture: its local buffers and those of one step
void FixBeadRod::note_bytes(bigint step)
{
  capture_peak = std::max(capture_peak, capture_base + step);
}

// the values of the rank with the smallest key (HUGE_VAL: none) on every rank; whether any had one
bool FixBeadRod::first_over_ranks(double key, long long vals[4])
{
  struct {
    double key;
    int rank;
  } in{key, comm->me}, out{};
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  if (out.key == HUGE_VAL) return false;
  MPI_Bcast(vals, 4, MPI_LONG_LONG, out.rank, world);
  return true;
}

// the first failure of the rest state over the ranks (by RestError, then atom ID): stops the run
void FixBeadRod::stop_on_failure(const vf::RestFailure &f)
{
  int code = (int) f.code, first = 0;
  if (f.code == vf::RestError::NONE) code = INT_MAX;
  MPI_Allreduce(&code, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == INT_MAX) return;
  long long v[4] = {(long long) f.code, f.bead, f.a, f.b};
  first_over_ranks(code == first ? (double) f.bead : HUGE_VAL, v);
  const vf::RestFailure g{(vf::RestError) v[0], v[1], v[2], v[3]};
  vf_liggghts::all(lmp, FLERR, "Fix beadrod " + vf::rest_error_text(g, group->names[igroup]));
}

/* ----------------------------------------------------------------------
   Whether the molecule IDs name the fibers: every bead has one (> 0) and no bond joins beads of
   two molecules (checked at the rank of the bond's second atom ID). Returns why not, or ""
   (collective).
------------------------------------------------------------------------- */

std::string FixBeadRod::molecules_are_fibers(const std::vector<int> &local)
{
  if (!atom->molecule_flag) return "the atom style has no molecule IDs";
  const int *mol = atom->molecule, *tag = atom->tag;
  long long v[4] = {0, 0, 0, 0};
  double key = HUGE_VAL;
  for (int i : local)
    if (mol[i] <= 0 && tag[i] < key) {
      key = (double) tag[i];
      v[0] = tag[i];
      v[1] = mol[i];
    }
  if (first_over_ranks(key, v))
    return "bead " + num(v[0]) + " has molecule ID " + num(v[1]);

  const int np = comm->nprocs;
  std::vector<MoleculeItem> items;
  std::vector<int> procs, count;
  for (int i : local) {
    items.push_back({tag[i], mol[i], 0});
    procs.push_back(tag[i] % np);
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      const int j = atom->bond_atom[i][m];
      items.push_back({j, mol[i], tag[i]});
      procs.push_back(j % np);
    }
  }
  items = by_rank(items, procs, np, count);
  const size_t sent = 2 * items.capacity() * sizeof(MoleculeItem) + procs.capacity() * sizeof(int);
  std::vector<int>().swap(procs);
  long long conflict[4] = {0, 0, 0, 0};
  // at the rank of the atom IDs: the beads there and the bonds that end there; notes the bond
  // joining two molecules with the lowest first bead
  auto check = [&](const std::vector<MoleculeItem> &in, std::vector<MoleculeItem> &,
                   std::vector<int> &outcount) -> size_t {
    outcount.assign(np, 0);    // nothing goes back
    std::vector<std::pair<int64_t, int64_t>> molecule;    // (atom ID, molecule ID)
    for (const auto &it : in)
      if (it.partner == 0) molecule.emplace_back(it.tag, it.fiber);
    std::sort(molecule.begin(), molecule.end());
    for (const auto &it : in) {
      if (it.partner == 0) continue;
      auto m = std::lower_bound(molecule.begin(), molecule.end(),
                                std::pair<int64_t, int64_t>{it.tag, INT64_MIN});
      if (m == molecule.end() || m->first != it.tag || m->second == it.fiber) continue;
      const int64_t a = std::min(it.tag, it.partner), b = std::max(it.tag, it.partner);
      if (conflict[0] == 0 || a < conflict[0]) {
        const bool fwd = a == it.partner;    // molecule of a first
        conflict[0] = a;
        conflict[1] = b;
        conflict[2] = fwd ? it.fiber : m->second;
        conflict[3] = fwd ? m->second : it.fiber;
      }
    }
    return molecule.capacity() * sizeof(molecule[0]);
  };
  size_t bytes = 0;
  rendezvous<MoleculeItem, MoleculeItem>(world, items, count, check, bytes);
  note_bytes(sent + bytes);
  key = conflict[0] > 0 ? (double) conflict[0] : HUGE_VAL;
  std::copy(conflict, conflict + 4, v);
  if (first_over_ranks(key, v))
    return "the bond between beads " + num(v[0]) + " and " + num(v[1]) + " joins molecules " +
           num(v[2]) + " and " + num(v[3]);
  return "";
}

/* ----------------------------------------------------------------------
   By fiber: beads and bonds to the rank of their molecule, rows back to the beads' owners (core
   vf::fiber_rows at the molecule's rank). Returns why the molecule IDs do not name the fibers
   after all (a molecule of two chains), or "" with the rows filled in. Errors of the fibers stop
   the run.
------------------------------------------------------------------------- */

std::string FixBeadRod::capture_by_fiber(const std::vector<int> &local)
{
  const int *mol = atom->molecule, *tag = atom->tag;
  const int np = comm->nprocs;
  std::vector<vf::FiberItem> items;
  for (int i : local) {    // a bead with more than two bonds sends the others in bond-only items
    vf::FiberItem it{};
    it.fiber = mol[i];
    it.tag = tag[i];
    it.proc = comm->me;
    domain->unmap(atom->x[i], atom->image[i], it.x);
    for (int k = 0; k < 4; k++) it.quat[k] = orient[i][k];
    it.radius = atom->radius[i];
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;    // turned off: no rod
      if (it.nbond == 2) {
        items.push_back(it);
        it.proc = -1;
        it.nbond = 0;
      }
      it.partner[it.nbond++] = atom->bond_atom[i][m];
    }
    items.push_back(it);
  }
  std::vector<int> procs(items.size()), count;
  for (size_t k = 0; k < items.size(); k++) procs[k] = (int) (items[k].fiber % np);
  items = by_rank(items, procs, np, count);
  std::vector<int>().swap(procs);

  vf::FiberRowStats stats;
  Domain *dom = domain;
  const vf::MinimumImage min_image = [dom](double d[3]) { dom->minimum_image(d); };
  auto rows_of = [&](const std::vector<vf::FiberItem> &in, std::vector<Row> &out,
                     std::vector<int> &outcount) -> size_t {
    outcount = vf::rows_per_owner(in.data(), (int) in.size(), np);
    size_t nbeads = 0;
    for (int c : outcount) nbeads += c;
    out.resize(nbeads);
    stats = vf::fiber_rows(in.data(), (int) in.size(), np, rest_straight, min_image,
                           nbeads ? out[0].v : nullptr);
    return stats.bytes;
  };
  size_t bytes = 0;
  const std::vector<Row> rows =
      rendezvous<vf::FiberItem, Row>(world, items, count, rows_of, bytes);
  note_bytes(items.capacity() * sizeof(vf::FiberItem) + bytes);
  std::vector<vf::FiberItem>().swap(items);

  long long v[4] = {stats.split_fiber, stats.split_chains, 0, 0};
  if (first_over_ranks(stats.split_fiber > 0 ? (double) stats.split_fiber : HUGE_VAL, v))
    return "molecule " + num(v[0]) + " holds " + num(v[1]) + " chains";
  stop_on_failure(stats.failure);

  std::vector<std::pair<int64_t, int>> owner(local.size());    // (atom ID, local index)
  for (size_t b = 0; b < local.size(); b++) owner[b] = {tag[local[b]], local[b]};
  std::sort(owner.begin(), owner.end());
  for (const Row &r : rows) {
    const int64_t t = (int64_t) r.v[0];
    auto it = std::lower_bound(owner.begin(), owner.end(), std::pair<int64_t, int>{t, -1});
    if (it == owner.end() || it->first != t)
      vf_liggghts::one(lmp, FLERR, std::string("Fix beadrod ") + id + ": rest state of bead " +
                                       num((long long) t) + " came to the wrong rank");
    std::copy(r.v + 1, r.v + vf::REST_ROW, bead[it->second]);
  }
  if (rows.size() != local.size())
    vf_liggghts::one(lmp, FLERR, std::string("Fix beadrod ") + id + ": " +
                                     num((long long) (local.size() - rows.size())) + " of " +
                                     num((long long) local.size()) + " beads got no rest state");
  MPI_Allreduce(&stats.nchains, &nfibers, 1, MPI_INT, MPI_SUM, world);
  MPI_Allreduce(&stats.rodmax, &rodmax, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&stats.rodmin, &rodmin, 1, MPI_DOUBLE, MPI_MIN, world);
  return "";
}

/* ----------------------------------------------------------------------
   Gathered: every rank holds the whole group's beads and bonds and keeps its own beads' rows
------------------------------------------------------------------------- */

void FixBeadRod::capture_gathered(const std::vector<int> &local)
{
  const int *tag = atom->tag;
  std::vector<vf::RestBead> mine;
  std::vector<int64_t> bonds;
  for (int i : local) {
    vf::RestBead b{};
    b.tag = tag[i];
    domain->unmap(atom->x[i], atom->image[i], b.x);
    for (int k = 0; k < 4; k++) b.quat[k] = orient[i][k];
    b.radius = atom->radius[i];
    mine.push_back(b);
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;    // turned off: no rod
      bonds.push_back(tag[i]);
      bonds.push_back(atom->bond_atom[i][m]);
    }
  }
  int offset = 0;
  const std::vector<vf::RestBead> all = allgather(world, mine, &offset);
  const std::vector<int64_t> allbonds = allgather(world, bonds, nullptr);
  Domain *dom = domain;
  const vf::MinimumImage min_image = [dom](double d[3]) { dom->minimum_image(d); };
  const vf::FiberChains chains = vf::order_fibers(all, allbonds, min_image);
  note_bytes(mine.capacity() * sizeof(vf::RestBead) + bonds.capacity() * sizeof(int64_t) +
             all.capacity() * sizeof(vf::RestBead) + allbonds.capacity() * sizeof(int64_t) +
             chains.bytes);
  stop_on_failure(chains.failure);
  for (size_t b = 0; b < local.size(); b++)
    store_row(vf::rest_row(all, chains, offset + (int) b, rest_straight, min_image),
              bead[local[b]]);
  nfibers = chains.nchains;
  rodmax = chains.rodmax;
  rodmin = chains.rodmin;
}

/* ---------------------------------------------------------------------- */

void FixBeadRod::init()
{
  double lmax = 0.0, lmin = HUGE_VAL;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && bead[i][NEXT] != 0.0) {
      lmax = std::max(lmax, bead[i][LNEXT]);
      lmin = std::min(lmin, bead[i][LNEXT]);
    }
  MPI_Allreduce(&lmax, &rodmax, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&lmin, &rodmin, 1, MPI_DOUBLE, MPI_MIN, world);

  // the orientations turn with the omega of the integrator's half step: before any other fix
  // changes omega after the integration
  for (int k = 0; k < modify->nfix && modify->fix[k] != this; k++)
    if ((modify->fmask[k] & POST_INTEGRATE) && strcmp(modify->fix[k]->style, "beadrod") != 0)
      vf_liggghts::all(lmp, FLERR, std::string("Fix beadrod ") + id + " carries the bead "
                       "orientations and must turn them before fix " + modify->fix[k]->id + " (" +
                       modify->fix[k]->style + ") acts after the integration: define fix beadrod "
                       "first");
  for (int k = 0; k < modify->nfix; k++) {
    Fix *f = modify->fix[k];
    if (f == this || strcmp(f->style, "beadrod") != 0) continue;
    bigint mine = 0, shared = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & f->groupbit)) mine++;
    MPI_Allreduce(&mine, &shared, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (shared > 0)
      vf_liggghts::all(lmp, FLERR, std::string("Fix beadrod ") + id + " and fix beadrod " + f->id +
                       " share " + num((long long) shared) + " atoms: a bead belongs to one fix "
                       "beadrod only");
  }
}

/* ----------------------------------------------------------------------
   The fibers must still be the chains whose rest state the fix holds, as on LAMMPS: a rod
   whose partner bead is gone (deleted, lost, out of the group) or whose bond was deleted is
   removed and the fiber is cut there (core vf::cut_rod); a new bond between beads stops the
   run. Checked pair by pair at the rank of the pair's first atom ID (all_to_all), so no rank
   holds the whole group. Returns whether rods were removed.
------------------------------------------------------------------------- */

bool FixBeadRod::check_topology()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *tag = atom->tag;
  const int np = comm->nprocs;
  // every rod as seen from each of its beads, and every bond between two beads of the group
  std::vector<LinkItem> items;
  std::vector<int> procs, count;
  auto add = [&](int64_t t, int64_t u, int low, int high) {
    const int64_t a = std::min(t, u), b = std::max(t, u);
    items.push_back({a, b, t == a ? low : high, comm->me});
    procs.push_back((int) (a % np));
  };
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int side : {PREV, NEXT})
      if (bead[i][side] != 0.0) add(tag[i], (int64_t) bead[i][side], vf::ROD_A, vf::ROD_B);
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      const int j = atom->map(atom->bond_atom[i][m]);
      if (j >= 0 && (mask[j] & groupbit)) add(tag[i], atom->bond_atom[i][m], vf::BOND, vf::BOND);
    }
  }
  items = by_rank(items, procs, np, count);
  std::vector<int>().swap(procs);
  long long newbond[4] = {0, 0, 0, 0}, first[4] = {0, 0, 0, 0};    // first cut: a, b, gone
  int ncut_here = 0;
  // at the rank of the pairs' first atom IDs: a rod stays when both its beads hold it and a
  // bond joins them; a bond without a rod is new. The rods to cut go back to their holders.
  auto links = [&](std::vector<LinkItem> &in, std::vector<LinkItem> &out,
                   std::vector<int> &outcount) -> size_t {
    std::sort(in.begin(), in.end(), [](const LinkItem &x, const LinkItem &y) {
      return x.a < y.a || (x.a == y.a && x.b < y.b);
    });
    std::vector<LinkItem> back;
    std::vector<int> dest;
    for (size_t lo = 0, hi = 0; lo < in.size(); lo = hi) {
      const int64_t a = in[lo].a, b = in[lo].b;
      int holders = 0;
      for (hi = lo; hi < in.size() && in[hi].a == a && in[hi].b == b; hi++) holders |= in[hi].kind;
      const vf::LinkFate fate = vf::link_fate(holders);
      if (fate == vf::LinkFate::INTACT) continue;
      if (fate == vf::LinkFate::NEW_BOND) {
        if (newbond[0] == 0) {    // pairs in increasing order
          newbond[0] = a;
          newbond[1] = b;
        }
        continue;
      }
      if (ncut_here++ == 0) {
        first[0] = a;
        first[1] = b;
        first[2] = fate == vf::LinkFate::A_GONE ? a : fate == vf::LinkFate::B_GONE ? b : 0;
      }
      for (size_t k = lo; k < hi; k++)
        if (in[k].kind != vf::BOND) {
          back.push_back({a, b, 0, in[k].proc});
          dest.push_back(in[k].proc);
        }
    }
    out = by_rank(back, dest, np, outcount);
    return 0;
  };
  size_t bytes = 0;
  const std::vector<LinkItem> cuts = rendezvous<LinkItem, LinkItem>(world, items, count, links, bytes);
  std::vector<LinkItem>().swap(items);
  natoms_known = atom->natoms;
  nbonds_known = atom->nbonds;

  long long v[4];
  std::copy(newbond, newbond + 4, v);
  if (first_over_ranks(newbond[0] > 0 ? (double) newbond[0] : HUGE_VAL, v))
    vf_liggghts::all(lmp, FLERR, std::string("Fix beadrod ") + id + ": a new bond joins beads " +
                     num(v[0]) + " and " + num(v[1]) + " since the rest state was captured, and "
                     "a new rod has no rest state: unfix the fix and define it again to capture "
                     "a new one");
  int ncut = 0;
  MPI_Allreduce(&ncut_here, &ncut, 1, MPI_INT, MPI_SUM, world);
  if (ncut == 0) return false;
  for (const LinkItem &c : cuts)
    for (int64_t t : {c.a, c.b}) {
      const int i = atom->map((int) t);
      if (i < 0 || i >= nlocal || !(mask[i] & groupbit)) continue;
      const int64_t u = t == c.a ? c.b : c.a;
      for (int side : {PREV, NEXT})
        if ((int64_t) bead[i][side] == u) {
          vf::RestRow r = load_row(bead[i]);
          vf::cut_rod(r, side == NEXT);
          store_row(r, bead[i]);
        }
    }
  std::copy(first, first + 4, v);
  first_over_ranks(first[0] > 0 ? (double) first[0] : HUGE_VAL, v);
  const std::string what = v[2] == 0
      ? "the bond of the rod between beads " + num(v[0]) + " and " + num(v[1]) + " was deleted"
      : "bead " + num(v[2]) + ", the rod partner of bead " + num(v[2] == v[0] ? v[1] : v[0]) +
            ", is gone (deleted, lost or removed from group " + group->names[igroup] + ")";
  int n = 0;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && bead[i][PREV] == 0.0 && bead[i][NEXT] != 0.0) n++;
  MPI_Allreduce(&n, &nfibers, 1, MPI_INT, MPI_SUM, world);
  vf_liggghts::log(lmp, std::string("fix beadrod ") + id + ": " + num(ncut) + " rods removed (" +
                            what + (ncut > 1 ? ", ..." : "") + "): the fibers are cut there and " +
                            "keep their rest states; now " + num(nfibers) + " fibers\n");
  checked = 0;    // the time-step check is redone
  return true;
}

void FixBeadRod::setup_pre_force(int /*vflag*/)
{
  check_topology();
  const double cut = comm->cutghost[0];
  if (cut < 1.2 * rodmax)
    vf_liggghts::all(lmp, FLERR, "Fix beadrod needs a ghost cutoff of at least 1.2 x the longest "
                     "rod (" + num(1.2 * rodmax) + " m), have " + num(cut) + " m: use "
                     "communicate single cutoff <distance>");
  if (axis_wanted) refresh_axes();
}

void FixBeadRod::setup(int /*vflag*/)
{
  keep_rows = 0;
  check_timestep();
  compute();
}

// atoms or bonds added or removed during a run: collective, as every rank sees the same totals
void FixBeadRod::pre_force(int /*vflag*/)
{
  if (atom->natoms != natoms_known || atom->nbonds != nbonds_known)
    if (check_topology()) check_timestep();    // fibers cut during the run
  if (axis_wanted) refresh_axes();
}

void FixBeadRod::post_force(int /*vflag*/)
{
  compute();
}

/* ---------------------------------------------------------------------- */

int FixBeadRod::partner(int i, int which)
{
  const int t = (int) bead[i][which];
  if (t == 0) return -1;
  const int j = atom->map(t);
  if (j < 0 || j >= atom->nlocal + atom->nghost)
    vf_liggghts::one(lmp, FLERR, "Fix beadrod bead " + num(atom->tag[i]) + " cannot see its rod "
                     "partner " + num(t) + " at step " + num((long long) update->ntimestep) +
                     ": the two are farther apart than the ghost cutoff (" +
                     num(comm->cutghost[0]) + " m): the rod has stretched that far (an unstable "
                     "run: check the time step and the loads) or the communicate cutoff is too "
                     "small");
  return domain->closest_image(i, j);
}

// the unit tangent and carried fiber length per owned bead, for fluid-load fixes
void FixBeadRod::refresh_axes()
{
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    axis[i][0] = axis[i][1] = axis[i][2] = 0.0;
    carried[i] = 0.0;
    if (!(atom->mask[i] & groupbit) || !on_fiber(i)) continue;
    const int h = partner(i, PREV), j = partner(i, NEXT);
    vf::sub3(x[j >= 0 ? j : i], x[h >= 0 ? h : i], axis[i]);
    vf::normalize3(axis[i]);
    carried[i] = 0.5 * (bead[i][LPREV] + bead[i][LNEXT]);
  }
}

void *FixBeadRod::extract(const char *name, int &dim)
{
  if (strcmp(name, "bead_axis") == 0) {
    axis_wanted = 1;
    dim = 2;
    return (void *) axis;
  }
  if (strcmp(name, "bead_length") == 0) {
    axis_wanted = 1;
    dim = 1;
    return (void *) carried;
  }
  if (strcmp(name, "dt_stable") == 0) {
    dim = 1;
    return (void *) dt_stable;
  }
  return NULL;
}

/* ---------------------------------------------------------------------- */

std::string FixBeadRod::likely_cause() const
{
  return "timestep " + num(update->dt) + " s, accepted step " + num(dt_stable[0]) + " s (" +
      (limiting.empty() ? std::string("not checked") : limiting) + "): most likely an unstable "
      "run; use a smaller timestep or less softening";
}

void FixBeadRod::check_strain(int i, int j)
{
  double d[3];
  vf::sub3(atom->x[j], atom->x[i], d);
  const double l0 = bead[i][LNEXT];
  const double strain = (vf::len3(d) - l0) / l0;
  strain_local = std::max(strain_local, std::fabs(strain));
  if (strain_max > 0.0 && !(std::fabs(strain) <= strain_max))
    vf_liggghts::one(lmp, FLERR, std::string("Fix beadrod ") + id + ": the rod between beads " +
                     num(atom->tag[i]) + " and " + num((int) bead[i][NEXT]) + " has strain " +
                     num(strain, 4) + " at step " + num((long long) update->ntimestep) +
                     ", beyond strain/max " + num(strain_max) + "; " + likely_cause() +
                     " (strain/max none switches this check off)");
}

void FixBeadRod::check_speed()
{
  if (!(speed_max > 0.0)) return;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double v2 = vf::dot3(v[i], v[i]);
    if (!(v2 <= speed_max * speed_max))
      vf_liggghts::one(lmp, FLERR, std::string("Fix beadrod ") + id + ": bead " +
                       num(atom->tag[i]) + " moves at " + num(std::sqrt(v2)) + " m/s at step " +
                       num((long long) update->ntimestep) + ", beyond speed/max " +
                       num(speed_max) + " m/s; " + likely_cause() +
                       " (speed/max none switches this check off)");
  }
}

void FixBeadRod::grow_buffers(int nall)
{
  if (nall <= nmax_buf) return;
  nmax_buf = atom->nmax;
  memory->destroy(fbuf);
  memory->destroy(frame);
  memory->create(fbuf, nmax_buf, NSLOT * NFB, "beadrod:fbuf");
  memory->create(frame, nmax_buf, 6, "beadrod:frame");
}

void FixBeadRod::compute()
{
  guard = 1;
  strain_local = 0.0;
  strain_all = -1.0;
  evaluate();
  guard = 0;
  check_speed();
  const int *mask = atom->mask;
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *b = fbuf[i];
    for (int k = 0; k < 3; k++) {
      f[i][k] += (b[k] + b[NFB + k]) + b[2 * NFB + k];
      torque[i][k] += (b[3 + k] + b[NFB + 3 + k]) + b[2 * NFB + 3 + k];
    }
  }
}

// all loads of the fibers into fbuf (owned beads, after the reverse communication) and this
// rank's elastic energies
void FixBeadRod::evaluate()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  grow_buffers(nall);
  comm->forward_comm_fix(this);
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < nall; i++) {
    for (int k = 0; k < NSLOT * NFB; k++) fbuf[i][k] = 0.0;
    vf::material_frame(orient[i], &bead[i][E3X], &bead[i][ETAX], frame[i], frame[i] + 3);
  }
  auto state = [&](int k) {
    return vf::RodState{x[k], v[k], omega[k], orient[k], frame[k], frame[k] + 3};
  };
  const vf::FiberMaterial mat{youngs, shear, tau, scale_axial, scale_bending, scale_torsion};
  energy[0] = energy[1] = energy[2] = energy[3] = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !on_fiber(i)) continue;
    const double *row = bead[i];
    const int j = partner(i, NEXT), h = partner(i, PREV);
    const vf::RodState si = state(i);
    vf::RodState sh{}, sj{};
    if (h >= 0) sh = state(h);
    if (j >= 0) sj = state(j);
    const vf::BeadRest rest{row[LPREV], row[LNEXT], row[DNEXT], row[PHI0], &row[D0X]};
    vf::bead_terms(mat, rest, 2.0 * atom->radius[i], si, h >= 0 ? &sh : nullptr,
                   j >= 0 ? &sj : nullptr, &fbuf[i][NFB * SELF],
                   h >= 0 ? &fbuf[h][NFB * FROM_NEXT] : nullptr,
                   j >= 0 ? &fbuf[j][NFB * FROM_PREV] : nullptr, energy);
    if (guard && j >= 0) check_strain(i, j);
  }
  comm->reverse_comm_fix(this);
  energy_reduced = 0;
}

/* ----------------------------------------------------------------------
   Time-step safety, as on LAMMPS (docs/fix_beadrod.md; core stability.h): this glue supplies
   the beads, the reductions over ranks and the load evaluation.
------------------------------------------------------------------------- */

vf::StiffnessMode FixBeadRod::highest_mode(double sa, double sb, double st)
{
  scale_axial = sa;
  scale_bending = sb;
  scale_torsion = st;
  const double tau_run = tau;
  tau = 0.0;
  grow_buffers(atom->nlocal + atom->nghost);
  std::vector<int> dofs;
  vf::StiffnessProbe probe;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && on_fiber(i)) {
      dofs.push_back(i);
      probe.tag.push_back(atom->tag[i]);
      probe.x.push_back(atom->x[i]);
      probe.quat.push_back(orient[i]);
      probe.mass.push_back(atom->rmass[i]);
      probe.radius.push_back(atom->radius[i]);
    }
  probe.rodmin = rodmin;
  probe.sum = [&](double *v, int n) {
    const std::vector<double> in(v, v + n);
    MPI_Allreduce(const_cast<double *>(in.data()), v, n, MPI_DOUBLE, MPI_SUM, world);
  };
  probe.max = [&](double v) {
    double out = 0.0;
    MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, world);
    return out;
  };
  probe.evaluate = [&](double *load, double e[4]) {
    comm->forward_comm();
    evaluate();
    MPI_Allreduce(energy, e, 4, MPI_DOUBLE, MPI_SUM, world);
    for (size_t a = 0; a < dofs.size(); a++) {
      const double *b = fbuf[dofs[a]];
      for (int k = 0; k < 6; k++) load[6 * a + k] = (b[k] + b[NFB + k]) + b[2 * NFB + k];
    }
  };
  const vf::StiffnessMode m = vf::highest_mode(probe);
  comm->forward_comm();
  tau = tau_run;
  return m;
}

void FixBeadRod::check_timestep()
{
  const double dt = update->dt;
  const double key[8] = {dt, tau, scale_user[0], scale_user[1], scale_user[2], (double) dtcheck,
                         (double) atom->natoms, (double) atom->nbonds};
  if (!(checked && std::equal(key, key + 8, checked_key))) {
    const vf::StepCheck c = vf::check_step(dt, tau, dtcheck, scale_user, [&](double sa, double sb,
                                                                          double st) {
      return highest_mode(sa, sb, st);
    });
    for (const auto &note : c.notes) vf_liggghts::log(lmp, note);
    if (!c.error.empty()) vf_liggghts::all(lmp, FLERR, c.error);
    if (!c.warning.empty() && comm->me == 0) error->warning(FLERR, vf_liggghts::lasting(c.warning));
    scale_axial = c.scale[0];
    scale_bending = c.scale[1];
    scale_torsion = c.scale[2];
    dt_stable[0] = c.dt_stable[0];
    dt_stable[1] = c.dt_stable[1];
    limiting = c.limiting;
    std::copy(key, key + 8, checked_key);
    checked = 1;
  }
  const double scale[3] = {scale_axial, scale_bending, scale_torsion};
  vf_liggghts::log(lmp, vf::step_report(dt_stable, limiting, dt, scale));
}

/* ---------------------------------------------------------------------- */

double FixBeadRod::compute_scalar()
{
  if (!energy_reduced) {
    MPI_Allreduce(energy, energy_all, 4, MPI_DOUBLE, MPI_SUM, world);
    energy_reduced = 1;
  }
  return energy_all[0] + energy_all[1] + energy_all[2] + energy_all[3];
}

double FixBeadRod::compute_vector(int n)
{
  if (n == 6) {
    if (strain_all < 0.0) MPI_Allreduce(&strain_local, &strain_all, 1, MPI_DOUBLE, MPI_MAX, world);
    return std::max(strain_all, 0.0);
  }
  if (n >= 4) return dt_stable[n - 4];
  compute_scalar();
  return energy_all[n];
}

/* ---------------------------------------------------------------------- */

void FixBeadRod::grow_arrays(int nmax)
{
  memory->grow(bead, nmax, NVAL, "beadrod:bead");
  memory->grow(orient, nmax, 4, "beadrod:orient");
  memory->grow(axis, nmax, 3, "beadrod:axis");
  memory->grow(carried, nmax, "beadrod:carried");
}

// LIGGGHTS calls set_arrays for every atom of the group at the first setup after the fix was
// defined (after pre_set_arrays): those atoms hold their captured rest state; set_arrays for
// atoms created later gives them no rods
void FixBeadRod::pre_set_arrays()
{
  keep_rows = 1;
}

void FixBeadRod::set_arrays(int i)
{
  if (keep_rows) return;
  for (int k = 0; k < NVAL; k++) bead[i][k] = 0.0;
  set_orient_identity(i);
}

void FixBeadRod::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NVAL; k++) bead[j][k] = bead[i][k];
  for (int k = 0; k < 4; k++) orient[j][k] = orient[i][k];
}

int FixBeadRod::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NVAL; k++) buf[k] = bead[i][k];
  for (int k = 0; k < 4; k++) buf[NVAL + k] = orient[i][k];
  return NVAL + 4;
}

int FixBeadRod::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NVAL; k++) bead[nlocal][k] = buf[k];
  for (int k = 0; k < 4; k++) orient[nlocal][k] = buf[NVAL + k];
  return NVAL + 4;
}

int FixBeadRod::pack_restart(int i, double *buf)
{
  buf[0] = size_restart(0);
  for (int k = 0; k < NVAL; k++) buf[1 + k] = bead[i][k];
  for (int k = 0; k < 4; k++) buf[1 + NVAL + k] = orient[i][k];
  return size_restart(0);
}

void FixBeadRod::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != size_restart(0))
    vf_liggghts::one(lmp, FLERR, std::string("Fix beadrod ") + id + ": the restart file holds " +
                     num(static_cast<int>(extra[nlocal][m]) - 1) + " values per bead, this fix "
                     "needs " + num(size_restart(0) - 1));
  m++;
  for (int k = 0; k < NVAL; k++) bead[nlocal][k] = extra[nlocal][m++];
  for (int k = 0; k < 4; k++) orient[nlocal][k] = extra[nlocal][m++];
}

int FixBeadRod::size_restart(int /*nlocal*/)
{
  return NVAL + 5;
}

int FixBeadRod::maxsize_restart()
{
  return NVAL + 5;
}

int FixBeadRod::pack_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    for (int d = 0; d < 3; d++) buf[m++] = atom->v[j][d];
    for (int d = 0; d < 3; d++) buf[m++] = atom->omega[j][d];
    for (int d = 0; d < 4; d++) buf[m++] = orient[j][d];
    for (int d = 0; d < 6; d++) buf[m++] = bead[j][E3X + d];
  }
  return NFWD;    // LAMMPS 2013: values per atom
}

void FixBeadRod::unpack_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    for (int d = 0; d < 3; d++) atom->v[i][d] = buf[m++];
    for (int d = 0; d < 3; d++) atom->omega[i][d] = buf[m++];
    for (int d = 0; d < 4; d++) orient[i][d] = buf[m++];
    for (int d = 0; d < 6; d++) bead[i][E3X + d] = buf[m++];
  }
}

int FixBeadRod::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < NSLOT * NFB; k++) buf[m++] = fbuf[i][k];
  return NSLOT * NFB;    // LAMMPS 2013: values per atom
}

void FixBeadRod::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int d = 0; d < NSLOT * NFB; d++) fbuf[list[k]][d] += buf[m++];
}

double FixBeadRod::memory_usage()
{
  return (double) atom->nmax * (NVAL + 4 + 4) * sizeof(double) +
      (double) nmax_buf * (NSLOT * NFB + 6) * sizeof(double);
}
