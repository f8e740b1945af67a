/* -*- c++ -*- ----------------------------------------------------------
   vortexfiber-lmp: LAMMPS 29 Sep 2021 headers with Debian's fmt (libfmt-dev, fmt 9).
   liblammps-dev ships no fmt headers; its headers call fmt::make_args_checked (fmt 7), which
   fmt 9 no longer has. This header, included before every LAMMPS header of the launcher build
   (-include), supplies it; fmt_bridge.cpp implements the five LAMMPS functions that take fmt
   arguments on top of Debian's fmt and the plain-string functions of liblammps.
------------------------------------------------------------------------- */

#ifndef VF_FMT_BRIDGE_H
#define VF_FMT_BRIDGE_H

#include <fmt/format.h>

#include <type_traits>

namespace fmt {
template <typename... Args, typename S>
auto make_args_checked(const S &, const std::remove_reference_t<Args> &...args)
{
  return fmt::make_format_args(args...);
}
}    // namespace fmt

#endif
