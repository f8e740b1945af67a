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
#include "neighbor.h"
#include "update.h"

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
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;
using vf_liggghts::num;

namespace {
constexpr int NFWD = 16;    // v(3) omega(3) quat(4) e3(3) eta(3)
enum { CALLBACK_GROW = 0, CALLBACK_RESTART = 1 };    // Atom::add_callback of LAMMPS 2013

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
}    // namespace

/* ---------------------------------------------------------------------- */

FixBeadRod::FixBeadRod(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), axis(NULL), carried(NULL), bead(NULL), orient(NULL), fbuf(NULL),
    frame(NULL), nmax_buf(0), keep_rows(0)
{
  auto fail = [&](const std::string &m) { vf_liggghts::all(lmp, FLERR, m); };
  const vf::ArgError e = vf::parse_beadrod(narg - 3, arg + 3, [&](const char *str) {
    return vf_liggghts::numeric(lmp, FLERR, str);
  }, opt);
  if (!e.missing.empty()) fail("Illegal " + e.missing + " command: missing argument(s)");
  if (!e.ok()) fail(e.message);
  mat = vf::FiberMaterial{opt.youngs, opt.shear, opt.tau, 1.0, 1.0, 1.0};
  axis_wanted = 0;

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
  comm_reverse = vf::LOAD_VALUES;
  nfibers = 0;
  natoms_known = nbonds_known = 0;
  rodmax = rodmin = 0.0;

  grow_arrays(atom->nmax);
  for (int i = 0; i < atom->nlocal; i++) vf::set_identity(orient[i]);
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

// the carried orientations turn with the half-step angular velocity, after the integrator's
// kick and drift (as on Debian's LAMMPS: docs/engines.md)
void FixBeadRod::post_integrate()
{
  vf::turn_beads(orient, atom->omega, atom->mask, groupbit, atom->nlocal, update->dt);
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

  const double bytes_max = vf_mpi::largest(world)((double) capture_peak);
  const double t_max = vf_mpi::largest(world)(MPI_Wtime() - start);
  natoms_known = atom->natoms;
  nbonds_known = atom->nbonds;
  vf_liggghts::log(lmp, std::string("fix beadrod ") + id + ": rest state " +
                            (why.empty() ? "by fiber (molecule IDs)"
                                         : "gathered on every rank (" + why + ")") +
                            " on " + num(comm->nprocs) + " ranks in " + num(t_max, 3) +
                            " s, buffers of at most " + num(bytes_max / 1048576.0, 3) +
                            " MB per rank\n");
  vf_liggghts::log(lmp, "fix beadrod: " + num(nfibers) + " fibers, " + num((long long) nall) +
                            " beads, rest state " + (opt.rest_straight ? "straight" : "geometry") +
                            ", E = " + num(opt.youngs) + " G = " + num(opt.shear) + "\n");
}

// the peak memory of the rest-state capture: its local buffers and those of one step
void FixBeadRod::note_bytes(bigint step)
{
  capture_peak = std::max(capture_peak, capture_base + step);
}

// the first failure of the rest state over the ranks (by RestError, then atom ID): stops the run
void FixBeadRod::stop_on_failure(const vf::RestFailure &f)
{
  const vf::RestFailure g = vf_mpi::first_failure(world, f);
  if (g.code != vf::RestError::NONE)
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
  const int np = comm->nprocs;
  std::vector<vf::MoleculeItem> items;
  std::vector<int> procs, count;
  std::vector<int64_t> bonds;
  for (int i : local) {
    vf::live_bonds(atom->num_bond[i], atom->bond_type[i], atom->bond_atom[i], bonds);
    vf::molecule_items(tag[i], mol[i], bonds, np, items, procs);
  }
  vf::RankFact unnamed = vf::unnamed_bead(items);
  if (vf_mpi::first_over_ranks(world, unnamed)) return vf::unnamed_text(unnamed.v);

  items = by_rank(items, procs, np, count);
  const size_t sent = 2 * items.capacity() * sizeof(vf::MoleculeItem) + procs.capacity() * sizeof(int);
  std::vector<int>().swap(procs);
  vf::RankFact conflict;
  // at the rank of the atom IDs: the beads there and the bonds that end there (nothing goes back)
  auto check = [&](const std::vector<vf::MoleculeItem> &in, std::vector<vf::MoleculeItem> &,
                   std::vector<int> &outcount) -> size_t {
    outcount.assign(np, 0);
    size_t work = 0;
    conflict = vf::molecule_conflict(in.data(), (int) in.size(), work);
    return work;
  };
  size_t bytes = 0;
  rendezvous<vf::MoleculeItem, vf::MoleculeItem>(world, items, count, check, bytes);
  note_bytes(sent + bytes);
  if (vf_mpi::first_over_ranks(world, conflict)) return vf::conflict_text(conflict.v);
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
  std::vector<int64_t> bonds;
  for (int i : local) {    // a bead with more than two bonds sends the others in bond-only items
    double x[3];
    domain->unmap(atom->x[i], atom->image[i], x);
    vf::live_bonds(atom->num_bond[i], atom->bond_type[i], atom->bond_atom[i], bonds);
    vf::fiber_items(vf::rest_bead(tag[i], x, orient[i], atom->radius[i]), mol[i], comm->me, bonds,
                    items);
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
    stats = vf::fiber_rows(in.data(), (int) in.size(), np, opt.rest_straight, min_image,
                           nbeads ? out[0].v : nullptr);
    return stats.bytes;
  };
  size_t bytes = 0;
  const std::vector<Row> rows =
      rendezvous<vf::FiberItem, Row>(world, items, count, rows_of, bytes);
  note_bytes(items.capacity() * sizeof(vf::FiberItem) + bytes);
  std::vector<vf::FiberItem>().swap(items);

  vf::RankFact split;
  if (stats.split_fiber > 0) split = vf::RankFact{(double) stats.split_fiber,
                                                  {stats.split_fiber, stats.split_chains, 0, 0}};
  if (vf_mpi::first_over_ranks(world, split)) return vf::split_text(split.v);
  stop_on_failure(stats.failure);

  std::vector<int64_t> tags;
  for (int i : local) tags.push_back(tag[i]);
  std::vector<int> where;
  const std::string lost =
      vf::place_rows(rows.empty() ? nullptr : rows[0].v, (int) rows.size(), tags, id, where);
  if (!lost.empty()) vf_liggghts::one(lmp, FLERR, lost);
  for (size_t k = 0; k < rows.size(); k++)
    std::copy(rows[k].v + 1, rows[k].v + vf::REST_ROW, bead[local[where[k]]]);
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
  std::vector<vf::RestBead> mine;
  std::vector<int64_t> pairs, bonds;
  for (int i : local) {
    double x[3];
    domain->unmap(atom->x[i], atom->image[i], x);
    mine.push_back(vf::rest_bead(atom->tag[i], x, orient[i], atom->radius[i]));
    vf::live_bonds(atom->num_bond[i], atom->bond_type[i], atom->bond_atom[i], bonds);
    vf::bond_pairs(atom->tag[i], bonds, pairs);
  }
  int offset = 0;
  const std::vector<vf::RestBead> all = vf_mpi::allgather(world, mine, &offset);
  const std::vector<int64_t> allpairs = vf_mpi::allgather(world, pairs);
  Domain *dom = domain;
  const vf::MinimumImage min_image = [dom](double d[3]) { dom->minimum_image(d); };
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
  double lmax, lmin;
  vf::rest_rod_range(bead, atom->mask, groupbit, atom->nlocal, lmax, lmin);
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
  links_key.reset();    // a cut changes the partners
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask, *tag = atom->tag;
  const int np = comm->nprocs;
  // every rod as seen from each of its beads, and every bond between two beads of the group
  std::vector<vf::LinkItem> items;
  std::vector<int> procs, count;
  std::vector<int64_t> bonds;
  auto in_group = [&](int t) {
    const int j = atom->map(t);
    return j >= 0 && (mask[j] & groupbit);
  };
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    vf::live_bonds(atom->num_bond[i], atom->bond_type[i], atom->bond_atom[i], in_group, bonds);
    vf::link_items(tag[i], (int64_t) bead[i][PREV], (int64_t) bead[i][NEXT], bonds, comm->me, np,
                   items, procs);
  }
  items = by_rank(items, procs, np, count);
  std::vector<int>().swap(procs);
  vf::LinkCheck check;
  // at the rank of the pairs' first atom IDs (core vf::check_links): the rods to cut go back to
  // their holders
  auto links = [&](std::vector<vf::LinkItem> &in, std::vector<vf::LinkItem> &out,
                   std::vector<int> &outcount) -> size_t {
    check = vf::check_links(in.data(), (int) in.size());
    out = by_rank(check.back, check.dest, np, outcount);
    return 0;
  };
  size_t bytes = 0;
  const std::vector<vf::LinkItem> cuts =
      rendezvous<vf::LinkItem, vf::LinkItem>(world, items, count, links, bytes);
  std::vector<vf::LinkItem>().swap(items);
  natoms_known = atom->natoms;
  nbonds_known = atom->nbonds;

  if (vf_mpi::first_over_ranks(world, check.new_bond))
    vf_liggghts::all(lmp, FLERR, vf::new_bond_text(id, check.new_bond.v));
  int ncut = 0;
  MPI_Allreduce(&check.ncut, &ncut, 1, MPI_INT, MPI_SUM, world);
  if (ncut == 0) return false;
  for (const vf::LinkItem &c : cuts)
    for (int64_t t : {c.a, c.b}) {
      const int i = atom->map((int) t);
      if (i >= 0 && i < nlocal && (mask[i] & groupbit)) vf::cut_rods_to(bead[i], t == c.a ? c.b : c.a);
    }
  vf_mpi::first_over_ranks(world, check.cut);
  const std::string what = vf::cut_text(check.cut.v, group->names[igroup]);
  int n = vf::fiber_starts(bead, mask, groupbit, nlocal);
  MPI_Allreduce(&n, &nfibers, 1, MPI_INT, MPI_SUM, world);
  vf_liggghts::log(lmp, vf::cut_report(id, ncut, what, nfibers));
  book.checked = 0;    // the time-step check is redone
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

// the unit tangent and carried fiber length per owned bead, for fluid-load fixes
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

void *FixBeadRod::extract(const char *name, int &dim)
{
  switch (vf::bead_field(name, dim)) {
    case vf::BeadField::AXIS: axis_wanted = 1; return (void *) axis;
    case vf::BeadField::LENGTH: axis_wanted = 1; return (void *) carried;
    case vf::BeadField::DT_STABLE: return (void *) book.dt_stable;
    default: return NULL;
  }
}

/* ---------------------------------------------------------------------- */

std::string FixBeadRod::likely_cause() const
{
  return "timestep " + num(update->dt) + " s, accepted step " + num(book.dt_stable[0]) + " s (" +
      (book.limiting.empty() ? std::string("not checked") : book.limiting) + "): most likely an unstable "
      "run; use a smaller timestep or less softening";
}

void FixBeadRod::check_strain(int i, int j)
{
  const vf::RodStrain s =
      vf::rod_strain(book, atom->x[i], atom->x[j], bead[i][LNEXT], opt.strain_max);
  if (s.beyond)
    vf_liggghts::one(lmp, FLERR, std::string("Fix beadrod ") + id + ": the rod between beads " +
                     num(atom->tag[i]) + " and " + num((int) bead[i][NEXT]) + " has strain " +
                     num(s.strain, 4) + " at step " + num((long long) update->ntimestep) +
                     ", beyond strain/max " + num(opt.strain_max) + "; " + likely_cause() +
                     " (strain/max none switches this check off)");
}

void FixBeadRod::check_speed()
{
  double speed = 0.0;
  const int i = vf::too_fast(atom->v, atom->mask, groupbit, atom->nlocal, opt.speed_max, speed);
  if (i >= 0)
    vf_liggghts::one(lmp, FLERR, std::string("Fix beadrod ") + id + ": bead " +
                     num(atom->tag[i]) + " moves at " + num(speed) + " m/s at step " +
                     num((long long) update->ntimestep) + ", beyond speed/max " +
                     num(opt.speed_max) + " m/s; " + likely_cause() +
                     " (speed/max none switches this check off)");
}

void FixBeadRod::grow_buffers(int nall)
{
  if (nall <= nmax_buf) return;
  nmax_buf = atom->nmax;
  memory->destroy(fbuf);
  memory->destroy(frame);
  memory->create(fbuf, nmax_buf, vf::LOAD_VALUES, "beadrod:fbuf");
  memory->create(frame, nmax_buf, 6, "beadrod:frame");
}

void FixBeadRod::compute()
{
  book.start_guards();
  evaluate(true);
  check_speed();
  vf::add_loads(fbuf, atom->mask, groupbit, atom->nlocal, atom->f, atom->torque);
}

// all loads of the fibers into fbuf (owned beads, after the reverse communication) and this
// rank's elastic energies
void FixBeadRod::evaluate(bool guards)
{
  const int nall = atom->nlocal + atom->nghost;
  grow_buffers(nall);
  comm->forward_comm_fix(this);
  const vf::FiberArrays arrays{atom->x, atom->v, atom->omega, orient, bead, atom->radius, frame,
                               fbuf};
  vf::reset_loads(arrays, nall);
  for (int k = 0; k < 4; k++) book.energy[k] = 0.0;
  find_links();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !on_fiber(i)) continue;
    const int j = links[2 * i + 1], h = links[2 * i];
    vf::bead_loads(mat, arrays, i, h, j, book.energy);
    if (guards && j >= 0) check_strain(i, j);
  }
  comm->reverse_comm_fix(this);
  book.energy_reduced = 0;
}

