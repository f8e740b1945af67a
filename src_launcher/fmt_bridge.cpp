/* ----------------------------------------------------------------------
   vortexfiber-lmp: the fmt-taking entry points of the LAMMPS 2021 headers (Error::_all, _one,
   _warning, _message, utils::fmtargs_logmesg), declared there with fmt types. liblammps exports
   them for its own bundled fmt only, so the launcher defines them for Debian's fmt: format the
   message here and hand it to the plain-string functions liblammps exports.
------------------------------------------------------------------------- */

#include "error.h"
#include "utils.h"

using namespace LAMMPS_NS;

void Error::_all(const std::string &file, int line, fmt::string_view format, fmt::format_args args)
{
  all(file, line, fmt::vformat(format, args));
}

void Error::_one(const std::string &file, int line, fmt::string_view format, fmt::format_args args)
{
  one(file, line, fmt::vformat(format, args));
}

void Error::_warning(const std::string &file, int line, fmt::string_view format,
                     fmt::format_args args)
{
  warning(file, line, fmt::vformat(format, args));
}

void Error::_message(const std::string &file, int line, fmt::string_view format,
                     fmt::format_args args)
{
  message(file, line, fmt::vformat(format, args));
}

void utils::fmtargs_logmesg(LAMMPS *lmp, fmt::string_view format, fmt::format_args args)
{
  logmesg(lmp, fmt::vformat(format, args));
}
