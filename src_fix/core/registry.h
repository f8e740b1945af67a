// Name -> law tables, one per kind of model (drag laws, rotational torques, wall contact
// models; docs/extending.md). Each entry is a small struct with at least `name` and
// `description`; a fix resolves its law once, at parsing, and keeps the entry (a few function
// pointers and constants), so nothing is looked up per bead. The same table gives the error for
// an unknown name, the keyword lists of the docs and vortexfiber.styles() in Python.
// Engine-neutral: no LAMMPS header.
#ifndef VF_REGISTRY_H
#define VF_REGISTRY_H

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vf {

template <class Entry> class Registry {
 public:
  // kind: what an entry is, in words ("drag law"); entries in the order the docs list them
  Registry(std::string kind, std::vector<Entry> entries) :
      kind_(std::move(kind)), entries_(std::move(entries))
  {
  }

  const std::string &kind() const { return kind_; }
  const std::vector<Entry> &entries() const { return entries_; }

  // the entry of that name, or nullptr
  const Entry *find(const std::string &name) const
  {
    for (const Entry &e : entries_)
      if (name == e.name) return &e;
    return nullptr;
  }

  // the entry of that name; an unknown name throws std::invalid_argument(unknown(name))
  const Entry &get(const std::string &name) const
  {
    const Entry *e = find(name);
    if (!e) throw std::invalid_argument(unknown(name));
    return *e;
  }

  // "unknown drag law 'x': the known drag laws are paper, stokes, ..."
  std::string unknown(const std::string &name) const
  {
    return "unknown " + kind_ + " '" + name + "': the known " + kind_ + "s are " + names();
  }

  // the names, separated by sep
  std::string names(const char *sep = ", ") const
  {
    std::string s;
    for (const Entry &e : entries_) s += (s.empty() ? "" : sep) + std::string(e.name);
    return s;
  }

  // position of an entry of this table (for passing a law through MPI as a number)
  std::size_t index(const Entry &e) const { return (std::size_t) (&e - entries_.data()); }

 private:
  std::string kind_;
  std::vector<Entry> entries_;
};

// The registries as JSON, {"drag": [["paper", "description"], ...], "torque": [...],
// "wall_model": [...]}: what vortexfiber.styles() reads (src_fix/core/styles.cpp).
std::string styles_json();

}    // namespace vf

#endif
