// What lookups of local atom indices depend on (the rod partners of fix beadrod, the rod list of
// fix wall/mesh): the engine's neighbour builds (owned and ghost atoms are exchanged, sorted and
// renumbered only there), its number of bonds (bonds broken or made) and its atom counts. A
// lookup made under one key is kept while the key is unchanged.
// Engine-neutral: no LAMMPS header, no MPI.
#ifndef VF_LOCAL_INDEX_H
#define VF_LOCAL_INDEX_H

namespace vf {

struct LocalIndexKey {
  long long builds = -1, bonds = -1;
  int nlocal = -1, nall = -1;
  // whether k differs from the last key (then kept as the last)
  bool changed(const LocalIndexKey &k)
  {
    const bool c = k.builds != builds || k.bonds != bonds || k.nlocal != nlocal || k.nall != nall;
    *this = k;
    return c;
  }
  // the next changed() is true (the lookup is to be made again)
  void reset() { *this = LocalIndexKey(); }
};

}    // namespace vf

#endif
