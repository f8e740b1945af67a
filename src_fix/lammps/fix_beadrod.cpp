/* ----------------------------------------------------------------------
   vortexfiber: fix beadrod (docs/fix_beadrod.md)

   Every rod, bending triplet and bead alignment is computed once, by the owner of its first
   (rod) or central bead. Contributions to ghost beads are summed back to their owners by a
   reverse communication, in one slot per computing bead so that the sum has the same order on
   any number of ranks; the ghosts' velocities, orientations and material frames come with a
   forward communication at the start of each force evaluation.
------------------------------------------------------------------------- */

#include "fix_beadrod.h"

#include "atom.h"
#include "lammps_compat.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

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
#include <set>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// force/torque slots of a bead, by which bead computed the contribution (deterministic sums)
enum { FROM_PREV, SELF, FROM_NEXT, NSLOT };
constexpr int NFB = 6;    // fx fy fz tx ty tz
constexpr int NFWD = 16;    // v(3) omega(3) quat(4) e3(3) eta(3)
}    // namespace

/* ---------------------------------------------------------------------- */

FixBeadRod::FixBeadRod(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), axis(nullptr), carried(nullptr), bead(nullptr), orient(nullptr),
    fbuf(nullptr), frame(nullptr), nmax_buf(0)
{
  if (narg < 4) vf_lammps::missing_args(FLERR, "fix beadrod", error);

  youngs = utils::numeric(FLERR, arg[3], false, lmp);
  if (youngs <= 0.0) error->all(FLERR, "Fix beadrod Young's modulus must be > 0, got {}", arg[3]);

  double nu = 0.0;
  shear = -1.0;
  int have_nu = 0;
  tau = 0.0;
  scale_user[0] = scale_user[1] = scale_user[2] = 1.0;
  scale_axial = scale_bending = scale_torsion = 1.0;
  rest_straight = 0;
  rest_given = 0;
  restore_mode = -1;
  announced = 0;
  checked = 0;
  dtcheck = vf::StepRule::ERROR;
  strain_max = 0.05;
  speed_max = 0.0;
  guard = 0;
  axis_wanted = 0;
  links_ready = 0;

  int iarg = 4;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) vf_lammps::missing_args(FLERR, "fix beadrod " + key, error);
    const char *val = arg[iarg + 1];
    if (key == "nu") {
      nu = utils::numeric(FLERR, val, false, lmp);
      if (nu <= -1.0 || nu > 0.5)
        error->all(FLERR, "Fix beadrod Poisson's ratio nu must be in (-1, 0.5], got {}", val);
      have_nu = 1;
    } else if (key == "G") {
      shear = utils::numeric(FLERR, val, false, lmp);
      if (shear <= 0.0) error->all(FLERR, "Fix beadrod shear modulus G must be > 0, got {}", val);
    } else if (key == "rest") {
      if (strcmp(val, "geometry") == 0) rest_straight = 0;
      else if (strcmp(val, "straight") == 0) rest_straight = 1;
      else error->all(FLERR, "Fix beadrod rest must be geometry or straight, got {}", val);
      rest_given = 1;
    } else if (key == "damping") {
      tau = utils::numeric(FLERR, val, false, lmp);
      if (tau < 0.0) error->all(FLERR, "Fix beadrod damping time must be >= 0, got {}", val);
    } else if (key == "dtcheck") {
      if (strcmp(val, "error") == 0) dtcheck = vf::StepRule::ERROR;
      else if (strcmp(val, "warn") == 0) dtcheck = vf::StepRule::WARN;
      else if (strcmp(val, "auto") == 0) dtcheck = vf::StepRule::AUTO;
      else error->all(FLERR, "Fix beadrod dtcheck must be error, warn or auto, got {}", val);
    } else if (key == "strain/max" || key == "speed/max") {
      double b = 0.0;
      if (strcmp(val, "none") != 0) {
        b = utils::numeric(FLERR, val, false, lmp);
        if (!(b > 0.0))
          error->all(FLERR, "Fix beadrod {} must be > 0 or none, got {}", key, val);
      }
      if (key == "strain/max") strain_max = b;
      else speed_max = b;
    } else if (key == "scale/axial" || key == "scale/bending" || key == "scale/torsion") {
      const double f = utils::numeric(FLERR, val, false, lmp);
      if (f <= 0.0 || f > 1.0)
        error->all(FLERR, "Fix beadrod {} factor must be in (0, 1], got {}", key, val);
      if (key == "scale/axial") scale_user[0] = f;
      else if (key == "scale/bending") scale_user[1] = f;
      else scale_user[2] = f;
    } else {
      error->all(FLERR, "Unknown fix beadrod keyword {}", key);
    }
    iarg += 2;
  }
  if (have_nu && shear > 0.0) error->all(FLERR, "Fix beadrod takes nu or G, not both");
  if (!have_nu && shear <= 0.0)
    error->all(FLERR, "Fix beadrod needs the shear modulus: keyword G or nu");
  if (have_nu) shear = youngs / (2.0 * (1.0 + nu));

  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "Fix beadrod needs bonds: use atom_style bpm/sphere or hybrid bond sphere");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix beadrod needs per-atom radius, rmass, omega and torque: use atom_style "
                      "bpm/sphere, or hybrid bond sphere");
  // without per-atom quaternions (atom_style hybrid bond sphere, LAMMPS before the BPM package)
  // the fix carries the bead orientations and turns them every step (docs/engines.md)
#if VF_LAMMPS_ATOM_QUAT
  own_orient = atom->quat_flag ? 0 : 1;
#else
  own_orient = 1;
#endif
  if (atom->map_style == Atom::MAP_NONE) error->all(FLERR, "Fix beadrod needs an atom map");

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 7;
  global_freq = 1;
  extscalar = 1;
  extvector = -1;
  extlist = new int[size_vector];    // energies extensive, stable steps and strain intensive
  for (int k = 0; k < size_vector; k++) extlist[k] = k < 4 ? 1 : 0;
  energy_global_flag = 1;
  restart_peratom = 1;
  create_attribute = 1;
  comm_forward = NFWD;
  comm_reverse = NSLOT * NFB;
  maxexchange = NVAL + 4 * own_orient;
  nfibers = 0;
  natoms_known = nbonds_known = 0;
  rodmax = rodmin = 0.0;
  energy[0] = energy[1] = energy[2] = energy[3] = 0.0;
  energy_reduced = 0;
  strain_local = strain_all = 0.0;
  dt_stable[0] = dt_stable[1] = 0.0;

  grow_arrays(atom->nmax);
  if (own_orient)
    for (int i = 0; i < atom->nlocal; i++) set_orient_identity(i);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);

  capture_rest_state();
}

