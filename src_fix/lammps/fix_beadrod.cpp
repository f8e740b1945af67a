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
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include "beadrod.h"
#include "beadrod_book.h"
#include "beadrod_options.h"
#include "fiber_loads.h"
#include "fiber_terms.h"
#include "fiber_topology.h"
#include "orientation.h"
#include "rest_exchange.h"
#include "rest_state.h"
#include "stability.h"
#include "vec3.h"
#include "vf_mpi.h"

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
constexpr int NFWD = 16;    // v(3) omega(3) quat(4) e3(3) eta(3)
}    // namespace

/* ---------------------------------------------------------------------- */

FixBeadRod::FixBeadRod(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), axis(nullptr), carried(nullptr), bead(nullptr), orient(nullptr),
    fbuf(nullptr), frame(nullptr), nmax_buf(0)
{
  const vf::ArgError e = vf::parse_beadrod(narg - 3, arg + 3, [&](const char *str) {
    return utils::numeric(FLERR, str, false, lmp);
  }, opt);
  if (!e.missing.empty()) vf_lammps::missing_args(FLERR, e.missing, error);
  if (!e.ok()) error->all(FLERR, e.message);
  mat = vf::FiberMaterial{opt.youngs, opt.shear, opt.tau, 1.0, 1.0, 1.0};
  restore_mode = -1;
  announced = 0;
  axis_wanted = 0;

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
  comm_reverse = vf::LOAD_VALUES;
  maxexchange = NVAL + 4 * own_orient;
  nfibers = 0;
  natoms_known = nbonds_known = 0;
  rodmax = rodmin = 0.0;

  grow_arrays(atom->nmax);
  if (own_orient)
    for (int i = 0; i < atom->nlocal; i++) vf::set_identity(orient[i]);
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

// carried orientations: every bead of the group turns with its half-step angular velocity,
// after the integrator's kick and drift, as fix nve/bpm/sphere turns atom->quat
void FixBeadRod::post_integrate()
{
  vf::turn_beads(orient, atom->omega, atom->mask, groupbit, atom->nlocal, update->dt);
}

// the peak memory of the rest-state capture: its local buffers and those of one step
void FixBeadRod::note_bytes(bigint step)
{
  capture_peak = std::max(capture_peak, capture_base + step);
}

// the first failure of the rest state over the ranks (by RestError, then atom ID): error->all
void FixBeadRod::stop_on_failure(const vf::RestFailure &f)
{
  const vf::RestFailure g = vf_mpi::first_failure(world, f);
  if (g.code != vf::RestError::NONE)
    error->all(FLERR, "Fix beadrod " + vf::rest_error_text(g, group->names[igroup]));
}

namespace {
constexpr int RENDEZVOUS_ALL2ALL = 1;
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

  const double bytes_max = vf_mpi::largest(world)((double) capture_peak);
  const double t_max = vf_mpi::largest(world)(MPI_Wtime() - start);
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
  const int np = comm->nprocs;
  std::vector<vf::MoleculeItem> items;
  std::vector<int> procs;
  std::vector<int64_t> bonds;
  for (int i : local) {
    vf::live_bonds(atom->num_bond[i], atom->bond_type[i], atom->bond_atom[i], bonds);
    vf::molecule_items(tag[i], mol[i], bonds, np, items, procs);
  }
  vf::RankFact unnamed = vf::unnamed_bead(items);
  if (vf_mpi::first_over_ranks(world, unnamed)) return vf::unnamed_text(unnamed.v);

  rv_conflict = vf::RankFact{};
  rv_bytes = 0;
  char *out = nullptr;
  comm->rendezvous(RENDEZVOUS_ALL2ALL, (int) items.size(), (char *) items.data(),
                   sizeof(vf::MoleculeItem), 0, procs.data(), molecule_check, 0, out, 0,
                   (void *) this);
  note_bytes(2 * items.capacity() * sizeof(vf::MoleculeItem) + procs.capacity() * sizeof(int) +
             rv_bytes);
  if (vf_mpi::first_over_ranks(world, rv_conflict)) return vf::conflict_text(rv_conflict.v);
  return "";
}

// rendezvous: the beads of this rank's atom IDs and the bonds that end there; notes the bond
// joining two molecules with the lowest first bead (core vf::molecule_conflict)
int FixBeadRod::molecule_check(int n, char *inbuf, int &flag, int *& /*proclist*/,
                               char *& /*outbuf*/, void *ptr)
{
  auto *fix = (FixBeadRod *) ptr;
  size_t bytes = 0;
  fix->rv_conflict = vf::molecule_conflict((const vf::MoleculeItem *) inbuf, n, bytes);
  fix->rv_bytes = (bigint) n * sizeof(vf::MoleculeItem) + (bigint) bytes;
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
  std::vector<vf::FiberItem> items;
  std::vector<int64_t> bonds;
  for (int i : local) {
    double x[3];
    domain->unmap(atom->x[i], atom->image[i], x);
    vf::live_bonds(atom->num_bond[i], atom->bond_type[i], atom->bond_atom[i], bonds);
    vf::fiber_items(vf::rest_bead(tag[i], x, quat()[i], atom->radius[i]), mol[i], comm->me, bonds,
                    items);
  }
  std::vector<int> count(np, 0);
  for (const auto &it : items) count[it.fiber % np]++;
  {    // grouped by destination rank
    std::vector<int> offset(np, 0);
    for (int p = 1; p < np; p++) offset[p] = offset[p - 1] + count[p - 1];
    std::vector<vf::FiberItem> grouped(items.size());
    for (const auto &it : items) grouped[offset[it.fiber % np]++] = it;
    items.swap(grouped);
  }
  rv_failure = vf::RestFailure{};
  rv_split = vf::RankFact{};
  rv_nchains = 0;
  rv_rodmax = 0.0;
  rv_rodmin = HUGE_VAL;
  rv_bytes = 0;
  char *out = nullptr;
  const int nout = comm->rendezvous(RENDEZVOUS_ALL2ALL, (int) items.size(), (char *) items.data(),
                                    sizeof(vf::FiberItem), 1, count.data(), fiber_rows, 1, out,
                                    vf::REST_ROW * sizeof(double), (void *) this);
  // the items and what the rendezvous rank holds: first the items it got, the rows it made and
  // its work space, then the rows on their way back
  note_bytes(items.capacity() * sizeof(vf::FiberItem) +
             std::max(rv_bytes, rv_rowbytes + (bigint) (nout * vf::REST_ROW * sizeof(double))));
  std::vector<vf::FiberItem>().swap(items);

  if (vf_mpi::first_over_ranks(world, rv_split)) {
    memory->sfree(out);
    return vf::split_text(rv_split.v);
  }
  stop_on_failure(rv_failure);

  std::vector<int64_t> tags(local.size());
  for (size_t b = 0; b < local.size(); b++) tags[b] = tag[local[b]];
  std::vector<int> where;
  const double *rows = (const double *) out;
  const std::string lost = vf::place_rows(rows, nout, tags, id, where);
  if (!lost.empty()) error->one(FLERR, lost);
  for (int k = 0; k < nout; k++)
    std::copy(rows + (bigint) k * vf::REST_ROW + 1, rows + (bigint) (k + 1) * vf::REST_ROW,
              bead[local[where[k]]]);
  memory->sfree(out);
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
  auto *fix = (FixBeadRod *) ptr;
  const auto *in = (const vf::FiberItem *) inbuf;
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
      vf::fiber_rows(in, n, np, fix->opt.rest_straight, min_image, (double *) outbuf);
  fix->rv_failure = s.failure;
  if (s.split_fiber > 0) {
    fix->rv_split.key = (double) s.split_fiber;
    fix->rv_split.v[0] = s.split_fiber;
    fix->rv_split.v[1] = s.split_chains;
  }
  fix->rv_nchains = s.nchains;
  fix->rv_rodmax = s.rodmax;
  fix->rv_rodmin = s.rodmin;
  fix->rv_bytes = (bigint) n * sizeof(vf::FiberItem) + rowbytes + (bigint) s.bytes;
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
  std::vector<int64_t> pairs, bonds;
  for (int i : local) {
    double x[3];
    domain->unmap(atom->x[i], atom->image[i], x);
    mine.push_back(vf::rest_bead(tag[i], x, quat()[i], atom->radius[i]));
    vf::live_bonds(atom->num_bond[i], atom->bond_type[i], atom->bond_atom[i], bonds);
    vf::bond_pairs(tag[i], bonds, pairs);
  }
  int offset = 0;
  const std::vector<vf::RestBead> all = vf_mpi::allgather(world, mine, &offset);
  const std::vector<int64_t> allpairs = vf_mpi::allgather(world, pairs);
  const vf::MinimumImage min_image = [this](double d[3]) {
    vf_lammps::minimum_image(domain, FLERR, d);
  };
  size_t bytes = 0;
  const vf::FiberChains chains = vf::gathered_rows(all, allpairs, offset, local, opt.rest_straight,
                                                   min_image, bead, bytes);
  note_bytes(mine.capacity() * sizeof(vf::RestBead) + pairs.capacity() * sizeof(int64_t) + bytes);
  stop_on_failure(chains.failure);
  nfibers = chains.nchains;
  rodmax = chains.rodmax;
  rodmin = chains.rodmin;
}

/* ---------------------------------------------------------------------- */

void FixBeadRod::init()
{
  if (!announced) restore_from_restart();    // first run after the fix was defined

  // the rest rod lengths come from the per-bead state (captured or restored)
  double lmax, lmin;
  vf::rest_rod_range(bead, atom->mask, groupbit, atom->nlocal, lmax, lmin);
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
    if (opt.rest_given && !opt.rest_straight && mode == 1)
      error->all(FLERR, "Fix beadrod {}: the restart file holds a straight rest state; rest "
                        "geometry cannot recover the geometry it replaced: drop the rest keyword, "
                        "or use a new fix ID to capture the current geometry", id);
    if (opt.rest_given && opt.rest_straight && mode == 0) {
      for (int i = 0; i < atom->nlocal; i++)
        for (int k : {D0X, D0Y, D0Z, PHI0}) bead[i][k] = 0.0;
      how = "restored from the restart file and made straight (rest straight)";
    }
    if (!opt.rest_given) opt.rest_straight = mode;
    int n = vf::fiber_starts(bead, atom->mask, groupbit, atom->nlocal);
    MPI_Allreduce(&n, &nfibers, 1, MPI_INT, MPI_SUM, world);
    natoms_known = -1;    // check the topology against the restored state
    book.checked = 0;
  }
  const bigint nbeads = group->count(igroup);    // collective
  if (comm->me == 0)
    utils::logmesg(lmp, "fix beadrod: {} fibers, {} beads, rest state {} ({}), E = {} G = {}\n",
                   nfibers, nbeads, opt.rest_straight ? "straight" : "geometry", how,
                   opt.youngs, opt.shear);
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
  links_key.reset();    // a cut changes the partners
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  // every rod as seen from each of its beads, and every bond between two beads of the group,
  // to the rank of the pair's first atom ID: the memory per rank scales with its beads
  std::vector<vf::LinkItem> items;
  std::vector<int> procs;
  std::vector<int64_t> bonds;
  auto in_group = [&](tagint t) {
    const int j = atom->map(t);
    return j >= 0 && (mask[j] & groupbit);
  };
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      vf::live_bonds(atom->num_bond[i], atom->bond_type[i], atom->bond_atom[i], in_group, bonds);
      vf::link_items(tag[i], (tagint) bead[i][PREV], (tagint) bead[i][NEXT], bonds, comm->me,
                     comm->nprocs, items, procs);
    }
  rv_newbond = rv_cut = vf::RankFact{};
  rv_ncut = 0;
  char *out = nullptr;
  const int nout = comm->rendezvous(RENDEZVOUS_ALL2ALL, (int) items.size(), (char *) items.data(),
                                    sizeof(vf::LinkItem), 0, procs.data(), link_check, 0, out,
                                    sizeof(vf::LinkItem), (void *) this);
  std::vector<vf::LinkItem>().swap(items);

  if (vf_mpi::first_over_ranks(world, rv_newbond)) {
    memory->sfree(out);
    error->all(FLERR, vf::new_bond_text(id, rv_newbond.v));
  }
  int ncut = 0;
  MPI_Allreduce(&rv_ncut, &ncut, 1, MPI_INT, MPI_SUM, world);
  if (ncut > 0) {
    const auto *cut = (const vf::LinkItem *) out;
    for (int k = 0; k < nout; k++)
      for (tagint t : {(tagint) cut[k].a, (tagint) cut[k].b}) {
        const int i = atom->map(t);
        if (i < 0 || i >= nlocal || !(mask[i] & groupbit)) continue;
        vf::cut_rods_to(bead[i], t == cut[k].a ? cut[k].b : cut[k].a);
      }
    vf_mpi::first_over_ranks(world, rv_cut);
    const std::string first = vf::cut_text(rv_cut.v, group->names[igroup]);
    int n = vf::fiber_starts(bead, mask, groupbit, nlocal);
    MPI_Allreduce(&n, &nfibers, 1, MPI_INT, MPI_SUM, world);
    if (comm->me == 0) utils::logmesg(lmp, vf::cut_report(id, ncut, first, nfibers));
    book.checked = 0;    // the time-step check is redone
  }
  memory->sfree(out);
  natoms_known = atom->natoms;
  nbonds_known = atom->nbonds;
  return ncut > 0;
}

