/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber: the few LAMMPS calls that differ between the versions the fixes build against:
   the PyPI LAMMPS (22 Jul 2025) and Debian's liblammps 20220106 (29 Sep 2021 stable), which
   predates the BPM package (no Atom::quat), Modify::get_fix_by_*(), utils::missing_cmd_args(), utils::logical(),
   Comm::forward_comm(Fix *) (then forward_comm_fix) and Domain::minimum_image(FLERR, ...).
   VF_LAMMPS_VERSION_NUMBER (yyyymmdd) comes from CMake.
------------------------------------------------------------------------- */

#ifndef VF_LAMMPS_COMPAT_H
#define VF_LAMMPS_COMPAT_H

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "lammps.h"
#include "modify.h"
#include "utils.h"

#include <string>
#include <vector>

#ifndef VF_LAMMPS_VERSION_NUMBER
#error "VF_LAMMPS_VERSION_NUMBER (yyyymmdd of the LAMMPS built against) must be defined"
#endif

// LAMMPS 4 May 2022 brought the BPM package (Atom::quat) and the Modify fix queries
#if VF_LAMMPS_VERSION_NUMBER >= 20220504
#define VF_LAMMPS_ATOM_QUAT 1
#else
#define VF_LAMMPS_ATOM_QUAT 0
#endif

namespace vf_lammps {

inline LAMMPS_NS::Fix *fix_by_id(LAMMPS_NS::Modify *modify, const std::string &id)
{
#if VF_LAMMPS_ATOM_QUAT
  return modify->get_fix_by_id(id);
#else
  const int i = modify->find_fix(id);
  return i < 0 ? nullptr : modify->fix[i];
#endif
}

inline std::vector<LAMMPS_NS::Fix *> fix_list(LAMMPS_NS::Modify *modify)
{
#if VF_LAMMPS_ATOM_QUAT
  return modify->get_fix_list();
#else
  return std::vector<LAMMPS_NS::Fix *>(modify->fix, modify->fix + modify->nfix);
#endif
}

// fixes whose style matches the LAMMPS regex (utils::strmatch)
inline std::vector<LAMMPS_NS::Fix *> fixes_by_style(LAMMPS_NS::Modify *modify,
                                                    const std::string &style)
{
#if VF_LAMMPS_ATOM_QUAT
  return modify->get_fix_by_style(style);
#else
  std::vector<LAMMPS_NS::Fix *> out;
  for (int i = 0; i < modify->nfix; i++)
    if (LAMMPS_NS::utils::strmatch(modify->fix[i]->style, style)) out.push_back(modify->fix[i]);
  return out;
#endif
}

inline void forward_comm(LAMMPS_NS::Comm *comm, LAMMPS_NS::Fix *fix)
{
#if VF_LAMMPS_ATOM_QUAT
  comm->forward_comm(fix);
#else
  comm->forward_comm_fix(fix);
#endif
}

inline void reverse_comm(LAMMPS_NS::Comm *comm, LAMMPS_NS::Fix *fix)
{
#if VF_LAMMPS_ATOM_QUAT
  comm->reverse_comm(fix);
#else
  comm->reverse_comm_fix(fix);
#endif
}

inline void minimum_image(LAMMPS_NS::Domain *domain, const char *file, int line, double *d)
{
#if VF_LAMMPS_ATOM_QUAT
  domain->minimum_image(file, line, d);
#else
  (void) file;
  (void) line;
  domain->minimum_image(d);
#endif
}

// yes/no, on/off, true/false, 1/0 as 1 or 0; an error names anything else
inline int logical(const char *file, int line, const std::string &str, LAMMPS_NS::LAMMPS *lmp)
{
#if VF_LAMMPS_ATOM_QUAT
  return LAMMPS_NS::utils::logical(file, line, str, false, lmp);
#else
  if (str == "yes" || str == "on" || str == "true" || str == "1") return 1;
  if (str == "no" || str == "off" || str == "false" || str == "0") return 0;
  lmp->error->all(file, line, "Expected boolean parameter instead of '" + str + "' in input script "
                  "or data file");
#endif
}

[[noreturn]] inline void missing_args(const std::string &file, int line, const std::string &cmd,
                                      LAMMPS_NS::Error *error)
{
#if VF_LAMMPS_ATOM_QUAT
  LAMMPS_NS::utils::missing_cmd_args(file, line, cmd, error);
#endif
  error->all(file, line, "Illegal " + cmd + " command: missing argument(s)");
}

}    // namespace vf_lammps

#endif