/* ---------------------------------------------------------------------- */

FixBeadRod::~FixBeadRod()
{
  if (vf_lammps::fix_by_id(modify, id)) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(bead);
  memory->destroy(orient);
  memory->destroy(axis);
  memory->destroy(carried);
  memory->destroy(fbuf);
  memory->destroy(frame);
  delete[] extlist;
  extlist = nullptr;
}

/* ---------------------------------------------------------------------- */

int FixBeadRod::setmask()
{
  return PRE_FORCE | POST_FORCE | MIN_POST_FORCE | (own_orient ? POST_INTEGRATE : 0);
}

/* ----------------------------------------------------------------------
   the bead orientations: the atoms' quaternions, or the ones this fix carries
------------------------------------------------------------------------- */

double **FixBeadRod::quat() const
{
#if VF_LAMMPS_ATOM_QUAT
  if (!own_orient) return atom->quat;
#endif
  return orient;
}

void FixBeadRod::set_orient_identity(int i)
{
  orient[i][0] = 1.0;
  orient[i][1] = orient[i][2] = orient[i][3] = 0.0;
}

// carried orientations: every bead of the group turns with its half-step angular velocity,
// after the integrator's kick and drift, as fix nve/bpm/sphere turns atom->quat
void FixBeadRod::post_integrate()
{
  double **omega = atom->omega;
  const int *mask = atom->mask;
  const double dt = update->dt;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) vf::richardson_turn(orient[i], omega[i], dt);
}

/* ----------------------------------------------------------------------
   the concatenation of every rank's values, in rank order, on every rank; offset: where this
   rank's values start
------------------------------------------------------------------------- */

template <class T>
std::vector<T> FixBeadRod::allgather(const std::vector<T> &in, int *offset)
{
  MPI_Datatype item;
  MPI_Type_contiguous((int) sizeof(T), MPI_BYTE, &item);
  MPI_Type_commit(&item);
  int n = (int) in.size();
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<T> out(displs.back() + counts.back());
  MPI_Allgatherv(in.data(), n, item, out.data(), counts.data(), displs.data(), item, world);
  MPI_Type_free(&item);
  if (offset) *offset = displs[comm->me];
  return out;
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

// the first failure of the rest state over the ranks (by RestError, then atom ID): error->all
void FixBeadRod::stop_on_failure(const vf::RestFailure &f)
{
  int code = (int) f.code, first = 0;
  if (f.code == vf::RestError::NONE) code = INT_MAX;
  MPI_Allreduce(&code, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == INT_MAX) return;
  long long v[4] = {(long long) f.code, f.bead, f.a, f.b};
  first_over_ranks(code == first ? (double) f.bead : HUGE_VAL, v);
  const vf::RestFailure g{(vf::RestError) v[0], v[1], v[2], v[3]};
  error->all(FLERR, "Fix beadrod " + vf::rest_error_text(g, group->names[igroup]));
}

namespace {
using vf::FiberItem;    // a bead of a fiber with its bonds (core rest_exchange.h)
// a bead (partner 0) or a bond end, on its way to the rank of its atom ID: bond partner-tag
// starts at a bead of molecule `fiber`
struct MoleculeItem {
  tagint tag, fiber, partner;
};
// a rod (seen from its bead a or b) or a bond between beads a < b, on its way to the rank of a
struct LinkItem {
  tagint a, b;
  int kind;    // vf::ROD_A, vf::ROD_B or vf::BOND
  int proc;    // the rank that holds it
};
constexpr int RENDEZVOUS_ALL2ALL = 1;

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

/* ----------------------------------------------------------------------
   Rest state (seed: "the initial state of the fiber's geometry at time 0"), computed by the
   core (rest_state.h) for whole fibers. By fiber: every fiber (molecule ID) goes to one rank
   (ID mod nprocs), which orders it and returns each bead's row to the bead's owner, so the
   memory per rank scales with the beads per rank. When the molecule IDs do not name the fibers
   (none, 0, a bond between two molecules, a molecule of two chains), every rank gathers the
   whole group instead and keeps its own beads' rows. Either gives the same rows, bit for bit.
------------------------------------------------------------------------- */

void FixBeadRod::capture_rest_state()
{
  const double start = MPI_Wtime();
  std::vector<int> local;    // the group's beads on this rank
  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < NVAL; k++) bead[i][k] = 0.0;
    if (atom->mask[i] & groupbit) local.push_back(i);
  }
  bigint n = (bigint) local.size(), nall = 0;
  MPI_Allreduce(&n, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nall == 0) error->all(FLERR, "Fix beadrod group {} has no atoms", group->names[igroup]);
  capture_base = capture_peak = local.capacity() * sizeof(int);

  std::string why = molecules_are_fibers(local);
  if (why.empty()) why = capture_by_fiber(local);
  if (!why.empty()) capture_gathered(local);

  double bytes = (double) capture_peak, bytes_max = 0.0, t = MPI_Wtime() - start, t_max = 0.0;
  MPI_Allreduce(&bytes, &bytes_max, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&t, &t_max, 1, MPI_DOUBLE, MPI_MAX, world);
  if (comm->me == 0)
    utils::logmesg(lmp, "fix beadrod {}: rest state {} on {} ranks in {:.3g} s, buffers of at "
                        "most {:.3g} MB per rank\n", id,
                   why.empty() ? "by fiber (molecule IDs)" : "gathered on every rank (" + why + ")",
                   comm->nprocs, t_max, bytes_max / 1048576.0);
  natoms_known = atom->natoms;
  nbonds_known = atom->nbonds;
}

/* ----------------------------------------------------------------------
   Whether the molecule IDs name the fibers: every bead has one (> 0) and no bond joins beads of
   two molecules (checked at the rank of the bond's second atom, by a rendezvous on atom IDs).
   Returns why not, or "" (collective).
------------------------------------------------------------------------- */