// rendezvous: the rods and bonds of the pairs whose first atom ID maps here (core
// vf::check_links): the rods to cut go back to the ranks that hold them; notes the first cut
// and the first new bond (lowest pair)
int FixBeadRod::link_check(int n, char *inbuf, int &flag, int *&proclist, char *&outbuf,
                           void *ptr)
{
  auto *fix = (FixBeadRod *) ptr;
  const vf::LinkCheck c = vf::check_links((const vf::LinkItem *) inbuf, n);
  fix->rv_ncut = c.ncut;
  fix->rv_cut = c.cut;
  fix->rv_newbond = c.new_bond;
  const int nout = (int) c.back.size();
  fix->memory->create(proclist, std::max(nout, 1), "beadrod:proclist");
  std::copy(c.dest.begin(), c.dest.end(), proclist);
  outbuf = (char *) fix->memory->smalloc(std::max(nout, 1) * sizeof(vf::LinkItem), "beadrod:cuts");
  if (nout > 0) memcpy(outbuf, c.back.data(), nout * sizeof(vf::LinkItem));
  flag = 2;    // new output datums
  return nout;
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
  find_links();
  for (int i = 0; i < atom->nlocal; i++) {
    axis[i][0] = axis[i][1] = axis[i][2] = 0.0;
    carried[i] = 0.0;
    if (!(atom->mask[i] & groupbit) || !on_fiber(i)) continue;
    const int h = links[2 * i], j = links[2 * i + 1];
    vf::sub3(x[j >= 0 ? j : i], x[h >= 0 ? h : i], axis[i]);
    vf::normalize3(axis[i]);
    carried[i] = 0.5 * (bead[i][LPREV] + bead[i][LNEXT]);
  }
}

