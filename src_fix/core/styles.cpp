// The registries as one JSON text, for vortexfiber.styles() (src_fix/core/registry.h).
#include "fluid_drag.h"
#include "impact.h"
#include "registry.h"

#include <cstdio>

namespace vf {

namespace {

std::string quoted(const char *s)
{
  std::string out = "\"";
  for (const char *c = s; *c; c++) {
    if (*c == '"' || *c == '\\') out += '\\';
    if ((unsigned char) *c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", (unsigned) (unsigned char) *c);
      out += buf;
      continue;
    }
    out += *c;
  }
  return out + "\"";
}

template <class Entry> std::string listing(const char *key, const Registry<Entry> &reg)
{
  std::string s = quoted(key) + ": [";
  for (const Entry &e : reg.entries())
    s += (s.back() == '[' ? "[" : ", [") + quoted(e.name) + ", " + quoted(e.description) + "]";
  return s + "]";
}

}    // namespace

std::string styles_json()
{
  return "{" + listing("drag", drag_laws()) + ", " + listing("torque", torque_laws()) + ", " +
      listing("wall_model", wall_models()) + "}";
}

}    // namespace vf

// for ctypes (python/vortexfiber/__init__.py, styles()): the text lives as long as the library
extern "C" const char *vortexfiber_styles()
{
  static const std::string text = vf::styles_json();
  return text.c_str();
}