std::string FixBeadRod::molecules_are_fibers(const std::vector<int> &local)
{
  if (!atom->molecule_flag) return "the atom style has no molecule IDs";
  const tagint *mol = atom->molecule, *tag = atom->tag;
  long long v[4] = {0, 0, 0, 0};
  double key = HUGE_VAL;
  for (int i : local)
    if (mol[i] <= 0 && tag[i] < key) {
      key = (double) tag[i];
      v[0] = tag[i];
      v[1] = mol[i];
    }
  if (first_over_ranks(key, v)) return fmt::format("bead {} has molecule ID {}", v[0], v[1]);

  const int np = comm->nprocs;
  std::vector<MoleculeItem> items;
  std::vector<int> procs;
  for (int i : local) {
    items.push_back({tag[i], mol[i], 0});
    procs.push_back((int) (tag[i] % np));
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      const tagint j = atom->bond_atom[i][m];
      items.push_back({j, mol[i], tag[i]});
      procs.push_back((int) (j % np));
    }
  }
  rv_conflict[0] = rv_conflict[1] = rv_conflict[2] = rv_conflict[3] = 0;
  rv_bytes = 0;
  char *out = nullptr;
  comm->rendezvous(RENDEZVOUS_ALL2ALL, (int) items.size(), (char *) items.data(),
                   sizeof(MoleculeItem), 0, procs.data(), molecule_check, 0, out, 0, (void *) this);
  note_bytes(2 * items.capacity() * sizeof(MoleculeItem) + procs.capacity() * sizeof(int) + rv_bytes);
  key = rv_conflict[0] > 0 ? (double) rv_conflict[0] : HUGE_VAL;
  std::copy(rv_conflict, rv_conflict + 4, v);
  if (first_over_ranks(key, v))
    return fmt::format("the bond between beads {} and {} joins molecules {} and {}", v[0], v[1],
                       v[2], v[3]);
  return "";
}

// rendezvous: the beads of this rank's atom IDs and the bonds that end there; notes the bond
// joining two molecules with the lowest first bead
int FixBeadRod::molecule_check(int n, char *inbuf, int &flag, int *& /*proclist*/,
                               char *& /*outbuf*/, void *ptr)
{
  auto *fix = (FixBeadRod *) ptr;
  const auto *in = (const MoleculeItem *) inbuf;
  std::vector<std::pair<tagint, tagint>> molecule;    // (atom ID, molecule ID) of the beads here
  for (int k = 0; k < n; k++)
    if (in[k].partner == 0) molecule.emplace_back(in[k].tag, in[k].fiber);
  std::sort(molecule.begin(), molecule.end());
  for (int k = 0; k < n; k++) {
    if (in[k].partner == 0) continue;
    auto it = std::lower_bound(molecule.begin(), molecule.end(),
                               std::pair<tagint, tagint>{in[k].tag, 0});
    if (it == molecule.end() || it->first != in[k].tag || it->second == in[k].fiber) continue;
    const tagint a = std::min(in[k].tag, in[k].partner), b = std::max(in[k].tag, in[k].partner);
    if (fix->rv_conflict[0] == 0 || a < fix->rv_conflict[0]) {
      const bool fwd = a == in[k].partner;    // molecule of a first
      fix->rv_conflict[0] = a;
      fix->rv_conflict[1] = b;
      fix->rv_conflict[2] = fwd ? in[k].fiber : it->second;
      fix->rv_conflict[3] = fwd ? it->second : in[k].fiber;
    }
  }
  fix->rv_bytes = (bigint) n * sizeof(MoleculeItem) + molecule.capacity() * sizeof(molecule[0]);
  flag = 0;    // nothing goes back
  return 0;
}

/* ----------------------------------------------------------------------
   By fiber: beads and bonds to the rank of their molecule, rows back to the beads' owners, both
   ways grouped by rank (so the rendezvous makes no sorted copy). Returns why the molecule IDs do
   not name the fibers after all (a molecule of two chains), or "" with the rows filled in.
   Errors of the fibers stop the run (error->all).
------------------------------------------------------------------------- */

std::string FixBeadRod::capture_by_fiber(const std::vector<int> &local)
{
  const tagint *mol = atom->molecule, *tag = atom->tag;
  const int np = comm->nprocs;
  std::vector<FiberItem> pending;    // bonds beyond the first two of a bead
  std::vector<int> count(np, 0);
  auto item_of = [&](int i) {
    FiberItem it{};
    it.fiber = mol[i];
    it.tag = tag[i];
    it.proc = comm->me;
    domain->unmap(atom->x[i], atom->image[i], it.x);
    for (int k = 0; k < 4; k++) it.quat[k] = quat()[i][k];
    it.radius = atom->radius[i];
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;    // turned off: no rod
      if (it.nbond == 2) {
        pending.push_back(it);
        it.proc = -1;
        it.nbond = 0;
      }
      it.partner[it.nbond++] = atom->bond_atom[i][m];
    }
    return it;
  };
  std::vector<FiberItem> items;
  for (int i : local) items.push_back(item_of(i));
  items.insert(items.end(), pending.begin(), pending.end());
  std::vector<FiberItem>().swap(pending);
  for (const auto &it : items) count[it.fiber % np]++;
  {    // grouped by destination rank
    std::vector<int> offset(np, 0);
    for (int p = 1; p < np; p++) offset[p] = offset[p - 1] + count[p - 1];
    std::vector<FiberItem> grouped(items.size());
    for (const auto &it : items) grouped[offset[it.fiber % np]++] = it;
    items.swap(grouped);
  }
  rv_failure = vf::RestFailure{};
  rv_split[0] = rv_split[1] = rv_split[2] = rv_split[3] = 0;
  rv_nchains = 0;
  rv_rodmax = 0.0;
  rv_rodmin = HUGE_VAL;
  rv_bytes = 0;
  char *out = nullptr;
  const int nout = comm->rendezvous(RENDEZVOUS_ALL2ALL, (int) items.size(), (char *) items.data(),
                                    sizeof(FiberItem), 1, count.data(), fiber_rows, 1, out,
                                    (1 + NVAL) * sizeof(double), (void *) this);
  // the items and what the rendezvous rank holds: first the items it got, the rows it made and
  // its work space, then the rows on their way back
  note_bytes(items.capacity() * sizeof(FiberItem) +
             std::max(rv_bytes, rv_rowbytes + (bigint) (nout * (1 + NVAL) * sizeof(double))));
  std::vector<FiberItem>().swap(items);

  long long v[4];
  std::copy(rv_split, rv_split + 4, v);
  if (first_over_ranks(rv_split[0] > 0 ? (double) rv_split[0] : HUGE_VAL, v)) {
    memory->sfree(out);
    return fmt::format("molecule {} holds {} chains", v[0], v[1]);
  }
  stop_on_failure(rv_failure);

  std::vector<std::pair<tagint, int>> owner(local.size());    // (atom ID, local index)
  for (size_t b = 0; b < local.size(); b++) owner[b] = {tag[local[b]], local[b]};
  std::sort(owner.begin(), owner.end());
  const double *rows = (const double *) out;
  for (int k = 0; k < nout; k++) {
    const double *r = rows + (bigint) k * (1 + NVAL);
    auto it = std::lower_bound(owner.begin(), owner.end(),
                               std::pair<tagint, int>{(tagint) r[0], -1});
    if (it == owner.end() || it->first != (tagint) r[0])
      error->one(FLERR, "Fix beadrod {}: rest state of bead {} came to the wrong rank", id,
                 (tagint) r[0]);
    std::copy(r + 1, r + 1 + NVAL, bead[it->second]);
  }
  memory->sfree(out);
  if (nout != (int) local.size())
    error->one(FLERR, "Fix beadrod {}: {} of {} beads got no rest state", id,
               (int) local.size() - nout, (int) local.size());
  MPI_Allreduce(&rv_nchains, &nfibers, 1, MPI_INT, MPI_SUM, world);
  MPI_Allreduce(&rv_rodmax, &rodmax, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&rv_rodmin, &rodmin, 1, MPI_DOUBLE, MPI_MIN, world);
  return "";
}