/* ----------------------------------------------------------------------
   Time-step safety, as on LAMMPS (docs/fix_beadrod.md; core stability.h): this glue supplies
   the beads, the reductions over ranks and the load evaluation.
------------------------------------------------------------------------- */

vf::StiffnessMode FixBeadRod::highest_mode(double sa, double sb, double st)
{
  mat = vf::FiberMaterial{opt.youngs, opt.shear, 0.0, sa, sb, st};    // the stiffness alone
  grow_buffers(atom->nlocal + atom->nghost);
  vf::StiffnessProbe probe;
  const std::vector<int> dofs = vf::probe_beads(probe, atom->nlocal, atom->mask, groupbit, bead,
                                                atom->tag, atom->x, orient, atom->rmass,
                                                atom->radius);
  probe.rodmin = rodmin;
  probe.sum = vf_mpi::sum_in_place(world);
  probe.max = vf_mpi::largest(world);
  probe.evaluate = [&](double *load, double e[4]) {
    comm->forward_comm();
    evaluate();
    MPI_Allreduce(book.energy, e, 4, MPI_DOUBLE, MPI_SUM, world);
    vf::probe_loads(fbuf, dofs, load);
  };
  const vf::StiffnessMode m = vf::highest_mode(probe);
  comm->forward_comm();
  mat.tau = opt.tau;
  return m;
}