// the rod partners of the owned beads, looked up when the local indices may have changed
void FixBeadRod::find_links()
{
  const vf::LocalIndexKey key{(long long) neighbor->ncalls, (long long) atom->nbonds,
                              atom->nlocal, atom->nlocal + atom->nghost};
  if (!links_key.changed(key)) return;
  links.assign(2 * (size_t) atom->nlocal, -1);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !on_fiber(i)) continue;
    links[2 * i] = partner(i, PREV);
    links[2 * i + 1] = partner(i, NEXT);
  }
}

// dim 2: per-atom array (3 columns), dim 1: per-atom vector or global vector (dt_stable, 2)
void *FixBeadRod::extract(const char *name, int &dim)
{
  // the bead axes and lengths are filled from the next force evaluation on (setup_pre_force)
  const vf::BeadField what = vf::bead_field(name, dim);
  if (what == vf::BeadField::AXIS || what == vf::BeadField::LENGTH) axis_wanted = 1;
  if (what == vf::BeadField::AXIS) return (void *) axis;
  if (what == vf::BeadField::LENGTH) return (void *) carried;
  return what == vf::BeadField::DT_STABLE ? (void *) book.dt_stable : nullptr;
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
                     "smaller timestep or less softening", update->dt, book.dt_stable[0],
                     book.limiting.empty() ? "not checked" : book.limiting, mat.scale_axial,
                     mat.scale_torsion);
}