// rendezvous: whole fibers; orders each and returns a row (atom ID, NVAL values) per bead,
// grouped by the rank that owns the bead (core vf::fiber_rows)
int FixBeadRod::fiber_rows(int n, char *inbuf, int &flag, int *&proclist, char *&outbuf,
                           void *ptr)
{
  static_assert(NVAL == vf::REST_NVAL, "the per-bead state is the core's packed row");
  auto *fix = (FixBeadRod *) ptr;
  const auto *in = (const FiberItem *) inbuf;
  const int np = fix->comm->nprocs;
  const std::vector<int> count = vf::rows_per_owner(in, n, np);
  fix->memory->create(proclist, np, "beadrod:proclist");    // rows per owner
  bigint nbeads = 0;
  for (int p = 0; p < np; p++) {
    proclist[p] = count[p];
    nbeads += count[p];
  }
  const bigint rowbytes = nbeads * vf::REST_ROW * sizeof(double);
  outbuf = (char *) fix->memory->smalloc(rowbytes, "beadrod:rows");
  const vf::MinimumImage min_image = [fix](double d[3]) {
    vf_lammps::minimum_image(fix->domain, FLERR, d);
  };
  const vf::FiberRowStats s =
      vf::fiber_rows(in, n, np, fix->rest_straight, min_image, (double *) outbuf);
  fix->rv_failure = s.failure;
  fix->rv_split[0] = s.split_fiber;
  fix->rv_split[1] = s.split_chains;
  fix->rv_nchains = s.nchains;
  fix->rv_rodmax = s.rodmax;
  fix->rv_rodmin = s.rodmin;
  fix->rv_bytes = (bigint) n * sizeof(FiberItem) + rowbytes + (bigint) s.bytes;
  fix->rv_rowbytes = rowbytes;
  flag = 2;    // new output datums
  return (int) nbeads;
}

/* ----------------------------------------------------------------------
   Gathered: every rank holds the whole group's beads and bonds and keeps its own beads' rows
------------------------------------------------------------------------- */

void FixBeadRod::capture_gathered(const std::vector<int> &local)
{
  const tagint *tag = atom->tag;
  std::vector<vf::RestBead> mine;
  std::vector<int64_t> bonds;
  for (int i : local) {
    vf::RestBead b{};
    b.tag = tag[i];
    domain->unmap(atom->x[i], atom->image[i], b.x);
    for (int k = 0; k < 4; k++) b.quat[k] = quat()[i][k];
    b.radius = atom->radius[i];
    mine.push_back(b);
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;    // turned off: no rod
      bonds.push_back(tag[i]);
      bonds.push_back(atom->bond_atom[i][m]);
    }
  }
  int offset = 0;
  const std::vector<vf::RestBead> all = allgather(mine, &offset);
  const std::vector<int64_t> allbonds = allgather(bonds);
  const vf::MinimumImage min_image = [this](double d[3]) {
    vf_lammps::minimum_image(domain, FLERR, d);
  };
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
  if (!announced) restore_from_restart();    // first run after the fix was defined

  // the rest rod lengths come from the per-bead state (captured or restored)
  double lmax = 0.0, lmin = HUGE_VAL;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && bead[i][NEXT] != 0.0) {
      lmax = std::max(lmax, bead[i][LNEXT]);
      lmin = std::min(lmin, bead[i][LNEXT]);
    }
  MPI_Allreduce(&lmax, &rodmax, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&lmin, &rodmin, 1, MPI_DOUBLE, MPI_MIN, world);

  const double cut = comm->get_comm_cutoff();
  if (cut < 1.2 * rodmax)
    error->all(FLERR, "Fix beadrod needs a ghost cutoff of at least 1.2 x the longest rod ({} m), "
                      "have {} m: use comm_modify cutoff", 1.2 * rodmax, cut);

  // carried orientations turn with the omega of the integrator's half step: before any other
  // fix changes omega after the integration (fix wall/mesh impacts); another fix beadrod (one
  // per material) turns its own beads and leaves omega alone
  if (own_orient)
    for (int k = 0; k < modify->nfix && modify->fix[k] != this; k++)
      if ((modify->fmask[k] & POST_INTEGRATE) && strcmp(modify->fix[k]->style, "beadrod") != 0)
        error->all(FLERR, "Fix beadrod {} carries the bead orientations (the atom style has no "
                          "quaternion) and must turn them before fix {} ({}) acts after the "
                          "integration: define fix beadrod first", id, modify->fix[k]->id,
                   modify->fix[k]->style);

  // two fixes on the same bead would each pass their own time-step check and together
  // exceed it: one fix beadrod per fiber
  for (const auto &f : vf_lammps::fixes_by_style(modify, "^beadrod$")) {
    if (f == this) continue;
    bigint mine = 0, shared = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & f->groupbit)) mine++;
    MPI_Allreduce(&mine, &shared, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (shared > 0)
      error->all(FLERR, "Fix beadrod {} (group {}) and fix beadrod {} (group {}) share {} atoms: "
                        "a bead belongs to one fix beadrod only (their stiffnesses would add up "
                        "and each time-step check would miss the other)", id,
                 group->names[igroup], f->id, group->names[f->igroup], shared);
  }
}

