#include "floodline/dynamics/gm_table.hpp"

#include <cmath>

#include "floodline/base/error.hpp"
#include "floodline/dynamics/floquet.hpp"

namespace floodline::dynamics {

std::vector<GammaLoadcase> gamma_maxima(const GmTable& t, double alpha) {
  if (!(alpha > 0) || !std::isfinite(alpha))
    throw InputError("alpha", "must be positive and finite", "the study's α is 3.783");
  std::vector<GammaLoadcase> out;
  for (std::size_t k = 0; k < t.loadcases.size(); ++k) {
    GammaLoadcase lc;
    lc.loadcase = t.loadcases[k];
    lc.gm_intact_m = t.intact_gm_m[k];
    for (const auto& row : t.rows) {
      GammaCase g{row.damage_case, row.compartment, row.gm_m[k],
                  gamma_from_gm(alpha, lc.gm_intact_m, row.gm_m[k])};
      if (lc.cases.empty() || g.gamma > lc.max.gamma) lc.max = g;
      lc.cases.push_back(g);
    }
    out.push_back(lc);
  }
  return out;
}

}  // namespace floodline::dynamics
