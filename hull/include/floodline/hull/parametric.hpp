#pragma once
// A parametric hull for concept design: from principal dimensions and form coefficients, a fair hull whose
// sectional-area curve and design waterline are shaped by the coefficients, with sections blended from a full
// midship section to fine ends; its free parameters are fitted so the meshed hull's own hydrostatics hit the
// targets.
#include <string>
#include <vector>

#include "floodline/hull/mesh.hpp"

namespace floodline::hull {

struct ParametricHullSpec {
  double lpp_m = 0, breadth_m = 0, depth_m = 0, draft_m = 0;  // AP at x = 0, FP at lpp; design draft
  double cb = 0, cp = 0, cm = 0, cwp = 0;                     // at the design draft (Cb = Cp·Cm)
  double lcb_m = 0;                                           // from the AP
  double km_m = 0;                                            // KM target (0: not fitted)
  double transom_area_ratio = 0.05;     // immersed section area at the AP over the midship area
  double transom_breadth_ratio = 0.55;  // waterline half-breadth at the AP over B/2
  double parallel_fraction = 0.15;      // length of the parallel middle body over Lpp
  int stations = 61, waterlines = 20;
  void validate() const;  // throws InputError (non-positive values, Cb ≠ Cp·Cm, coefficients outside (0, 1])
};

// The shape parameters the fit adjusts.
struct ParametricHullShape {
  // The sectional-area curve has its parallel middle body centred amidships (so the midship section is the
  // full one, Cm); the fullness of its run (aft) and entrance (forward) steers Cp and LCB together.
  double run_power = 2.0, entrance_power = 2.0;
  double waterline_scale = 0.7;  // the waterline's ends are this fraction of the area curve's: steers Cwp
  double waterline_power = 2.0;  // fullness of the waterline ends: steers BMt, so KM
};

struct ParametricHull {
  ParametricHullSpec spec;
  ParametricHullShape shape;
  std::vector<Station> stations;
  // What the meshed hull gives at the design draft, and whether every target is met to its tolerance
  // (∇ ±0.5 %, coefficients ±0.005, KM ±1 %, LCB ±0.5 % of Lpp).
  double volume_m3 = 0, cb = 0, cp = 0, cm = 0, cwp = 0, lcb_m = 0, km_m = 0;
  bool converged = false;
  int iterations = 0;
};

std::vector<Station> parametric_stations(const ParametricHullSpec& spec, const ParametricHullShape& shape);
ParametricHull generate_parametric_hull(const ParametricHullSpec& spec);

}  // namespace floodline::hull