/* ----------------------------------------------------------------------
   After read_restart the per-bead state of the file replaces the one captured when the fix
   was defined (unpack_restart). Honour the rest keyword of the new command: `rest straight`
   straightens a restored geometry rest state; `rest geometry` cannot recover a geometry that a
   straight rest state never stored. Then report what the rest state is.
------------------------------------------------------------------------- */

void FixBeadRod::restore_from_restart()
{
  int mode = -1;
  MPI_Allreduce(&restore_mode, &mode, 1, MPI_INT, MPI_MAX, world);
  restore_mode = -1;
  std::string how = "captured when the fix was defined";
  if (mode >= 0) {
    how = "restored from the restart file";
    if (rest_given && !rest_straight && mode == 1)
      error->all(FLERR, "Fix beadrod {}: the restart file holds a straight rest state; rest "
                        "geometry cannot recover the geometry it replaced: drop the rest keyword, "
                        "or use a new fix ID to capture the current geometry", id);
    if (rest_given && rest_straight && mode == 0) {
      for (int i = 0; i < atom->nlocal; i++)
        for (int k : {D0X, D0Y, D0Z, PHI0}) bead[i][k] = 0.0;
      how = "restored from the restart file and made straight (rest straight)";
    }
    if (!rest_given) rest_straight = mode;
    // fibers: beads that start a chain
    int n = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && bead[i][PREV] == 0.0 && bead[i][NEXT] != 0.0) n++;
    MPI_Allreduce(&n, &nfibers, 1, MPI_INT, MPI_SUM, world);
    natoms_known = -1;    // check the topology against the restored state
    checked = 0;
  }
  const bigint nbeads = group->count(igroup);    // collective
  if (comm->me == 0)
    utils::logmesg(lmp, "fix beadrod: {} fibers, {} beads, rest state {} ({}), E = {} G = {}\n",
                   nfibers, nbeads, rest_straight ? "straight" : "geometry", how,
                   youngs, shear);
  announced = 1;
}

/* ----------------------------------------------------------------------
   The fibers must still be the chains whose rest state the fix holds. A rod whose partner
   bead is gone (deleted, lost, out of the group) or whose bond was deleted is removed and the
   fiber is cut there: the pieces are fibers with their rest states (cut_rod). A new bond
   between beads stops the run (a new rod has no rest state); an atom created outside the
   fibers carries no rods and is ignored. Returns whether rods were removed. Checked pair by
   pair at the rank of the pair's first atom ID (rendezvous), so no rank holds the whole group.
------------------------------------------------------------------------- */

bool FixBeadRod::check_topology()
{
  links_ready = 0;    // a cut changes the partners
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const int np = comm->nprocs;
  // every rod as seen from each of its beads, and every bond between two beads of the group,
  // to the rank of the pair's first atom ID: the memory per rank scales with its beads
  std::vector<LinkItem> items;
  std::vector<int> procs;
  auto add = [&](tagint t, tagint u, int kind_low, int kind_high) {
    const tagint a = std::min(t, u), b = std::max(t, u);
    items.push_back({a, b, t == a ? kind_low : kind_high, comm->me});
    procs.push_back((int) (a % np));
  };
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int side : {PREV, NEXT})
      if (bead[i][side] != 0.0) add(tag[i], (tagint) bead[i][side], vf::ROD_A, vf::ROD_B);
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      const int j = atom->map(atom->bond_atom[i][m]);
      if (j >= 0 && (mask[j] & groupbit)) add(tag[i], atom->bond_atom[i][m], vf::BOND, vf::BOND);
    }
  }
  rv_newbond[0] = rv_newbond[1] = rv_newbond[2] = rv_newbond[3] = 0;
  rv_cut[0] = rv_cut[1] = rv_cut[2] = rv_cut[3] = 0;
  rv_ncut = 0;
  char *out = nullptr;
  const int nout = comm->rendezvous(RENDEZVOUS_ALL2ALL, (int) items.size(), (char *) items.data(),
                                    sizeof(LinkItem), 0, procs.data(), link_check, 0, out,
                                    sizeof(LinkItem), (void *) this);
  std::vector<LinkItem>().swap(items);

  long long v[4];
  std::copy(rv_newbond, rv_newbond + 4, v);
  if (first_over_ranks(rv_newbond[0] > 0 ? (double) rv_newbond[0] : HUGE_VAL, v)) {
    memory->sfree(out);
    error->all(FLERR, "Fix beadrod {}: a new bond joins beads {} and {} since the rest state was "
                      "captured, and a new rod has no rest state: unfix the fix and define it "
                      "again to capture a new one", id, v[0], v[1]);
  }
  int ncut = 0;
  MPI_Allreduce(&rv_ncut, &ncut, 1, MPI_INT, MPI_SUM, world);
  if (ncut > 0) {
    const auto *cut = (const LinkItem *) out;
    for (int k = 0; k < nout; k++)
      for (tagint t : {cut[k].a, cut[k].b}) {
        const int i = atom->map(t);
        if (i < 0 || i >= nlocal || !(mask[i] & groupbit)) continue;
        const tagint u = t == cut[k].a ? cut[k].b : cut[k].a;
        for (int side : {PREV, NEXT})
          if ((tagint) bead[i][side] == u) cut_rod(bead[i], side);
      }
    std::copy(rv_cut, rv_cut + 4, v);
    first_over_ranks(rv_cut[0] > 0 ? (double) rv_cut[0] : HUGE_VAL, v);
    const std::string first =
        v[2] == 0 ? fmt::format("the bond of the rod between beads {} and {} was deleted", v[0], v[1])
                  : fmt::format("bead {}, the rod partner of bead {}, is gone (deleted, lost or "
                                "removed from group {})", v[2], v[2] == v[0] ? v[1] : v[0],
                                group->names[igroup]);
    int n = 0;
    for (int i = 0; i < nlocal; i++)
      if ((mask[i] & groupbit) && bead[i][PREV] == 0.0 && bead[i][NEXT] != 0.0) n++;
    MPI_Allreduce(&n, &nfibers, 1, MPI_INT, MPI_SUM, world);
    if (comm->me == 0)
      utils::logmesg(lmp, "fix beadrod {}: {} rods removed ({}{}): the fibers are cut there and "
                          "keep their rest states; now {} fibers\n", id, ncut, first,
                     ncut > 1 ? ", ..." : "", nfibers);
    checked = 0;    // the time-step check is redone
  }
  memory->sfree(out);
  natoms_known = atom->natoms;
  nbonds_known = atom->nbonds;
  return ncut > 0;
}