void FixBeadRod::check_strain(int i, int j)
{
  const double l0 = bead[i][LNEXT];
  const vf::RodStrain s = vf::rod_strain(book, atom->x[i], atom->x[j], l0, opt.strain_max);
  if (s.beyond)
    error->one(FLERR, "Fix beadrod {}: the rod between beads {} and {} has strain {:.4g} "
                      "(length {:.6g} m, rest {:.6g} m) at step {}, beyond strain/max {:g}; {} "
                      "(strain/max none switches this check off)", id, atom->tag[i],
               (tagint) bead[i][NEXT], s.strain, s.length, l0, update->ntimestep, opt.strain_max,
               likely_cause());
}

void FixBeadRod::check_speed()
{
  double speed = 0.0;
  const int i = vf::too_fast(atom->v, atom->mask, groupbit, atom->nlocal, opt.speed_max, speed);
  if (i >= 0)
    error->one(FLERR, "Fix beadrod {}: bead {} moves at {:.6g} m/s at step {}, beyond "
                      "speed/max {:g} m/s; {} (speed/max none switches this check off)", id,
               atom->tag[i], speed, update->ntimestep, opt.speed_max, likely_cause());
}

// per-step work arrays for owned + ghost beads
void FixBeadRod::grow_buffers(int nall)
{
  if (nall <= nmax_buf) return;
  nmax_buf = atom->nmax;
  memory->destroy(fbuf);
  memory->destroy(frame);
  memory->create(fbuf, nmax_buf, vf::LOAD_VALUES, "beadrod:fbuf");
  memory->create(frame, nmax_buf, 6, "beadrod:frame");
}

