// The keywords of fix beadrod (docs/fix_beadrod.md), engine-neutral: parsed from the command's
// tokens after the style name, with the messages every engine prints. The adapter converts
// numbers with its engine's numeric (which stops the run on a non-number) and raises what
// parse_beadrod returns with its engine's error call.
#ifndef VF_BEADROD_OPTIONS_H
#define VF_BEADROD_OPTIONS_H

#include "stability.h"

#include <functional>
#include <string>

namespace vf {

struct BeadRodOptions {
  double youngs = 0.0;                     // E
  double shear = -1.0;                     // G (given, or from nu)
  double tau = 0.0;                        // Kelvin-Voigt retardation time (damping)
  double scale_user[3] = {1.0, 1.0, 1.0};  // scale/axial, scale/bending, scale/torsion
  int rest_straight = 0;                   // 1: rest straight
  int rest_given = 0;                      // the rest keyword was given
  StepRule dtcheck = StepRule::ERROR;
  double strain_max = 0.05;                // strain guard (0: none)
  double speed_max = 0.0;                  // speed guard (0: none)
};

struct ArgError {
  std::string missing;    // the command that lacks arguments ("fix beadrod", "fix beadrod nu")
  std::string message;    // else the message to stop the run with
  bool ok() const { return missing.empty() && message.empty(); }
};

using Numeric = std::function<double(const char *)>;

// tokens: E [keyword value ...] (the command after "fix ID group beadrod")
ArgError parse_beadrod(int ntok, const char *const *tok, const Numeric &numeric,
                       BeadRodOptions &opt);

}    // namespace vf

#endif