void FixBeadRod::check_timestep()
{
  const double dt = update->dt;
  double key[8];
  vf::BeadRodBook::step_key(dt, opt, (double) atom->natoms, (double) atom->nbonds, key);
  if (book.step_current(key)) {
    vf_liggghts::log(lmp, book.report(dt, mat));
    return;
  }
  const vf::StepCheck c =
      vf::check_step(dt, opt.tau, opt.dtcheck, opt.scale_user,
                     [&](double sa, double sb, double st) { return highest_mode(sa, sb, st); });
  for (const auto &note : c.notes) vf_liggghts::log(lmp, note);
  if (!c.error.empty()) vf_liggghts::all(lmp, FLERR, c.error);
  if (!c.warning.empty() && comm->me == 0) error->warning(FLERR, vf_liggghts::lasting(c.warning));
  book.accept(c, key, mat);
  vf_liggghts::log(lmp, book.report(dt, mat));
}

/* ---------------------------------------------------------------------- */

double FixBeadRod::compute_scalar()
{
  if (!book.energy_reduced) MPI_Allreduce(book.energy, book.energy_all, 4, MPI_DOUBLE, MPI_SUM, world);
  book.energy_reduced = 1;
  return book.scalar();
}

double FixBeadRod::compute_vector(int n)
{
  if (n < 4) return compute_scalar(), book.vector(n);
  if (n == 6 && book.strain_all < 0.0)
    MPI_Allreduce(&book.strain_local, &book.strain_all, 1, MPI_DOUBLE, MPI_MAX, world);
  return book.vector(n);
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
  vf::set_identity(orient[i]);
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
    for (int k = 0; k < vf::LOAD_VALUES; k++) buf[m++] = fbuf[i][k];
  return vf::LOAD_VALUES;    // LAMMPS 2013: values per atom
}

void FixBeadRod::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int d = 0; d < vf::LOAD_VALUES; d++) fbuf[list[k]][d] += buf[m++];
}

double FixBeadRod::memory_usage()
{
  return (double) atom->nmax * (NVAL + 4 + 4) * sizeof(double) +
      (double) nmax_buf * (vf::LOAD_VALUES + 6) * sizeof(double);
}