/* ---------------------------------------------------------------------- */

void FixBeadRod::compute()
{
  // topology changed since pre_force (minimization has none): collective
  if (atom->natoms != natoms_known || atom->nbonds != nbonds_known)
    if (check_topology()) check_timestep();    // fibers cut during the run
  book.start_guards();
  evaluate(true);
  check_speed();
  // the three slots are summed in a fixed order: the same result on any number of ranks
  vf::add_loads(fbuf, atom->mask, groupbit, atom->nlocal, atom->f, atom->torque);
}

// all loads of the fibers into fbuf (owned beads, after the reverse communication) and the
// elastic energies of this rank; atom->f and atom->torque are not touched
void FixBeadRod::evaluate(bool guards)
{
  const int nlocal = atom->nlocal;
  grow_buffers(nlocal + atom->nghost);
  vf_lammps::forward_comm(comm, this);
  const vf::FiberArrays arrays{atom->x, atom->v, atom->omega, quat(), bead, atom->radius, frame,
                               fbuf};
  vf::reset_loads(arrays, nlocal + atom->nghost);
  double *energy = book.energy;
  energy[0] = energy[1] = energy[2] = energy[3] = 0.0;

  find_links();
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !on_fiber(i)) continue;
    const int j = links[2 * i + 1], h = links[2 * i];
    vf::bead_loads(mat, arrays, i, h, j, energy);
    if (guards && j >= 0) check_strain(i, j);
  }

  vf_lammps::reverse_comm(comm, this);
  book.energy_reduced = 0;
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
  mat.scale_axial = sa;
  mat.scale_bending = sb;
  mat.scale_torsion = st;
  mat.tau = 0.0;    // the stiffness alone (the damping enters through stable_dt)
  grow_buffers(atom->nlocal + atom->nghost);

  vf::StiffnessProbe probe;
  const std::vector<int> dofs = vf::probe_beads(probe, atom->nlocal, atom->mask, groupbit, bead,
                                                atom->tag, atom->x, quat(), atom->rmass,
                                                atom->radius);
  probe.rodmin = rodmin;
  probe.sum = vf_mpi::sum_in_place(world);
  probe.max = vf_mpi::largest(world);
  probe.evaluate = [&](double *load, double e[4]) {
    comm->forward_comm();    // ghost positions
    evaluate();
    MPI_Allreduce(book.energy, e, 4, MPI_DOUBLE, MPI_SUM, world);
    vf::probe_loads(fbuf, dofs, load);
  };
  const vf::StiffnessMode m = vf::highest_mode(probe);
  comm->forward_comm();    // restore the ghost positions
  mat.tau = opt.tau;
  return m;
}

