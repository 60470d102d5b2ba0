#pragma once
// Intact stability: the general criteria of the 2008 IS Code (MSC.267(85)), Part A, 2.2 — areas under the GZ
// curve, GZ at 30° and its maximum, and the initial GM. Evaluated on a GZ curve given at heels from upright.
#include <optional>
#include <string>
#include <vector>

namespace floodline::regulations {

struct IntactCriterion {
  std::string clause;       // "IS Code 2008, A 2.2.1"
  std::string description;  // "area under GZ, 0° to 30°"
  std::string unit;         // "m·rad", "m", "deg"
  double value = 0.0, required = 0.0;
  bool passes = false;
};

// `heel_deg` increasing from 0 (upright), `gz_m` at each; `downflooding_deg` the angle θf at which openings
// that cannot be closed weathertight immerse (it cuts the 40° areas, 2.2.1). Areas by the trapezoidal rule
// on the given points (1° steps: error below 1e-5 m·rad on smooth curves), GZ at 30° by linear
// interpolation. A curve that does not reach 40° (or θf) fails the criteria it cannot show.
std::vector<IntactCriterion> is_code_general_criteria(const std::vector<double>& heel_deg,
                                                      const std::vector<double>& gz_m, double gm_m,
                                                      std::optional<double> downflooding_deg = {});

}  // namespace floodline::regulations