// rendezvous: the rods and bonds of the pairs whose first atom ID maps here. A rod stays when
// both its beads hold it and a bond joins them; a bond without a rod is new. Returns the rods
// to cut to the ranks that hold them; notes the first cut and the first new bond (lowest pair).
int FixBeadRod::link_check(int n, char *inbuf, int &flag, int *&proclist, char *&outbuf,
                           void *ptr)
{
  auto *fix = (FixBeadRod *) ptr;
  const auto *in = (const LinkItem *) inbuf;
  std::vector<int> order(n);
  for (int k = 0; k < n; k++) order[k] = k;
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    return in[x].a < in[y].a || (in[x].a == in[y].a && in[x].b < in[y].b);
  });
  std::vector<LinkItem> back;
  std::vector<int> dest;
  for (int first = 0, last = 0; first < n; first = last) {
    const tagint a = in[order[first]].a, b = in[order[first]].b;
    int kinds = 0;
    for (last = first; last < n && in[order[last]].a == a && in[order[last]].b == b; last++)
      kinds |= in[order[last]].kind;
    const vf::LinkFate fate = vf::link_fate(kinds);
    if (fate == vf::LinkFate::NEW_BOND) {
      if (fix->rv_newbond[0] == 0 || a < fix->rv_newbond[0] ||
          (a == fix->rv_newbond[0] && b < fix->rv_newbond[1])) {
        fix->rv_newbond[0] = a;
        fix->rv_newbond[1] = b;
      }
      continue;
    }
    if (fate == vf::LinkFate::INTACT) continue;
    fix->rv_ncut++;    // rods cut
    const tagint gone = fate == vf::LinkFate::A_GONE ? a : fate == vf::LinkFate::B_GONE ? b : 0;
    if (fix->rv_cut[0] == 0 || a < fix->rv_cut[0] ||
        (a == fix->rv_cut[0] && b < fix->rv_cut[1])) {
      fix->rv_cut[0] = a;
      fix->rv_cut[1] = b;
      fix->rv_cut[2] = gone;
    }
    for (int k = first; k < last; k++)
      if (in[order[k]].kind != vf::BOND) {
        back.push_back({a, b, 0, in[order[k]].proc});
        dest.push_back(in[order[k]].proc);
      }
  }
  const int nout = (int) back.size();
  fix->memory->create(proclist, std::max(nout, 1), "beadrod:proclist");
  std::copy(dest.begin(), dest.end(), proclist);
  outbuf = (char *) fix->memory->smalloc(std::max(nout, 1) * sizeof(LinkItem), "beadrod:cuts");
  if (nout > 0) memcpy(outbuf, back.data(), nout * sizeof(LinkItem));
  flag = 2;    // new output datums
  return nout;
}

// remove the rod on one side (PREV or NEXT) of a bead (core rest_state.h: vf::cut_rod)
void FixBeadRod::cut_rod(double *row, int side)
{
  vf::RestRow r = load_row(row);
  vf::cut_rod(r, side == NEXT);
  store_row(r, row);
}

/* ---------------------------------------------------------------------- */

// the topology is checked before any force of the run, so that the bead axes offered to
// fluid-load fixes (extract) and the loads see the same fibers
void FixBeadRod::setup_pre_force(int /*vflag*/)
{
  check_topology();
  if (axis_wanted) refresh_axes();
}

void FixBeadRod::setup(int /*vflag*/)
{
  check_timestep();
  compute();
}

// atoms or bonds added or removed during a run (fix evaporate, bond/break, ...): collective,
// as every rank sees the same totals
void FixBeadRod::pre_force(int /*vflag*/)
{
  if (atom->natoms != natoms_known || atom->nbonds != nbonds_known)
    if (check_topology()) check_timestep();    // fibers cut during the run
  if (axis_wanted) refresh_axes();
}

void FixBeadRod::min_setup(int /*vflag*/)
{
  check_topology();
  compute();
}

void FixBeadRod::post_force(int /*vflag*/)
{
  compute();
}

void FixBeadRod::min_post_force(int /*vflag*/)
{
  compute();
}

/* ----------------------------------------------------------------------
   local index of the closest image of bead i's rod partner (which = PREV or NEXT), or -1
------------------------------------------------------------------------- */

int FixBeadRod::partner(int i, int which)
{
  const tagint t = (tagint) bead[i][which];
  if (t == 0) return -1;
  const int j = atom->map(t);
  if (j < 0 || j >= atom->nlocal + atom->nghost)
    error->one(FLERR, "Fix beadrod bead {} cannot see its rod partner {} at step {}: the two are "
                      "farther apart than the ghost cutoff ({} m, {} x the longest rest rod): the "
                      "rod has stretched that far (an unstable run: check the time step and the "
                      "loads) or comm_modify cutoff is too small", atom->tag[i], t,
               update->ntimestep, comm->get_comm_cutoff(), comm->get_comm_cutoff() / rodmax);
  // without periodic boundaries a bead has one copy on a rank: the closest image is j itself
  return domain->xperiodic || domain->yperiodic || domain->zperiodic ? domain->closest_image(i, j)
                                                                     : j;
}

/* ----------------------------------------------------------------------
   For fluid-load fixes (extract "bead_axis", "bead_length"; docs/fix_beadrod.md): the unit
   tangent of each owned bead, the chord of its neighbours (its rod at a fiber end), the same
   tangent the bead alignment uses, and the fiber length it carries (half of each adjacent rest
   rod). Beads with no rod (not on a fiber, or outside the group) get zeros. Refreshed before
   the forces of every step, after the topology check, so any fix order sees this step's axes.
------------------------------------------------------------------------- */