void FixBeadRod::check_timestep()
{
  const double dt = update->dt;
  double key[8];
  vf::BeadRodBook::step_key(dt, opt, (double) atom->natoms, (double) atom->nbonds, key);
  if (!book.step_current(key)) {
    const vf::StepCheck c = vf::check_step(dt, opt.tau, opt.dtcheck, opt.scale_user,
                                           [&](double sa, double sb, double st) {
                                             return highest_mode(sa, sb, st);
                                           });
    if (comm->me == 0)
      for (const auto &note : c.notes) utils::logmesg(lmp, note);
    if (!c.error.empty()) error->all(FLERR, c.error);
    if (!c.warning.empty() && comm->me == 0) error->warning(FLERR, c.warning);
    book.accept(c, key, mat);
  }
  if (comm->me == 0) utils::logmesg(lmp, book.report(dt, mat));
}

/* ---------------------------------------------------------------------- */

double FixBeadRod::compute_scalar()
{
  if (!book.energy_reduced) {
    MPI_Allreduce(book.energy, book.energy_all, 4, MPI_DOUBLE, MPI_SUM, world);
    book.energy_reduced = 1;
  }
  return book.scalar();
}

// f_ID[1..7]: energies (reduced with the scalar), stable steps, largest strain (on request)
double FixBeadRod::compute_vector(int n)
{
  if (n == 6 && book.strain_all < 0.0)
    MPI_Allreduce(&book.strain_local, &book.strain_all, 1, MPI_DOUBLE, MPI_MAX, world);
  if (n < 4) compute_scalar();
  return book.vector(n);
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
  if (own_orient) vf::set_identity(orient[i]);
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
  buf[NVAL + 1] = opt.rest_straight;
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
  const int nv = vf::LOAD_VALUES;
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < nv; k++) buf[m++] = fbuf[i][k];
  return m;
}

void FixBeadRod::unpack_reverse_comm(int n, int *list, double *buf)
{
  const int nv = vf::LOAD_VALUES;
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int d = 0; d < nv; d++) fbuf[list[k]][d] += buf[m++];
}

double FixBeadRod::memory_usage()
{
  return (double) atom->nmax * (NVAL + 4 * own_orient) * sizeof(double) +
      (double) nmax_buf * (vf::LOAD_VALUES + 6) * sizeof(double);
}
