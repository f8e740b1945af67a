/* ----------------------------------------------------------------------
   vortexfiber plug-in entry point (LAMMPS "plugin load", doc page Developer_plugins).
   The registration record is declared here from the documented layout, since the PyPI
   LAMMPS wheel does not ship lammpsplugin.h.
------------------------------------------------------------------------- */

#include "fix_beadrod.h"
#include "fix_cfd_drag.h"
#include "fix_trajectory.h"
#include "fix_wall_mesh.h"

using namespace LAMMPS_NS;

namespace {

using factory1 = void *(void *);
using factory2 = void *(void *, int, char **);

struct PluginRecord {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    factory1 *v1;
    factory2 *v2;
  } creator;
  void *handle;
};
using RegisterFunc = void (*)(PluginRecord *, void *);

template <class T> void *create_fix(void *lmp, int narg, char **arg)
{
  return new T(static_cast<LAMMPS *>(lmp), narg, arg);
}

void register_fix(RegisterFunc reg, void *lmp, void *handle, const char *name, const char *info,
                  factory2 *creator)
{
  PluginRecord rec;
  rec.version = VF_LAMMPS_VERSION;
  rec.style = "fix";
  rec.name = name;
  rec.info = info;
  rec.author = "vortexfiber developers";
  rec.creator.v2 = creator;
  rec.handle = handle;
  reg(&rec, lmp);
}

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = reinterpret_cast<RegisterFunc>(regfunc);
  register_fix(reg, lmp, handle, "beadrod", "enhanced bead-rod fiber mechanics (vortexfiber)",
               &create_fix<FixBeadRod>);
  register_fix(reg, lmp, handle, "cfd/drag",
               "fluid drag and torque from a steady CFD field (vortexfiber)",
               &create_fix<FixCfdDrag>);
  register_fix(reg, lmp, handle, "wall/mesh", "STL walls with the bead impact model (vortexfiber)",
               &create_fix<FixWallMesh>);
  register_fix(reg, lmp, handle, "trajectory",
               "the text of dump custom, sorted by ID, with faster number formatting (vortexfiber)",
               &create_fix<FixTrajectory>);
}