void FixBeadRod::refresh_axes()
{
  double **x = atom->x;
  links.assign(2 * (size_t) atom->nlocal, -1);
  for (int i = 0; i < atom->nlocal; i++) {
    axis[i][0] = axis[i][1] = axis[i][2] = 0.0;
    carried[i] = 0.0;
    if (!(atom->mask[i] & groupbit) || !on_fiber(i)) continue;
    const int h = partner(i, PREV), j = partner(i, NEXT);
    links[2 * i] = h;
    links[2 * i + 1] = j;
    vf::sub3(x[j >= 0 ? j : i], x[h >= 0 ? h : i], axis[i]);
    vf::normalize3(axis[i]);
    carried[i] = 0.5 * (bead[i][LPREV] + bead[i][LNEXT]);
  }
  links_ready = 1;
}

// dim 2: per-atom array (3 columns), dim 1: per-atom vector or global vector (dt_stable, 2)
void *FixBeadRod::extract(const char *name, int &dim)
{
  // both are filled from the next force evaluation on (setup_pre_force)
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
  return nullptr;
}

/* ----------------------------------------------------------------------
   Guards (docs/fix_beadrod.md, "Guards"): a run that has gone wrong stops instead of producing
   numbers. The strain of every rod is checked at every force evaluation of a run (the rod's
   owner, no communication), the bead speeds too when speed/max is set.
------------------------------------------------------------------------- */

std::string FixBeadRod::likely_cause() const
{
  return fmt::format("timestep {} s, accepted step {:.6g} s ({}), stiffness scales axial {:.6g} "
                     "torsion {:.6g}: most likely an unstable run (a time step above the stable "
                     "step with dtcheck warn, or axial/torsion springs softened by dtcheck auto "
                     "or scale/* so far that they no longer hold the fiber together); use a "
                     "smaller timestep or less softening", update->dt, dt_stable[0],
                     limiting.empty() ? "not checked" : limiting, scale_axial, scale_torsion);
}

void FixBeadRod::check_strain(int i, int j)
{
  double d[3];
  vf::sub3(atom->x[j], atom->x[i], d);
  const double l0 = bead[i][LNEXT];
  const double strain = (vf::len3(d) - l0) / l0;
  strain_local = std::max(strain_local, std::fabs(strain));
  if (strain_max > 0.0 && !(std::fabs(strain) <= strain_max))    // NaN too
    error->one(FLERR, "Fix beadrod {}: the rod between beads {} and {} has strain {:.4g} "
                      "(length {:.6g} m, rest {:.6g} m) at step {}, beyond strain/max {:g}; {} "
                      "(strain/max none switches this check off)", id, atom->tag[i],
               (tagint) bead[i][NEXT], strain, vf::len3(d), l0, update->ntimestep, strain_max,
               likely_cause());
}

void FixBeadRod::check_speed()
{
  if (!(speed_max > 0.0)) return;
  double **v = atom->v;
  const double v2max = speed_max * speed_max;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double v2 = vf::dot3(v[i], v[i]);
    if (!(v2 <= v2max))    // NaN too
      error->one(FLERR, "Fix beadrod {}: bead {} moves at {:.6g} m/s at step {}, beyond "
                        "speed/max {:g} m/s; {} (speed/max none switches this check off)", id,
                 atom->tag[i], std::sqrt(v2), update->ntimestep, speed_max, likely_cause());
  }
}

// per-step work arrays for owned + ghost beads
void FixBeadRod::grow_buffers(int nall)
{
  if (nall <= nmax_buf) return;
  nmax_buf = atom->nmax;
  memory->destroy(fbuf);
  memory->destroy(frame);
  memory->create(fbuf, nmax_buf, NSLOT * NFB, "beadrod:fbuf");
  memory->create(frame, nmax_buf, 6, "beadrod:frame");
}

/* ---------------------------------------------------------------------- */

void FixBeadRod::compute()
{
  // topology changed since pre_force (minimization has none): collective
  if (atom->natoms != natoms_known || atom->nbonds != nbonds_known)
    if (check_topology()) check_timestep();    // fibers cut during the run
  guard = 1;
  strain_local = 0.0;
  strain_all = -1.0;    // reduced on request (f_ID[7])
  evaluate();
  guard = 0;
  check_speed();

  // the three slots are summed in a fixed order: the same result on any number of ranks
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *b = fbuf[i];
    for (int k = 0; k < 3; k++) {
      f[i][k] += (b[k] + b[NFB + k]) + b[2 * NFB + k];
      torque[i][k] += (b[3 + k] + b[NFB + 3 + k]) + b[2 * NFB + 3 + k];
    }
  }
}

// all loads of the fibers into fbuf (owned beads, after the reverse communication) and the
// elastic energies of this rank; atom->f and atom->torque are not touched
void FixBeadRod::evaluate()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  grow_buffers(nall);
  vf_lammps::forward_comm(comm, this);
  double **x = atom->x, **v = atom->v, **omega = atom->omega, **quat = this->quat();
  for (int i = 0; i < nall; i++) {
    for (int k = 0; k < NSLOT * NFB; k++) fbuf[i][k] = 0.0;
    vf::material_frame(quat[i], &bead[i][E3X], &bead[i][ETAX], frame[i], frame[i] + 3);
  }
  auto state = [&](int k) {
    return vf::RodState{x[k], v[k], omega[k], quat[k], frame[k], frame[k] + 3};
  };
  const int *mask = atom->mask;
  const vf::FiberMaterial mat{youngs, shear, tau, scale_axial, scale_bending, scale_torsion};
  energy[0] = energy[1] = energy[2] = energy[3] = 0.0;

  // the partners found by this step's refresh_axes (pre_force), if any
  const bool linked = links_ready && links.size() == 2 * (size_t) nlocal;
  links_ready = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !on_fiber(i)) continue;
    const double *row = bead[i];
    const int j = linked ? links[2 * i + 1] : partner(i, NEXT);
    const int h = linked ? links[2 * i] : partner(i, PREV);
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

  vf_lammps::reverse_comm(comm, this);
  energy_reduced = 0;
}

/* ----------------------------------------------------------------------
   Time-step safety (docs/fix_beadrod.md; core stability.h): the highest mode of the
   mass-scaled stiffness by Lanczos iterations on central differences of the fix's own loads
   at the current configuration, so every coupling (bending offsets turning with their bead,
   transported torsion frames, alignment springs) is in it. This glue supplies the beads, the
   reductions over ranks and the load evaluation.
------------------------------------------------------------------------- */

// the highest mode with the stiffness factors sa, sb, st (left in place)
vf::StiffnessMode FixBeadRod::highest_mode(double sa, double sb, double st)
{
  scale_axial = sa;
  scale_bending = sb;
  scale_torsion = st;
  const double tau_run = tau;
  tau = 0.0;    // the stiffness alone (the damping enters through stable_dt)
  grow_buffers(atom->nlocal + atom->nghost);

  std::vector<int> dofs;
  vf::StiffnessProbe probe;
  double **q = quat();
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && on_fiber(i)) {
      dofs.push_back(i);
      probe.tag.push_back(atom->tag[i]);
      probe.x.push_back(atom->x[i]);
      probe.quat.push_back(q[i]);
      probe.mass.push_back(atom->rmass[i]);
      probe.radius.push_back(atom->radius[i]);
    }
  probe.rodmin = rodmin;
  probe.sum = [&](double *v, int n) {
    const std::vector<double> in(v, v + n);
    MPI_Allreduce(in.data(), v, n, MPI_DOUBLE, MPI_SUM, world);
  };
  probe.max = [&](double v) {
    double out = 0.0;
    MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, MPI_MAX, world);
    return out;
  };
  probe.evaluate = [&](double *load, double e[4]) {
    comm->forward_comm();    // ghost positions
    evaluate();
    MPI_Allreduce(energy, e, 4, MPI_DOUBLE, MPI_SUM, world);
    for (size_t a = 0; a < dofs.size(); a++) {
      const double *b = fbuf[dofs[a]];
      for (int k = 0; k < 6; k++) load[6 * a + k] = (b[k] + b[NFB + k]) + b[2 * NFB + k];
    }
  };
  const vf::StiffnessMode m = vf::highest_mode(probe);
  comm->forward_comm();    // restore the ghost positions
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
    if (comm->me == 0)
      for (const auto &note : c.notes) utils::logmesg(lmp, note);
    if (!c.error.empty()) error->all(FLERR, c.error);
    if (!c.warning.empty() && comm->me == 0) error->warning(FLERR, c.warning);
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
  if (comm->me == 0) utils::logmesg(lmp, vf::step_report(dt_stable, limiting, dt, scale));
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
  if (own_orient) memory->grow(orient, nmax, 4, "beadrod:orient");
  memory->grow(axis, nmax, 3, "beadrod:axis");
  memory->grow(carried, nmax, "beadrod:carried");
}

// an atom created after the fix was defined belongs to no fiber: no rods, no loads
void FixBeadRod::set_arrays(int i)
{
  for (int k = 0; k < NVAL; k++) bead[i][k] = 0.0;
  if (own_orient) set_orient_identity(i);
}

void FixBeadRod::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NVAL; k++) bead[j][k] = bead[i][k];
  if (own_orient)
    for (int k = 0; k < 4; k++) orient[j][k] = orient[i][k];
}

int FixBeadRod::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NVAL; k++) buf[k] = bead[i][k];
  if (own_orient)
    for (int k = 0; k < 4; k++) buf[NVAL + k] = orient[i][k];
  return NVAL + 4 * own_orient;
}

int FixBeadRod::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NVAL; k++) bead[nlocal][k] = buf[k];
  if (own_orient)
    for (int k = 0; k < 4; k++) orient[nlocal][k] = buf[NVAL + k];
  return NVAL + 4 * own_orient;
}

// restart: the per-bead row, the rest mode (0 geometry, 1 straight) of the state and, when the
// fix carries them, the bead orientation
int FixBeadRod::pack_restart(int i, double *buf)
{
  const int size = size_restart(0);
  buf[0] = size;
  for (int k = 0; k < NVAL; k++) buf[k + 1] = bead[i][k];
  buf[NVAL + 1] = rest_straight;
  if (own_orient)
    for (int k = 0; k < 4; k++) buf[NVAL + 2 + k] = orient[i][k];
  return size;
}

void FixBeadRod::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int size = static_cast<int>(extra[nlocal][m]);
  if (size != size_restart(0))
    error->one(FLERR, "Fix beadrod {}: the restart file holds {} values per bead, this version "
                      "with {} needs {}: it was written by another version of the fix or with "
                      "another atom style", id, size - 1,
               own_orient ? "carried bead orientations" : "atom quaternions", size_restart(0) - 1);
  m++;
  for (int k = 0; k < NVAL; k++) bead[nlocal][k] = extra[nlocal][m++];
  restore_mode = static_cast<int>(extra[nlocal][m++]);
  if (own_orient)
    for (int k = 0; k < 4; k++) orient[nlocal][k] = extra[nlocal][m++];
}

int FixBeadRod::size_restart(int /*nlocal*/)
{
  return NVAL + 2 + 4 * own_orient;
}

int FixBeadRod::maxsize_restart()
{
  return size_restart(0);
}

/* ---------------------------------------------------------------------- */

int FixBeadRod::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    for (int d = 0; d < 3; d++) buf[m++] = atom->v[j][d];
    for (int d = 0; d < 3; d++) buf[m++] = atom->omega[j][d];
    for (int d = 0; d < 4; d++) buf[m++] = quat()[j][d];
    for (int d = 0; d < 6; d++) buf[m++] = bead[j][E3X + d];
  }
  return m;
}

void FixBeadRod::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    for (int d = 0; d < 3; d++) atom->v[i][d] = buf[m++];
    for (int d = 0; d < 3; d++) atom->omega[i][d] = buf[m++];
    for (int d = 0; d < 4; d++) quat()[i][d] = buf[m++];
    for (int d = 0; d < 6; d++) bead[i][E3X + d] = buf[m++];
  }
}

int FixBeadRod::pack_reverse_comm(int n, int first, double *buf)
{
  const int nv = NSLOT * NFB;
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < nv; k++) buf[m++] = fbuf[i][k];
  return m;
}

void FixBeadRod::unpack_reverse_comm(int n, int *list, double *buf)
{
  const int nv = NSLOT * NFB;
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int d = 0; d < nv; d++) fbuf[list[k]][d] += buf[m++];
}

double FixBeadRod::memory_usage()
{
  return (double) atom->nmax * (NVAL + 4 * own_orient) * sizeof(double) +
      (double) nmax_buf * (NSLOT * NFB + 6) * sizeof(double);
}
